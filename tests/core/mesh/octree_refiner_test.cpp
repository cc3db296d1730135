// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/mesh/octree_refiner.hpp"

#include "octree_test_support.hpp"
#include "splinewave/compress/compressor.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/octree_tet_split.hpp"
#include "splinewave/stream/stream_decoder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace splinewave::mesh {
namespace {

// Arbitrary sizes: the borders x = 37, y = 29, z = 22 lie 5, 5 and 6 samples past a multiple of
// the root size 8, so the last cells of each axis are clipped there.
const std::vector<std::size_t> kDims{38, 30, 23};

/// The coordinates lo, lo + g, … below the clipped upper end hi of one axis, then hi.
std::vector<std::uint32_t> axisPoints(std::uint32_t lo, std::uint32_t hi, std::uint32_t g) {
  std::vector<std::uint32_t> v;
  for (std::uint32_t x = lo; x < hi; x += g) v.push_back(x);
  v.push_back(hi);
  return v;
}

/// Independent trilinear error of a leaf over the lattice points (spacing g) of its clipped box,
/// the samples evaluated point by point with BSplineField::value (not the refiner's lattice).
/// onlyNew: skip points whose coordinates are all even multiples of g (a clipped upper end
/// off the lattice counts as even).
double leafTrilinearError(const Octree& t, const OctreeNode& n, const wavelet::BSplineField& f, std::uint32_t g,
                          bool onlyNew) {
  const auto hi = t.upper(n);
  auto at = [&](double x, double y, double z) {
    const double p[3] = {x, y, z};
    return f.value(p);
  };
  double c[8];
  for (int i = 0; i < 8; ++i) c[i] = at(i & 1 ? hi[0] : n.lo[0], i & 2 ? hi[1] : n.lo[1], i & 4 ? hi[2] : n.lo[2]);
  auto odd = [&](std::uint32_t x, std::size_t a) { return x != hi[a] && (x / g) % 2 == 1; };
  double worst = 0;
  for (std::uint32_t z : axisPoints(n.lo[2], hi[2], g))
    for (std::uint32_t y : axisPoints(n.lo[1], hi[1], g))
      for (std::uint32_t x : axisPoints(n.lo[0], hi[0], g)) {
        if (onlyNew && !odd(x, 0) && !odd(y, 1) && !odd(z, 2)) continue;
        const double tx = double(x - n.lo[0]) / (hi[0] - n.lo[0]), ty = double(y - n.lo[1]) / (hi[1] - n.lo[1]),
                     tz = double(z - n.lo[2]) / (hi[2] - n.lo[2]);
        double tri = 0;
        for (int i = 0; i < 8; ++i)
          tri += c[i] * (i & 1 ? tx : 1 - tx) * (i & 2 ? ty : 1 - ty) * (i & 4 ? tz : 1 - tz);
        worst = std::max(worst, std::abs(at(x, y, z) - tri));
      }
  return worst;
}

TEST(MeshOctreeRefiner, OneShotBoundsTheTrilinearErrorOfEveryLeafOverAllSamples) {
  const auto vol = test::makeVolume(kDims, 3);
  const auto f = vol.full();
  for (double eps : {0.5, 2.0, 8.0}) {
    OctreeRefineSettings s;
    s.epsilon = eps;
    OctreeRefiner r(kDims, 3, s);
    const auto rep = r.refineOneShot(f, OneShotCheck::AllSamples);
    EXPECT_DOUBLE_EQ(rep.epsilon, eps);
    double worst = 0;
    for (std::size_t i : r.tree().leaves()) worst = std::max(worst, leafTrilinearError(r.tree(), r.tree().node(i), f, 1, false));
    EXPECT_LE(worst, eps);
    EXPECT_GT(worst, 0.3 * eps) << "refined far more than needed";
  }
}

/// Independent piecewise-linear error of a tetrahedral mesh against every sample of \p f:
/// barycentric coordinates in floating point, samples evaluated point by point.
double meshErrorOverAllSamples(const TetMesh& m, const wavelet::BSplineField& f) {
  double worst = 0;
  for (const auto& t : m.tets) {
    const auto& a = m.points[t[0]];
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min({a[k], m.points[t[1]][k], m.points[t[2]][k], m.points[t[3]][k]});
      hi[k] = std::max({a[k], m.points[t[1]][k], m.points[t[2]][k], m.points[t[3]][k]});
    }
    // Solve p − a = Σ λ_i (v_i − a) by Cramer's rule.
    double e[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) e[i][k] = m.points[t[std::size_t(i + 1)]][k] - a[k];
    auto det = [](const double* u, const double* v, const double* w) {
      return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
    };
    const double vol = det(e[0], e[1], e[2]);
    for (double z = lo[2]; z <= hi[2]; ++z)
      for (double y = lo[1]; y <= hi[1]; ++y)
        for (double x = lo[0]; x <= hi[0]; ++x) {
          const double q[3] = {x - a[0], y - a[1], z - a[2]};
          const double l1 = det(q, e[1], e[2]) / vol, l2 = det(e[0], q, e[2]) / vol, l3 = det(e[0], e[1], q) / vol;
          const double l0 = 1 - l1 - l2 - l3;
          if (l0 < -1e-12 || l1 < -1e-12 || l2 < -1e-12 || l3 < -1e-12) continue;
          const double lin = l0 * m.values[t[0]] + l1 * m.values[t[1]] + l2 * m.values[t[2]] + l3 * m.values[t[3]];
          const double p[3] = {x, y, z};
          worst = std::max(worst, std::abs(f.value(p) - lin));
        }
  }
  return worst;
}

