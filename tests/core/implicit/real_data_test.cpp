// SPDX-License-Identifier: AGPL-3.0-or-later
// The implicit reconstructions on the sample data, whose integer values hit τ exactly at many
// vertices (the degenerate case): isolines and regions of the DEM, watertight isosurfaces of the
// MRI.
#include "../test_data.hpp"
#include "splinewave/implicit/grid_isosurface.hpp"
#include "splinewave/implicit/interior_volume.hpp"
#include "splinewave/implicit/interpolating_field.hpp"
#include "splinewave/implicit/isolines.hpp"
#include "splinewave/implicit/regions.hpp"
#include "splinewave/mesh/octree_refiner.hpp"
#include "splinewave/mesh/octree_tet_split.hpp"
#include "splinewave/mesh/uniform_grid_mesh.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include "tri_mesh_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

namespace splinewave::implicit {
namespace {

using test::projectedArea;

TEST(RealData, DemIsolinesEndOnTheBorderAndRegionsTile) {
  const grid::Grid dem = io::readGrid(test::sampleDataPath("terrain/jacksboro_fault_dem.tif"));
  ASSERT_EQ(dem.rank(), 2u);
  grid::NdArray samples(dem.dims);
  samples.data = dem.values;
  const wavelet::BSplineField field = interpolatingField(samples);
  const mesh::TriMesh grid = mesh::uniformGridTriMesh(dem.dims, dem.values);
  const auto [lo, hi] = std::minmax_element(dem.values.begin(), dem.values.end());
  // Whole-metre levels: vertices with f == τ occur all over the map.
  const double taus[] = {std::round(*lo + 0.3 * (*hi - *lo)), std::round(*lo + 0.6 * (*hi - *lo))};
  const double nx = double(dem.dims[0] - 1), ny = double(dem.dims[1] - 1);
  for (Method method : {Method::BSpline, Method::Linear}) {
    const auto lines = extractIsolines(grid, &field, taus, method);
    std::size_t closed = 0;
    for (const auto& line : lines) {
      ASSERT_FALSE(line.points.empty());
      if (line.closed) {
        ++closed;
        continue;
      }
      for (const auto* p : {&line.points.front(), &line.points.back()}) {
        const bool border = (*p)[0] < 1e-9 || (*p)[1] < 1e-9 || (*p)[0] > nx - 1e-9 || (*p)[1] > ny - 1e-9;
        EXPECT_TRUE(border) << methodName(method) << " open isoline ends inside at " << (*p)[0] << ", " << (*p)[1];
      }
    }
    EXPECT_GT(closed, 0u);
    const Regions r = splitRegions(grid, &field, taus[0], method);
    EXPECT_NEAR(projectedArea(r.interior) + projectedArea(r.exterior), nx * ny, 1e-9 * nx * ny);
  }
}

/// Directed edges of \p s without exactly one opposite, ignoring edges on the volume's border.
std::size_t unmatchedInsideEdges(const IndexedSurface& s, const std::vector<std::size_t>& dims) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(3 * s.triangles.size());
  for (const auto& t : s.triangles)
    for (int i = 0; i < 3; ++i) edges.push_back({t[std::size_t(i)], t[std::size_t((i + 1) % 3)]});
  std::sort(edges.begin(), edges.end());
  auto onBorder = [&](std::uint32_t v) {
    const auto& p = s.points[v];
    for (int a = 0; a < 3; ++a)
      if (p[std::size_t(a)] == 0.0 || p[std::size_t(a)] == double(dims[std::size_t(a)] - 1)) return true;
    return false;
  };
  std::size_t bad = 0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const auto [a, b] = edges[i];
    if (onBorder(a) && onBorder(b)) continue;
    const bool duplicate = (i + 1 < edges.size() && edges[i + 1] == edges[i]) || (i > 0 && edges[i - 1] == edges[i]);
    const auto range = std::equal_range(edges.begin(), edges.end(), std::make_pair(b, a));
    bad += duplicate || range.second - range.first != 1;
  }
  return bad;
}

