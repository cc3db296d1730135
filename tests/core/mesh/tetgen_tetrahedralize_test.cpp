// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/mesh/tetgen_tetrahedralize.hpp"

#include "octree_test_support.hpp"
#include "splinewave/error.hpp"

#include <gtest/gtest.h>

namespace splinewave::mesh {
namespace {

TetMesh gridPoints(const std::vector<std::size_t>& d, TetgenPerturbation perturbation, TetgenReport* rep) {
  TetgenOptions o;
  o.perturbation = perturbation;
  std::vector<std::array<double, 3>> pts;
  std::vector<double> vals;
  for (std::size_t z = 0; z < d[2]; ++z)
    for (std::size_t y = 0; y < d[1]; ++y)
      for (std::size_t x = 0; x < d[0]; ++x) {
        pts.push_back({double(x), double(y), double(z)});
        vals.push_back(double(x + 10 * y + 100 * z));
      }
  return tetgenTetrahedralize(pts, vals, o, rep);
}

TEST(MeshTetgenTetrahedralize, ExactAndWeightedGridPointsGiveAConformingMeshOfTheBox) {
  const std::vector<std::size_t> d{7, 6, 5};
  for (TetgenPerturbation p : {TetgenPerturbation::None, TetgenPerturbation::Weights}) {
    TetgenReport rep;
    const TetMesh m = gridPoints(d, p, &rep);
    EXPECT_EQ(m.pointCount(), 7u * 6 * 5);
    EXPECT_EQ(rep.droppedFlat, 0u);
    EXPECT_EQ(rep.unusedPoints, 0u);
    test::expectConformingBox(m, d);
    for (std::size_t i = 0; i < m.pointCount(); ++i)
      EXPECT_EQ(m.values[i], m.points[i][0] + 10 * m.points[i][1] + 100 * m.points[i][2]);
  }
}

TEST(MeshTetgenTetrahedralize, JitteredGridDropsFlatSliversAndRestoresTrueCoordinates) {
  const std::vector<std::size_t> d{7, 6, 5};
  TetgenReport rep;
  const TetMesh m = gridPoints(d, TetgenPerturbation::Jitter, &rep);
  // The jittered hull is not a box: its flat hull tetrahedra vanish at the true coordinates.
  EXPECT_GT(rep.droppedFlat, 0u);
  EXPECT_EQ(rep.droppedInverted, 0u);
  EXPECT_EQ(rep.tetgenTets, m.tetCount() + rep.droppedFlat);
  for (const auto& p : m.points)
    for (double c : p) EXPECT_EQ(c, std::round(c));
  // Positive volumes that fill the box; faces are not all matched where a dropped sliver lay
  // between co-planar grid points inside (so jitter is for speed, the exact mode for FEM).
  const auto c = test::checkConformity(m, d);
  EXPECT_EQ(c.nonPositive, 0u);
  EXPECT_EQ(c.overShared, 0u);
  EXPECT_NEAR(c.volume, test::boxVolume(d), 1e-9);
}

TEST(MeshTetgenTetrahedralize, OctreeVerticesAndConstraintVerticesAreMeshed) {
  const std::vector<std::size_t> d{25, 19, 17};
  const auto vol = test::makeVolume(d, 3);
  constraint::Polyline p;
  p.rank = 3;
  p.coords = {3.25, 4.5, 5.75, 20.5, 12.25, 9.5};
  p.values = {-7.0, 42.0};
  p.width = 1.0;
  OctreeRefineSettings s;
  s.epsilon = 1.0;
  s.constraints = {p};
  OctreeRefiner r(d, 3, s);
  const auto f = vol.full();
  r.refineOneShot(f);
  const TetMesh m = tetgenTetrahedralize(r); // weighted (the default)
  EXPECT_EQ(m.pointCount(), r.tree().keptCount() + 2);
  std::size_t found = 0;
  for (std::size_t i = 0; i < m.pointCount(); ++i) {
    if (m.points[i] == std::array<double, 3>{3.25, 4.5, 5.75}) {
      EXPECT_EQ(m.values[i], -7.0);
      ++found;
    } else if (m.points[i] == std::array<double, 3>{20.5, 12.25, 9.5}) {
      EXPECT_EQ(m.values[i], 42.0);
      ++found;
    } else {
      EXPECT_NEAR(m.values[i], f.value(m.points[i]), 1e-9);
    }
  }
  EXPECT_EQ(found, 2u);
  test::expectConformingBox(m, d, 1e-10);
}

TEST(MeshTetgenTetrahedralize, RejectsTooFewOrBadPoints) {
  EXPECT_THROW(tetgenTetrahedralize({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {1, 2, 3}), InvalidArgument);
  EXPECT_THROW(tetgenTetrahedralize({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {1, 2, 3}), InvalidArgument);
  EXPECT_THROW(tetgenTetrahedralize({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, NAN}}, {1, 2, 3, 4}), InvalidArgument);
  EXPECT_THROW(tetgenTetrahedralize({{0, 0, 0}, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {1, 2, 3, 4}), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