TEST(MeshOctreeRefiner, OneShotPiecewiseLinearBoundsTheMeshErrorOverAllSamples) {
  const auto vol = test::makeVolume(kDims, 3);
  const auto f = vol.full();
  bool trilinearAloneMissed = false;
  for (double eps : {0.5, 2.0, 8.0}) {
    OctreeRefineSettings s;
    s.epsilon = eps;
    OctreeRefiner guaranteed(kDims, 3, s), trilinear(kDims, 3, s);
    guaranteed.refineOneShot(f, OneShotCheck::PiecewiseLinear);
    trilinear.refineOneShot(f, OneShotCheck::AllSamples);
    const TetMesh m = octreeTetSplit(guaranteed);
    const double err = meshErrorOverAllSamples(m, f);
    EXPECT_LE(err, eps + 1e-9);
    EXPECT_GT(err, 0.3 * eps);
    test::expectConformingBox(m, kDims);
    const double trilinearErr = meshErrorOverAllSamples(octreeTetSplit(trilinear), f);
    trilinearAloneMissed = trilinearAloneMissed || trilinearErr > eps;
    std::printf("eps %.2f: piecewise-linear check %zu vertices, error %.3f; trilinear check %zu vertices, mesh error %.3f\n", eps,
                m.pointCount(), err, octreeTetSplit(trilinear).pointCount(), trilinearErr);
  }
  EXPECT_TRUE(trilinearAloneMissed) << "the trilinear check alone already bounded the mesh error: the test shows nothing";
}

TEST(MeshOctreeRefiner, OneShotMidpointsChecksTheNineteenNewVertices) {
  const auto vol = test::makeVolume(kDims, 3);
  const auto f = vol.full();
  OctreeRefineSettings s;
  s.epsilon = 2.0;
  OctreeRefiner paper(kDims, 3, s), strict(kDims, 3, s);
  paper.refineOneShot(f, OneShotCheck::Midpoints);
  strict.refineOneShot(f, OneShotCheck::AllSamples);
  for (std::size_t i : paper.tree().leaves()) {
    const auto& n = paper.tree().node(i);
    const std::uint32_t h = paper.tree().cellSize(n);
    if (h >= 2) {
      EXPECT_LE(leafTrilinearError(paper.tree(), n, f, h / 2, false), 2.0);
    }
  }
  EXPECT_LE(paper.tree().keptCount(), strict.tree().keptCount());
}

TEST(MeshOctreeRefiner, ProgressiveThresholdFollowsEquation9AndChecksNewVertices) {
  const auto vol = test::makeVolume(kDims, 3);
  OctreeRefineSettings s;
  s.epsilon = 0.2;
  OctreeRefiner r(kDims, 3, s);
  for (int level = 0; level <= 3; ++level) {
    const auto f = vol.field(level);
    const auto rep = r.addLevel(f);
    EXPECT_EQ(rep.level, level);
    EXPECT_EQ(r.step(), level);
    if (level == 0) continue;
    EXPECT_NEAR(rep.epsilon, 0.2 * std::exp(3.0 - level), 1e-12);
    // Every leaf coarser than this step's lattice matches f_s at the new lattice vertices.
    const std::uint32_t spacing = 1u << (3 - level);
    for (std::size_t i : r.tree().leaves()) {
      const auto& n = r.tree().node(i);
      if (r.tree().cellSize(n) > spacing) {
        EXPECT_LE(leafTrilinearError(r.tree(), n, f, spacing, true), rep.epsilon);
      }
    }
  }
  EXPECT_THROW(r.addLevel(vol.full()), InvalidArgument);
}