/// The block of \p dims samples of \p mri from corner \p lo.
grid::NdArray mriBlock(const grid::Grid& mri, const std::vector<std::size_t>& lo, const std::vector<std::size_t>& dims) {
  grid::NdArray block(dims);
  for (std::size_t k = 0; k < dims[2]; ++k)
    for (std::size_t j = 0; j < dims[1]; ++j)
      for (std::size_t i = 0; i < dims[0]; ++i)
        block.data[i + dims[0] * (j + dims[1] * k)] =
            mri.values[(lo[0] + i) + mri.dims[0] * ((lo[1] + j) + mri.dims[1] * (lo[2] + k))];
  return block;
}

TEST(RealData, MriIsosurfacesAreWatertight) {
  const grid::Grid mri = io::readGrid(test::sampleDataPath("volume/colin27_t1_1mm.nii.gz"));
  ASSERT_EQ(mri.rank(), 3u);
  // A block through the middle of the head keeps the test quick; τ = 40 is a sample value.
  const std::vector<std::size_t> lo = {40, 50, 40}, dims = {100, 110, 90};
  const grid::NdArray block = mriBlock(mri, lo, dims);
  ASSERT_GT(std::count(block.data.begin(), block.data.end(), 40.0), 100);
  const wavelet::BSplineField field = interpolatingField(block);
  for (Method method : {Method::BSpline, Method::Linear, Method::MarchingCubes}) {
    const IndexedSurface s = gridIsosurface(block, &field, 40.0, method);
    ASSERT_GT(s.triangles.size(), 10000u);
    EXPECT_EQ(unmatchedInsideEdges(s, dims), 0u) << methodName(method);
  }
}

TEST(RealData, MriInteriorAndExteriorVolumesFillTheBox) {
  // Default settings of `splinewave region` (ε_rel = 0.1, the level set seen at every sample,
  // cuts within 0.01 samples of the B-spline, volumes corrected to it) on a block of the MRI.
  const grid::Grid mri = io::readGrid(test::sampleDataPath("volume/colin27_t1_1mm.nii.gz"));
  const std::vector<std::size_t> lo = {0, 60, 60}, dims = {48, 40, 36};
  const grid::NdArray block = mriBlock(mri, lo, dims);
  const wavelet::BSplineField field = interpolatingField(block);
  mesh::OctreeRefineSettings settings;
  settings.epsilon = 0.1;
  settings.relativeEpsilon = true;
  settings.isovalue = 40.0;
  mesh::OctreeRefiner refiner(dims, wavelet::planTransform(dims, 4).layout.levels, settings);
  refiner.refineOneShot(field, mesh::OneShotCheck::PiecewiseLinear);
  const mesh::TetMesh tets = mesh::octreeTetSplit(refiner);
  const Volumes v = splitVolume(tets, &field, 40.0);
  const double box = double(dims[0] - 1) * double(dims[1] - 1) * double(dims[2] - 1);
  std::printf("%zu tetrahedra → %zu + %zu; %zu edges bisected in %zu rounds, %zu cut, %zu unresolved (≤ %.3g)\n"
              "interior %.6f + exterior %.6f − box = %.3g\n",
              tets.tetCount(), v.interior.tetCount(), v.exterior.tetCount(), v.refinement.bisectedEdges,
              v.refinement.rounds, v.refinement.cutTetrahedra, v.refinement.unresolvedTetrahedra,
              v.refinement.unresolvedDeviation, v.interiorVolume, v.exteriorVolume, v.interiorVolume + v.exteriorVolume - box);
  EXPECT_GT(v.interiorVolume, 0.05 * box);
  EXPECT_GT(v.exteriorVolume, 0.05 * box);
  EXPECT_NEAR(v.interiorVolume + v.exteriorVolume, box, 1e-11 * box);
  EXPECT_NEAR(mesh::totalVolume(v.interior) + mesh::totalVolume(v.exterior), box, 1e-11 * box);
}

} // namespace
} // namespace splinewave::implicit
