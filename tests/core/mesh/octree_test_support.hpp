// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Shared helpers of the octree and tetrahedralization tests: analytic 3-D fields as B-spline
// functions, and an independent conformity check of tetrahedral meshes.
#include "splinewave/mesh/octree_refiner.hpp"
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

namespace splinewave::test {

/// A smooth test function with sharp-ish features: two Gaussian blobs and a tilted plane.
inline double blobs(double x, double y, double z) {
  const double a = std::exp(-((x - 9) * (x - 9) + (y - 7) * (y - 7) + (z - 5) * (z - 5)) / 8.0);
  const double b = std::exp(-((x - 20) * (x - 20) + (y - 15) * (y - 15) + (z - 11) * (z - 11)) / 30.0);
  return 100.0 * a + 60.0 * b + 0.5 * x - 0.25 * z;
}

/// Samples of \p f on \p dims, transformed with cubic B-splines; fields of any level.
struct AnalyticVolume {
  std::vector<std::size_t> dims;
  wavelet::TransformPlan plan;
  wavelet::Pyramid pyramid;
  wavelet::BSplineField field(int level) const { return wavelet::fieldAtLevel(pyramid, plan, level); }
  wavelet::BSplineField full() const { return field(plan.layout.levels); }
};

inline AnalyticVolume makeVolume(std::vector<std::size_t> dims, int levels,
                                 const std::function<double(double, double, double)>& f = blobs) {
  AnalyticVolume v;
  v.dims = dims;
  v.plan = wavelet::planTransform(dims, 4, levels);
  grid::NdArray s(dims);
  for (std::size_t k = 0; k < dims[2]; ++k)
    for (std::size_t j = 0; j < dims[1]; ++j)
      for (std::size_t i = 0; i < dims[0]; ++i) s.data[i + dims[0] * (j + dims[1] * k)] = f(double(i), double(j), double(k));
  v.pyramid = wavelet::forwardTransform(s, v.plan);
  return v;
}

/// Result of checkConformity().
struct Conformity {
  std::size_t interiorFaces = 0, boundaryFaces = 0;
  std::size_t overShared = 0;        ///< faces in more than two tetrahedra
  std::size_t boundaryOffBorder = 0; ///< faces in one tetrahedron that are not on the border
  std::size_t nonPositive = 0;       ///< tetrahedra of volume ≤ 0
  double volume = 0;
  double boundaryArea = 0;           ///< summed area of the faces in one tetrahedron
};

/// Surface area of the box [0, N − 1].
inline double borderArea(const std::vector<std::size_t>& d) {
  const double a = double(d[0] - 1), b = double(d[1] - 1), c = double(d[2] - 1);
  return 2 * (a * b + b * c + a * c);
}

/// (N0 − 1)(N1 − 1)(N2 − 1).
inline double boxVolume(const std::vector<std::size_t>& d) {
  return double(d[0] - 1) * double(d[1] - 1) * double(d[2] - 1);
}

/// Counts, for every triangle face, the tetrahedra containing it. A conforming mesh of the box
/// [0, N − 1] has every face in one (on the border) or two tetrahedra.
inline Conformity checkConformity(const mesh::TetMesh& m, const std::vector<std::size_t>& dims) {
  Conformity c;
  std::map<std::array<std::uint32_t, 3>, int> faces;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const double v = mesh::signedVolume(m, t);
    if (!(v > 0)) ++c.nonPositive;
    c.volume += v;
    for (int skip = 0; skip < 4; ++skip) {
      std::array<std::uint32_t, 3> f;
      for (int k = 0, n = 0; k < 4; ++k)
        if (k != skip) f[std::size_t(n++)] = m.tets[t][std::size_t(k)];
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  }
  for (const auto& [f, count] : faces) {
    if (count > 2) ++c.overShared;
    if (count == 2) ++c.interiorFaces;
    if (count != 1) continue;
    ++c.boundaryFaces;
    const auto& p0 = m.points[f[0]];
    const auto& p1 = m.points[f[1]];
    const auto& p2 = m.points[f[2]];
    const double u[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    const double w[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    c.boundaryArea += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    bool onBorder = false;
    for (std::size_t a = 0; a < 3; ++a)
      for (double side : {0.0, double(dims[a] - 1)})
        onBorder = onBorder || (m.points[f[0]][a] == side && m.points[f[1]][a] == side && m.points[f[2]][a] == side);
    if (!onBorder) ++c.boundaryOffBorder;
  }
  return c;
}

/// Expects a conforming mesh of the box [0, N − 1] with positive volumes that fill it (volume
/// and border area within \p relativeTolerance, for the rounding of the sums).
inline void expectConformingBox(const mesh::TetMesh& m, const std::vector<std::size_t>& dims,
                                double relativeTolerance = 1e-12) {
  const Conformity c = checkConformity(m, dims);
  EXPECT_EQ(c.nonPositive, 0u);
  EXPECT_EQ(c.overShared, 0u);
  EXPECT_EQ(c.boundaryOffBorder, 0u) << "a hanging face inside the domain";
  EXPECT_NEAR(c.volume, boxVolume(dims), relativeTolerance * boxVolume(dims));
  EXPECT_NEAR(c.boundaryArea, borderArea(dims), relativeTolerance * borderArea(dims));
}

/// A refiner after one-shot insertion (all samples checked) on \p field.
inline mesh::OctreeRefiner oneShotRefiner(const std::vector<std::size_t>& dims, int levels, double epsilon,
                                          const wavelet::BSplineField& field) {
  mesh::OctreeRefineSettings s;
  s.epsilon = epsilon;
  mesh::OctreeRefiner r(dims, levels, s);
  r.refineOneShot(field, mesh::OneShotCheck::AllSamples);
  return r;
}

} // namespace splinewave::test
