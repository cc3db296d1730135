// SPDX-License-Identifier: AGPL-3.0-or-later
// Interior / exterior regions (paper §5.1, Fig. 16a): areas, shared crossing points, case counts.
#include "splinewave/implicit/regions.hpp"

#include "analytic_field.hpp"
#include "splinewave/implicit/isolines.hpp"
#include "splinewave/mesh/uniform_grid_mesh.hpp"

#include "tri_mesh_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace splinewave::implicit {
namespace {

using test::projectedArea;

TEST(Regions, AreasSumToTheWholeAndTheInteriorIsTheDisc) {
  const auto g = test::gaussianField({64, 64}, {30.4, 33.1}, 8.0);
  const mesh::TriMesh grid = mesh::uniformGridTriMesh({64, 64}, g.samples.data);
  for (Method method : {Method::BSpline, Method::Linear}) {
    const Regions r = splitRegions(grid, &g.field, 0.5, method);
    const double whole = projectedArea(grid), in = projectedArea(r.interior), out = projectedArea(r.exterior);
    EXPECT_NEAR(in + out, whole, 1e-9 * whole);
    const double radius = g.radius(0.5);
    EXPECT_NEAR(in, M_PI * radius * radius, 0.005 * M_PI * radius * radius);
    // Every triangle has positive area (winding kept, nothing folded).
    for (const mesh::TriMesh* m : {&r.interior, &r.exterior}) {
      const auto value = mesh::findValueProperty(*m);
      ASSERT_TRUE(value.is_valid());
      for (const auto f : m->faces()) {
        std::vector<mesh::TriMesh::Point> p;
        for (const auto v : m->fv_range(f)) p.push_back(m->point(v));
        EXPECT_GE((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]), 0.0);
      }
      for (const auto v : m->vertices()) {
        if (m == &r.interior)
          EXPECT_GE(m->property(value, v), 0.5);
        else
          EXPECT_LE(m->property(value, v), 0.5);
      }
    }
  }
}

TEST(Regions, CrossingPointsAreSharedAndLieOnTheIsoline) {
  const auto g = test::gaussianField({32, 32}, {15.2, 16.7}, 5.0);
  const mesh::TriMesh grid = mesh::uniformGridTriMesh({32, 32}, g.samples.data);
  const double tau = 0.4;
  const Regions r = splitRegions(grid, &g.field, tau);
  auto tauPoints = [&](const mesh::TriMesh& m) {
    std::set<std::array<double, 2>> s;
    for (const auto v : m.vertices())
      if (m.point(v)[2] == tau) s.insert({m.point(v)[0], m.point(v)[1]});
    return s;
  };
  const auto in = tauPoints(r.interior), out = tauPoints(r.exterior);
  EXPECT_EQ(in, out);
  const double taus[] = {tau};
  const auto lines = extractIsolines(grid, &g.field, taus);
  std::set<std::array<double, 2>> iso;
  for (const auto& l : lines)
    for (const auto& p : l.points) iso.insert({p[0], p[1]});
  EXPECT_EQ(in, iso);
}

TEST(Regions, LoneVertexCasesGiveOneAndTwoTriangles) {
  // One triangle per case of Fig. 16a: cases 001 (one vertex interior) and 011 (two interior).
  for (const double lone : {1.0, 0.0}) {
    mesh::TriMesh tri;
    const auto value = mesh::valueProperty(tri);
    const double f[3] = {lone, 1.0 - lone, 1.0 - lone};
    const double xy[3][2] = {{0, 0}, {1, 0}, {0, 1}};
    OpenMesh::VertexHandle v[3];
    for (int i = 0; i < 3; ++i) {
      v[i] = tri.add_vertex(mesh::TriMesh::Point(xy[i][0], xy[i][1], f[i]));
      tri.property(value, v[i]) = f[i];
    }
    tri.add_face(v[0], v[1], v[2]);
    const Regions r = splitRegions(tri, nullptr, 0.5, Method::Linear);
    const bool loneInterior = lone > 0.5;
    EXPECT_EQ(r.interior.n_faces(), loneInterior ? 1u : 2u);
    EXPECT_EQ(r.exterior.n_faces(), loneInterior ? 2u : 1u);
    EXPECT_NEAR(projectedArea(loneInterior ? r.interior : r.exterior), 0.125, 1e-15);
    EXPECT_NEAR(projectedArea(r.interior) + projectedArea(r.exterior), 0.5, 1e-15);
  }
}

} // namespace
} // namespace splinewave::implicit