TEST(MeshOctreeRefiner, ProgressiveTreeOnlyGrowsAndVerticesCarryTheCurrentField) {
  const auto vol = test::makeVolume(kDims, 3);
  OctreeRefineSettings s;
  s.epsilon = 0.05;
  OctreeRefiner r(kDims, 3, s);
  std::vector<std::uint8_t> kept;
  std::size_t leaves = 0;
  for (int level = 0; level <= 3; ++level) {
    const auto f = vol.field(level);
    r.addLevel(f);
    const auto& now = r.tree().keptMask();
    if (!kept.empty()) {
      for (std::size_t i = 0; i < now.size(); ++i) ASSERT_GE(now[i], kept[i]) << "vertex " << i << " was removed";
    }
    EXPECT_GE(r.tree().leafCount(), leaves);
    if (level > 0) {
      EXPECT_GT(r.tree().leafCount(), leaves) << "level " << level << " refined nothing";
    }
    kept = now;
    leaves = r.tree().leafCount();
    const TetMesh m = octreeTetSplit(r);
    for (std::size_t i = 0; i < m.pointCount(); i += 7) ASSERT_NEAR(m.values[i], f.value(m.points[i]), 1e-9);
  }
}

TEST(MeshOctreeRefiner, ProgressiveFromTheStreamDecoderChannelByChannel) {
  const auto vol = test::makeVolume(kDims, 3);
  grid::Grid g = grid::Grid::filled(kDims);
  for (std::size_t k = 0; k < kDims[2]; ++k)
    for (std::size_t j = 0; j < kDims[1]; ++j)
      for (std::size_t i = 0; i < kDims[0]; ++i) g.values[g.linearIndex({i, j, k})] = test::blobs(double(i), double(j), double(k));
  compress::CompressSettings cs;
  cs.levels = 3;
  cs.target = compress::TargetKind::KeepFraction;
  cs.targetValue = 0.2;
  const auto bytes = compress::compressGrid(g, cs);
  stream::StreamDecoder dec;
  OctreeRefineSettings s;
  s.epsilon = 0.02;
  s.relativeEpsilon = true;
  std::unique_ptr<OctreeRefiner> r;
  std::size_t fed = 0, steps = 0;
  for (std::size_t off = 0; off < bytes.size(); off += 97) {
    ASSERT_TRUE(dec.feed(std::span(bytes).subspan(off, std::min<std::size_t>(97, bytes.size() - off))));
    if (!r && dec.headerReady()) {
      const auto& plan = dec.plan();
      s.valueRange = dec.header().valueMax - dec.header().valueMin;
      r = std::make_unique<OctreeRefiner>(plan.sampleDims, plan.layout.levels, s);
    }
    while (r && fed < dec.channelsDecoded()) {
      ++fed;
      const auto rep = r->addLevel(dec.field(fed));
      EXPECT_EQ(rep.level, int(fed) - 1);
      ++steps;
    }
  }
  ASSERT_TRUE(r);
  EXPECT_EQ(steps, 4u);
  EXPECT_EQ(r->step(), 3);
  EXPECT_NEAR(r->epsilon(3), 0.02 * (dec.header().valueMax - dec.header().valueMin), 1e-12);
  const auto f = dec.field(4);
  const TetMesh m = octreeTetSplit(*r);
  for (std::size_t i = 0; i < m.pointCount(); i += 5) EXPECT_NEAR(m.values[i], f.value(m.points[i]), 1e-9);
}

TEST(MeshOctreeRefiner, BudgetIsMetWithTheWorstCellsFirst) {
  // Borders 4 past a multiple of 8: the border cells are whole cells of size 4, so a split next
  // to the border does not force a layer of unit cells along it (which can make the count jump
  // past a budget by thousands at once; the budget is still met, but less of it is used).
  const std::vector<std::size_t> dims{37, 29, 21};
  const auto vol = test::makeVolume(dims, 3);
  const auto f = vol.full();
  double previousError = 1e300;
  EXPECT_LT(octreeTetSplitCount(OctreeRefiner(dims, 3).tree()), 2000u); // the level-0 cells
  for (std::size_t budget : {3000u, 8000u, 30000u}) {
    OctreeRefiner r(dims, 3);
    r.refineToBudget(f, budget);
    const std::size_t tets = octreeTetSplit(r).tetCount();
    EXPECT_LE(tets, budget);
    EXPECT_GE(tets, budget * 8 / 10) << "budget " << budget << " left unused";
    double worst = 0;
    for (std::size_t i : r.tree().leaves()) worst = std::max(worst, leafTrilinearError(r.tree(), r.tree().node(i), f, 1, false));
    EXPECT_LT(worst, previousError);
    previousError = worst;
  }
}

