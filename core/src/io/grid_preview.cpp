// SPDX-License-Identifier: AGPL-3.0-or-later
// A first picture of a grid file of any size (see grid_preview.hpp).
#include "splinewave/io/grid_preview.hpp"

#include "path_util.hpp"

#include "splinewave/error.hpp"
#include "splinewave/io/gdal_io.hpp"
#include "splinewave/io/nifti_io.hpp"

namespace splinewave::io {

namespace {

/// The samples of \p g nearest the points of \p lattice, with the geometry scaled.
grid::Grid pickLattice(grid::Grid g, const grid::SubLattice& lattice) {
  if (lattice.full()) return g;
  std::vector<double> values(lattice.size());
  std::vector<std::uint8_t> noData(g.noData.empty() ? 0 : lattice.size());
  std::vector<std::size_t> index(g.rank(), 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::size_t source = 0, stride = 1;
    for (std::size_t a = 0; a < g.rank(); ++a) {
      source += lattice.nearestSample(a, index[a], g.dims[a]) * stride;
      stride *= g.dims[a];
    }
    values[i] = g.values[source];
    if (!noData.empty()) noData[i] = g.noData[source];
    for (std::size_t a = 0; a < index.size() && ++index[a] == lattice.dims[a]; ++a) index[a] = 0;
  }
  g.values = std::move(values);
  g.noData = std::move(noData);
  g.dims = lattice.dims;
  grid::placeOnSubLattice(g, lattice);
  return g;
}

} // namespace

GridPreview readGridPreview(const std::string& path, std::size_t maxPerAxis, std::size_t maxPoints,
                            const ReadOptions& options) {
  if (maxPerAxis < 2) throw InvalidArgument("maxPerAxis: a lattice needs at least 2 points per axis");
  return readGridPreview(
      path, [&](const std::vector<std::size_t>& dims) { return grid::subLattice(dims, maxPerAxis, maxPoints); }, options);
}

GridPreview readGridPreview(const std::string& path, const grid::LatticeChoice& choose, const ReadOptions& options) {
  GridPreview p;
  switch (detail::inputFormat(path)) {
  case detail::InputFormat::Gdal: p.grid = readGdalLattice(path, choose, p.fullDims); break;
  case detail::InputFormat::Nifti: p.grid = readNiftiLattice(path, choose, p.fullDims); break;
  default: { // no partial reader: the whole grid, then the lattice's samples
    grid::Grid whole = readGrid(path, options);
    p.fullDims = whole.dims;
    p.grid = pickLattice(std::move(whole), choose(p.fullDims));
  }
  }
  p.lattice = choose(p.fullDims);
  return p;
}

} // namespace splinewave::io
