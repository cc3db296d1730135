// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A decomposed function kept in one array in the Mallat layout (paper §2.1, Fig. 3): level j's
/// step leaves c_j in the low corner of the box scalingDims(j + 1) and its 2^D − 1 detail
/// sub-bands beside it, recursively down to c_0. The same coefficients as a Pyramid (pyramid.hpp)
/// without one array per sub-band, so the transform of a grid costs one float64 array.
#include "splinewave/wavelet/pyramid.hpp"

#include <cstddef>
#include <vector>

namespace splinewave::wavelet {

struct MallatPyramid {
  PyramidLayout layout;
  grid::NdArray coefficients; ///< dims layout.scalingDims(layout.levels)
};

/// Where a Fig. 7 band lies in the Mallat array: the box [lo, lo + size).
struct BandBox {
  std::vector<std::size_t> lo, size;
};
/// The box of level \p level's band \p band (1 … 2^D − 1), or of the coarse scaling
/// coefficients c_0 for level −1 (band ignored).
BandBox mallatBandBox(const PyramidLayout& layout, int level, std::size_t band);

/// Calls f(offset, length) for every axis-0 run of \p box in an array of \p dims, in the box's
/// array order (axis 0 fastest): the order of the band in the Fig. 7 vector.
template <class F>
void forEachBoxRun(const std::vector<std::size_t>& dims, const BandBox& box, F&& f) {
  const std::size_t rank = dims.size();
  for (std::size_t a = 0; a < rank; ++a)
    if (box.size[a] == 0) return;
  std::vector<std::size_t> idx(rank, 0);
  while (true) {
    std::size_t off = 0;
    for (std::size_t a = rank; a-- > 0;) off = off * dims[a] + box.lo[a] + idx[a];
    f(off, box.size[0]);
    std::size_t a = 1;
    for (; a < rank; ++a) {
      if (++idx[a] < box.size[a]) break;
      idx[a] = 0;
    }
    if (a >= rank) break;
  }
}

/// Calls f(channel, weightIndex, box) for every band in Fig. 7 order: channel 0 (the coarse
/// coefficients, weight index 0), then level j's bands b = 1 … 2^D − 1 (channel j + 1, weight
/// index 1 + j (2^D − 1) + b − 1, as codec::bandWeights() numbers them).
template <class F>
void forEachBand(const PyramidLayout& layout, F&& f) {
  f(std::size_t(0), std::size_t(0), mallatBandBox(layout, -1, 0));
  std::size_t w = 1;
  for (int j = 0; j < layout.levels; ++j)
    for (std::size_t b = 1; b <= layout.bandCount(); ++b, ++w) f(std::size_t(j) + 1, w, mallatBandBox(layout, j, b));
}

/// Decomposes the finest-level coefficients c_M (dims scalingDims(M)) in place into the Mallat
/// layout: bit for bit decompose()'s coefficients, holding \p finest plus a copy of c_{M−1}
/// (1 / 2^D of it) while the coarser levels are decomposed.
MallatPyramid decomposeMallat(grid::NdArray&& finest, const PyramidLayout& layout);

/// Grows \p a in place to \p dims (each at least a's): every value keeps its multi-index, as
/// insertBlock() into a new array would put it, without the second array; the new entries are
/// unspecified. Reserve the larger size in a.data first and no reallocation happens.
void embedInPlace(grid::NdArray& a, const std::vector<std::size_t>& dims);

/// The same coefficients as a Pyramid of separate arrays (a copy): decompose()'s result.
Pyramid toPyramid(const MallatPyramid& mallat);

/// The Fig. 7 vector of \p mallat: ChannelLayout::flatten() of toPyramid(), without the pyramid.
std::vector<double> flattenMallat(const MallatPyramid& mallat);

} // namespace splinewave::wavelet
