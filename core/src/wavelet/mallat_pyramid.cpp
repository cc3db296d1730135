// SPDX-License-Identifier: AGPL-3.0-or-later
// The pyramid in one Mallat array (paper §2.1): decomposition in place, level by level, and the
// band boxes that map it to Fig. 7's channel order.
#include "splinewave/wavelet/mallat_pyramid.hpp"

#include "in_place_lines.hpp"

#include <algorithm>
#include <cassert>

namespace splinewave::wavelet {

BandBox mallatBandBox(const PyramidLayout& layout, int level, std::size_t band) {
  BandBox box;
  const std::size_t rank = layout.rank();
  box.lo.assign(rank, 0);
  if (level < 0) {
    box.size = layout.scalingDims(0);
    return box;
  }
  const std::vector<std::size_t> coarse = layout.scalingDims(level);
  box.size.resize(rank);
  for (std::size_t a = 0; a < rank; ++a) {
    const bool detail = (band >> a) & 1;
    box.lo[a] = detail ? coarse[a] : 0;
    box.size[a] = detail ? layout.intervals(a, level) : coarse[a];
  }
  return box;
}

MallatPyramid decomposeMallat(grid::NdArray&& finest, const PyramidLayout& layout) {
  assert(finest.dims == layout.scalingDims(layout.levels));
  MallatPyramid m{layout, std::move(finest)};
  if (layout.levels == 0) return m;
  analyzeInPlace(m.coefficients, layout, layout.levels - 1);
  const std::vector<std::size_t> origin(layout.rank(), 0);
  for (int j = layout.levels - 2; j >= 0; --j) {
    // c_{j+1} is a box of the big array: decomposed contiguously, as decompose() does, then put back.
    grid::NdArray low = extractBlock(m.coefficients, origin, layout.scalingDims(j + 1));
    analyzeInPlace(low, layout, j);
    insertBlock(m.coefficients, low, origin);
  }
  return m;
}

void embedInPlace(grid::NdArray& a, const std::vector<std::size_t>& dims) {
  assert(dims.size() == a.rank());
  a.data.resize(grid::NdArray::count(dims));
  std::vector<std::size_t> cur = a.dims;
  for (std::size_t axis = 0; axis < dims.size(); ++axis)
    if (cur[axis] != dims[axis])
      detail::growAxis(a.data.data(), cur, axis, dims[axis], [](std::size_t r) { return r; }, [](double*) {});
  a.dims = dims;
}

Pyramid toPyramid(const MallatPyramid& mallat) {
  const PyramidLayout& layout = mallat.layout;
  Pyramid p;
  p.layout = layout;
  p.details.resize(std::size_t(layout.levels));
  forEachBand(layout, [&](std::size_t channel, std::size_t, const BandBox& box) {
    grid::NdArray a = extractBlock(mallat.coefficients, box.lo, box.size);
    if (channel == 0) p.coarse = std::move(a);
    else p.details[channel - 1].push_back(std::move(a));
  });
  return p;
}

std::vector<double> flattenMallat(const MallatPyramid& mallat) {
  std::vector<double> flat(mallat.layout.coefficientCount());
  std::size_t pos = 0;
  const double* src = mallat.coefficients.data.data();
  forEachBand(mallat.layout, [&](std::size_t, std::size_t, const BandBox& box) {
    forEachBoxRun(mallat.coefficients.dims, box, [&](std::size_t off, std::size_t len) {
      std::copy_n(src + off, len, flat.data() + pos);
      pos += len;
    });
  });
  return flat;
}

} // namespace splinewave::wavelet
