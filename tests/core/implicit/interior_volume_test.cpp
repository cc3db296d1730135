// SPDX-License-Identifier: AGPL-3.0-or-later
// Interior / exterior volumes (paper §5.2, Table 3): every case splits into positive pieces that
// fill the tetrahedron, the cut meshes conform, and the interior of a sphere has its volume.
#include "splinewave/implicit/interior_volume.hpp"

#include "../mesh/tet_faces.hpp"
#include "analytic_field.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/uniform_grid_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

namespace splinewave::implicit {
namespace {

using Points = std::array<std::array<double, 3>, 10>;

double volume(const Points& p, const std::array<int, 4>& t) {
  mesh::TetMesh m;
  for (int i = 0; i < 4; ++i) m.points.push_back(p[std::size_t(t[std::size_t(i)])]);
  m.values.assign(4, 0.0);
  m.tets.push_back({0, 1, 2, 3});
  return mesh::signedVolume(m, 0);
}

TEST(SplitTetrahedron, EveryCaseGivesPositivePiecesFillingTheTetrahedron) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.05, 0.95), c(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    Points p{};
    do {
      for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 3; ++k) p[std::size_t(i)][std::size_t(k)] = c(rng);
      if (volume(p, {0, 1, 2, 3}) < 0) std::swap(p[2], p[3]);
    } while (volume(p, {0, 1, 2, 3}) < 0.01);
    for (int e = 0; e < 6; ++e) {
      const auto [a, b] = kTable3Edges[std::size_t(e)];
      const double t = u(rng);
      for (int k = 0; k < 3; ++k)
        p[std::size_t(4 + e)][std::size_t(k)] = p[std::size_t(a)][std::size_t(k)] + t * (p[std::size_t(b)][std::size_t(k)] - p[std::size_t(a)][std::size_t(k)]);
    }
    std::array<std::uint64_t, 10> keys{};
    for (std::size_t i = 0; i < 10; ++i) keys[i] = i;
    std::shuffle(keys.begin(), keys.end(), rng);
    const double whole = volume(p, {0, 1, 2, 3});
    for (unsigned bits = 0; bits < 16; ++bits) {
      const TetPieces pieces = splitTetrahedron(bits, p, keys);
      const int in = __builtin_popcount(bits);
      // Table 3: 0, 1, 3, 3, 1 interior tetrahedra for 0…4 interior vertices.
      const std::size_t expectIn[5] = {0, 1, 3, 3, 1}, expectOut[5] = {1, 3, 3, 1, 0};
      EXPECT_EQ(pieces.interior.size(), expectIn[in]) << bits;
      EXPECT_EQ(pieces.exterior.size(), expectOut[in]) << bits;
      double sum = 0.0;
      for (const auto* list : {&pieces.interior, &pieces.exterior})
        for (const auto& t : *list) {
          const double v = volume(p, t);
          EXPECT_GT(v, 0.0) << "case " << bits;
          sum += v;
        }
      EXPECT_NEAR(sum, whole, 1e-13 * whole) << bits;
      // Interior pieces use only interior vertices and crossings.
      for (const auto& t : pieces.interior)
        for (int v : t) {
          if (v < 4) {
            EXPECT_TRUE((bits >> v) & 1u);
          }
        }
    }
  }
}

TEST(SplitTetrahedron, PiecesUseTheVerticesOfTable3) {
  // Table 3 (v4…v9 on edges 23, 02, 12, 03, 13, 01): case 1 = {v4, v7, v8, v3}; case 2 (v2, v3
  // interior) uses v2, v3, v5, v6, v7, v8; case 3 (v1, v2, v3) uses v1, v2, v3, v5, v7, v9.
  Points p{};
  p[0] = {0, 0, 0}, p[1] = {1, 0, 0}, p[2] = {0, 1, 0}, p[3] = {0, 0, 1};
  for (int e = 0; e < 6; ++e) {
    const auto [a, b] = kTable3Edges[std::size_t(e)];
    for (int k = 0; k < 3; ++k) p[std::size_t(4 + e)][std::size_t(k)] = 0.5 * (p[std::size_t(a)][std::size_t(k)] + p[std::size_t(b)][std::size_t(k)]);
  }
  std::array<std::uint64_t, 10> keys{};
  for (std::size_t i = 0; i < 10; ++i) keys[i] = i;
  auto used = [](const std::vector<std::array<int, 4>>& pieces) {
    std::set<int> s;
    for (const auto& t : pieces) s.insert(t.begin(), t.end());
    return s;
  };
  EXPECT_EQ(used(splitTetrahedron(0b1000, p, keys).interior), (std::set<int>{3, 4, 7, 8}));
  EXPECT_EQ(used(splitTetrahedron(0b1100, p, keys).interior), (std::set<int>{2, 3, 5, 6, 7, 8}));
  EXPECT_EQ(used(splitTetrahedron(0b1110, p, keys).interior), (std::set<int>{1, 2, 3, 5, 7, 9}));
  EXPECT_EQ(splitTetrahedron(0b1110, p, keys).interior.size(), 3u);
}