TEST(MeshOctreeRefiner, ConstraintsKeepEveryLatticeVertexWithinTheirWidth) {
  const auto vol = test::makeVolume(kDims, 3);
  constraint::Polyline p;
  p.rank = 3;
  p.coords = {2.5, 3.0, 4.0, 20.0, 18.2, 9.7, 30.0, 5.0, 17.0};
  p.values = {1.0, 2.0, 3.0};
  p.width = 1.6;
  OctreeRefineSettings s;
  s.epsilon = 1e9; // no refinement by the field
  s.constraints = {p};
  OctreeRefiner r(kDims, 3, s);
  for (int level = 0; level <= 3; ++level) r.addLevel(vol.field(level));
  std::size_t near = 0;
  for (std::uint32_t z = 0; z < kDims[2]; ++z)
    for (std::uint32_t y = 0; y < kDims[1]; ++y)
      for (std::uint32_t x = 0; x < kDims[0]; ++x) {
        double best = 1e300;
        for (int sgm = 0; sgm < 2; ++sgm) {
          const double* a = &p.coords[3 * sgm];
          const double* b = &p.coords[3 * sgm + 3];
          double ab2 = 0, t = 0;
          for (int k = 0; k < 3; ++k) ab2 += (b[k] - a[k]) * (b[k] - a[k]);
          const double q[3] = {double(x), double(y), double(z)};
          for (int k = 0; k < 3; ++k) t += (q[k] - a[k]) * (b[k] - a[k]);
          t = std::clamp(t / ab2, 0.0, 1.0);
          double d2 = 0;
          for (int k = 0; k < 3; ++k) d2 += std::pow(q[k] - a[k] - t * (b[k] - a[k]), 2);
          best = std::min(best, d2);
        }
        if (best <= p.width * p.width) {
          ++near;
          EXPECT_TRUE(r.tree().isKept(x, y, z)) << x << "," << y << "," << z;
        }
      }
  EXPECT_GT(near, 300u);
  // Far from the path the mesh stays coarse: few vertices besides those near the path.
  const OctreeRefiner none(kDims, 3);
  EXPECT_LT(r.tree().keptCount(), none.tree().keptCount() + 4 * near);
}

TEST(MeshOctreeRefiner, RelativeEpsilonIsAFractionOfTheRange) {
  const auto vol = test::makeVolume(kDims, 3);
  OctreeRefineSettings s;
  s.epsilon = 0.01;
  s.relativeEpsilon = true;
  s.valueRange = 250.0;
  OctreeRefiner r(kDims, 3, s);
  EXPECT_DOUBLE_EQ(r.refineOneShot(vol.full()).epsilon, 2.5);
  OctreeRefineSettings own = s;
  own.valueRange = std::numeric_limits<double>::quiet_NaN();
  OctreeRefiner q(kDims, 3, own);
  const double eps = q.refineOneShot(vol.full()).epsilon;
  EXPECT_GT(eps, 0.01 * 90);  // the blobs span about 100 … 116
  EXPECT_LT(eps, 0.01 * 130);
}

TEST(MeshOctreeRefiner, RejectsBadArguments) {
  EXPECT_THROW(OctreeRefiner({9, 9}, 2), InvalidArgument);
  OctreeRefineSettings s;
  s.epsilon = -1;
  EXPECT_THROW(OctreeRefiner({9, 9, 9}, 2, s), InvalidArgument);
  s.epsilon = 1;
  constraint::Polyline p;
  p.rank = 2;
  p.coords = {1, 1};
  p.values = {0};
  s.constraints = {p};
  EXPECT_THROW(OctreeRefiner({9, 9, 9}, 2, s), InvalidArgument);
  const auto vol = test::makeVolume({9, 9, 9}, 2);
  OctreeRefiner r({9, 9, 9}, 2);
  r.addLevel(vol.field(0));
  EXPECT_THROW(r.refineOneShot(vol.full()), InvalidArgument);
  EXPECT_THROW(r.refineToBudget(vol.full(), 100), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
