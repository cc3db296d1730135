// SPDX-License-Identifier: AGPL-3.0-or-later
// Refinement along the level set (issue 14): the cut of every refined tetrahedron follows the
// B-spline's level set within the tolerance, the mesh stays conforming and positively oriented,
// and the analytic shapes' interior volumes match their closed forms at the default settings.
#include "splinewave/implicit/level_set_refinement.hpp"

#include "../mesh/tet_faces.hpp"
#include "splinewave/error.hpp"
#include "splinewave/implicit/edge_crossing.hpp"
#include "splinewave/implicit/interior_volume.hpp"
#include "splinewave/implicit/interpolating_field.hpp"
#include "splinewave/implicit/marching_tetrahedra.hpp"
#include "splinewave/mesh/octree_refiner.hpp"
#include "splinewave/mesh/octree_tet_split.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

namespace splinewave::implicit {
namespace {

using Fn = std::function<double(double, double, double)>;

struct Shape {
  const char* name;
  Fn f;          ///< interior where f > 0
  double volume; ///< of {f > 0}, closed form
};

constexpr std::size_t kN = 64;
const double kC[3] = {31.37, 32.61, 31.83}; // off the lattice

Shape sphere(double r) {
  return {"sphere", [r](double x, double y, double z) {
            const double dx = x - kC[0], dy = y - kC[1], dz = z - kC[2];
            return 1.0 - (dx * dx + dy * dy + dz * dz) / (r * r);
          },
          4.0 / 3.0 * M_PI * r * r * r};
}

Shape ellipsoid(double a, double b, double c) {
  return {"ellipsoid", [a, b, c](double x, double y, double z) {
            const double dx = (x - kC[0]) / a, dy = (y - kC[1]) / b, dz = (z - kC[2]) / c;
            return 1.0 - dx * dx - dy * dy - dz * dz;
          },
          4.0 / 3.0 * M_PI * a * b * c};
}

Shape torus(double big, double small) {
  return {"torus", [big, small](double x, double y, double z) {
            const double dx = x - kC[0], dy = y - kC[1], dz = z - kC[2];
            const double q = std::sqrt(dx * dx + dy * dy) - big;
            return small - std::sqrt(q * q + dz * dz);
          },
          2.0 * M_PI * M_PI * big * small * small};
}

/// The shape's field sampled on kN³ and its interpolating cubic B-spline.
struct Sampled {
  grid::NdArray samples;
  wavelet::BSplineField field;
  int levels = 0;
};

Sampled sample(const Shape& s) {
  Sampled out;
  out.samples = grid::NdArray({kN, kN, kN});
  for (std::size_t k = 0; k < kN; ++k)
    for (std::size_t j = 0; j < kN; ++j)
      for (std::size_t i = 0; i < kN; ++i) out.samples.data[i + kN * (j + kN * k)] = s.f(double(i), double(j), double(k));
  out.field = interpolatingField(out.samples);
  out.levels = wavelet::planTransform(out.samples.dims, 4).layout.levels;
  return out;
}

/// The default volume mesh of `splinewave region` (ε_rel = 0.1, piecewise-linear check, the
/// level set seen at every sample) and its octree split.
mesh::TetMesh defaultVolumeMesh(const Sampled& s, double tau) {
  mesh::OctreeRefineSettings settings;
  settings.epsilon = 0.1;
  settings.relativeEpsilon = true;
  settings.isovalue = tau;
  mesh::OctreeRefiner refiner(s.samples.dims, s.levels, settings);
  refiner.refineOneShot(s.field, mesh::OneShotCheck::PiecewiseLinear);
  return mesh::octreeTetSplit(refiner);
}

TEST(LevelSetRefinement, AnalyticInteriorVolumesAreExactAtDefaultSettings) {
  const Shape shapes[] = {sphere(3.0),          sphere(8.5),          sphere(30.0),        ellipsoid(4.0, 7.0, 12.0),
                          ellipsoid(10, 20, 29), torus(6.0, 3.0),     torus(14.0, 5.0),    torus(20.0, 9.0)};
  for (const Shape& shape : shapes) {
    const Sampled s = sample(shape);
    const mesh::TetMesh tets = defaultVolumeMesh(s, 0.0);
    const Volumes v = splitVolume(tets, &s.field, 0.0);
    const double whole = mesh::totalVolume(tets);
    const double rel = (v.interiorVolume - shape.volume) / shape.volume;
    const double meshRel = (mesh::totalVolume(v.interior) - shape.volume) / shape.volume;
    std::printf("%-9s exact %10.3f  volume %10.3f (%+.4f %%)  linear cut %+.4f %%  %zu → %zu tetrahedra, %zu cut\n",
                shape.name, shape.volume, v.interiorVolume, 100 * rel, 100 * meshRel, tets.tetCount(),
                v.interior.tetCount() + v.exterior.tetCount(), v.refinement.cutTetrahedra);
    EXPECT_LT(std::abs(rel), 1e-3) << shape.name << " " << shape.volume;
    EXPECT_NEAR(v.interiorVolume + v.exteriorVolume, whole, 1e-10 * whole);
    EXPECT_EQ(v.tolerance, kDefaultSurfaceTolerance);
    EXPECT_FALSE(v.refinement.budgetReached);
  }
}

TEST(LevelSetRefinement, CutsFollowTheLevelSetWithinTheTolerance) {
  const Shape shape = torus(10.0, 4.0);
  const Sampled s = sample(shape);
  const mesh::TetMesh coarse = defaultVolumeMesh(s, 0.0);
  LevelSetRefinementReport report;
  const double tol = 0.01;
  const mesh::TetMesh fine = refineAlongLevelSet(coarse, s.field, 0.0, tol, &report);
  EXPECT_GT(report.bisectedEdges, 0u);
  EXPECT_GT(fine.tetCount(), coarse.tetCount());
  EXPECT_NEAR(mesh::totalVolume(fine), mesh::totalVolume(coarse), 1e-9 * mesh::totalVolume(coarse));
  for (std::size_t t = 0; t < fine.tetCount(); ++t) ASSERT_GT(mesh::signedVolume(fine, t), 0.0);
  for (const auto& [face, uses] : test::faceUseCounts(fine)) ASSERT_LE(uses, 2);
  for (std::size_t i = 0; i < fine.pointCount(); ++i) ASSERT_NEAR(fine.values[i], s.field.value(fine.points[i]), 1e-9);
  // The isosurface of the refined mesh: its vertices on the level set, random points of its
  // triangles within the tolerance (first-order distance |f| / |∇f|).
  const IndexedSurface iso = marchingTetrahedra(coarse, &s.field, 0.0, Method::BSpline, tol);
  ASSERT_GT(iso.triangles.size(), 1000u);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worstVertex = 0, worst = 0;
  for (const auto& p : iso.points) worstVertex = std::max(worstVertex, std::abs(s.field.value(p)));
  for (const auto& tri : iso.triangles)
    for (int k = 0; k < 4; ++k) {
      double a = u(rng), b = u(rng);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      std::array<double, 3> x{};
      for (int c = 0; c < 3; ++c)
        x[std::size_t(c)] = iso.points[tri[0]][std::size_t(c)] + a * (iso.points[tri[1]][std::size_t(c)] - iso.points[tri[0]][std::size_t(c)]) +
                            b * (iso.points[tri[2]][std::size_t(c)] - iso.points[tri[0]][std::size_t(c)]);
      double g[3];
      const double f = s.field.valueAndGradient(x, g);
      worst = std::max(worst, std::abs(f) / std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]));
    }
  std::printf("%zu triangles: vertices |f| ≤ %.3g, surface within %.4f samples of the level set\n", iso.triangles.size(),
              worstVertex, worst);
  EXPECT_LT(worstVertex, 1e-9);
  EXPECT_LE(worst, 1.5 * tol); // checked at midpoints and centroids; between them a little more
}

TEST(LevelSetRefinement, ZeroToleranceKeepsTheMeshAndBadArgumentsThrow) {
  const Sampled s = sample(sphere(5.0));
  const mesh::TetMesh coarse = defaultVolumeMesh(s, 0.0);
  const mesh::TetMesh same = refineAlongLevelSet(coarse, s.field, 0.0, 0.0);
  EXPECT_EQ(same.tets, coarse.tets);
  EXPECT_THROW(refineAlongLevelSet(coarse, s.field, 0.0, std::nan("")), InvalidArgument);
  mesh::TetMesh bad = coarse;
  bad.values.pop_back();
  EXPECT_THROW(refineAlongLevelSet(bad, s.field, 0.0), InvalidArgument);
}

} // namespace
} // namespace splinewave::implicit