TEST(SplitVolume, SphereInteriorVolumeAndTheWholeDomain) {
  const auto g = test::gaussianField({64, 64, 64}, {32.2, 31.6, 31.9}, 12.0);
  const mesh::TetMesh tets = mesh::uniformGridTetMesh(g.samples.dims, g.samples.data);
  const double tau = 0.5;
  const Volumes v = splitVolume(tets, &g.field, tau);
  const double in = mesh::totalVolume(v.interior), out = mesh::totalVolume(v.exterior);
  const double whole = 63.0 * 63.0 * 63.0;
  const double r = g.radius(tau), exact = 4.0 / 3.0 * M_PI * r * r * r;
  std::printf("interior volume %.6g, exact %.6g (%.3g %%); interior + exterior − whole = %.3g\n", in, exact,
              100.0 * (in - exact) / exact, in + out - whole);
  EXPECT_NEAR(in, exact, 0.01 * exact);
  EXPECT_NEAR(in + out, whole, 1e-9 * whole);
  for (const auto* m : {&v.interior, &v.exterior}) {
    ASSERT_EQ(m->values.size(), m->points.size());
    double smallest = 1.0;
    for (std::size_t t = 0; t < m->tetCount(); ++t) smallest = std::min(smallest, mesh::signedVolume(*m, t));
    EXPECT_GT(smallest, 0.0);
  }
  for (double f : v.interior.values) EXPECT_GE(f, tau);
  for (double f : v.exterior.values) EXPECT_LE(f, tau);
}

TEST(SplitVolume, CutMeshesConform) {
  // Every interior triangle of each side is shared by exactly two of its tetrahedra: no face is
  // split differently on its two sides.
  const auto g = test::gaussianField({9, 8, 10}, {4.1, 3.7, 4.6}, 2.5);
  const mesh::TetMesh tets = mesh::uniformGridTetMesh(g.samples.dims, g.samples.data);
  const Volumes v = splitVolume(tets, &g.field, 0.5);
  const mesh::TetMesh both = [&] {
    mesh::TetMesh m = v.interior;
    // Merge by coordinates: crossing points appear in both sides with identical coordinates.
    std::map<std::array<double, 3>, std::uint32_t> index;
    for (std::uint32_t i = 0; i < m.points.size(); ++i) index[m.points[i]] = i;
    for (const auto& t : v.exterior.tets) {
      std::array<std::uint32_t, 4> out{};
      for (int i = 0; i < 4; ++i) {
        const auto& p = v.exterior.points[t[std::size_t(i)]];
        auto [it, fresh] = index.try_emplace(p, std::uint32_t(m.points.size()));
        if (fresh) m.points.push_back(p), m.values.push_back(0.0);
        out[std::size_t(i)] = it->second;
      }
      m.tets.push_back(out);
    }
    return m;
  }();
  const auto faces = test::faceUseCounts(both);
  double boundaryArea = 0.0;
  for (const auto& [f, n] : faces) {
    ASSERT_LE(n, 2);
    if (n == 1) {
      const auto &a = both.points[f[0]], &b = both.points[f[1]], &c = both.points[f[2]];
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      const double x = u[1] * w[2] - u[2] * w[1], y = u[2] * w[0] - u[0] * w[2], z = u[0] * w[1] - u[1] * w[0];
      boundaryArea += 0.5 * std::sqrt(x * x + y * y + z * z);
    }
  }
  // Faces used once are exactly the box surface: 2 (8·7 + 7·9 + 8·9).
  EXPECT_NEAR(boundaryArea, 2.0 * (8 * 7 + 7 * 9 + 8 * 9), 1e-9);
}

TEST(SplitVolume, RejectsMissingField) {
  const mesh::TetMesh tets = mesh::uniformGridTetMesh({2, 2, 2}, std::vector<double>(8, 0.0));
  EXPECT_THROW(splitVolume(tets, nullptr, 0.5, Method::BSpline), InvalidArgument);
  const Volumes v = splitVolume(tets, nullptr, 0.5, Method::Linear);
  EXPECT_EQ(v.interior.tetCount(), 0u);
  EXPECT_EQ(v.exterior.tetCount(), 6u);
}

} // namespace
} // namespace splinewave::implicit
