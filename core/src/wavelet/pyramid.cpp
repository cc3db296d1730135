// SPDX-License-Identifier: AGPL-3.0-or-later
// N-D linear-time wavelet decomposition / reconstruction (paper §2.1, Fig. 3, eqs. 2–5).
//
// Per axis and level: c_j = Φ_j⁻¹ (Pᵀ Φ_{j+1}) c_{j+1}, d_j = Ψ_j⁻¹ (Qᵀ Φ_{j+1}) c_{j+1};
// reconstruction c_{j+1} = P c_j + Q d_j. All matrices banded; the Gram solves are banded
// Cholesky. Tensor products: the 1-D steps are applied along each axis in turn, giving the
// Mallat block layout [c | d] per axis, whose 2^D blocks are the level's sub-bands.
#include "splinewave/wavelet/pyramid.hpp"

#include "splinewave/wavelet/mallat_pyramid.hpp"
#include "splinewave/wavelet/operators.hpp"

#include <cassert>
#include <numeric>

namespace splinewave::wavelet {

std::vector<std::size_t> PyramidLayout::scalingDims(int level) const {
  std::vector<std::size_t> d(rank());
  for (std::size_t a = 0; a < rank(); ++a) d[a] = intervals(a, level) + std::size_t(order) - 1;
  return d;
}

std::vector<std::size_t> PyramidLayout::bandDims(int level, std::size_t band) const {
  std::vector<std::size_t> d(rank());
  for (std::size_t a = 0; a < rank(); ++a)
    d[a] = (band >> a) & 1 ? intervals(a, level) : intervals(a, level) + std::size_t(order) - 1;
  return d;
}

std::size_t PyramidLayout::coefficientCount() const { return grid::NdArray::count(scalingDims(levels)); }

namespace {

/// Calls f(offsetInA, offsetInBlock, runLength) for every contiguous axis-0 run of a box.
template <class F>
void forEachRun(const std::vector<std::size_t>& dims, const std::vector<std::size_t>& lo,
                const std::vector<std::size_t>& size, F&& f) {
  const std::size_t rank = dims.size();
  if (grid::NdArray::count(size) == 0) return;
  std::vector<std::size_t> idx(rank, 0);
  std::size_t blockOffset = 0;
  while (true) {
    std::size_t off = 0;
    for (std::size_t a = rank; a-- > 0;) off = off * dims[a] + lo[a] + idx[a];
    f(off, blockOffset, size[0]);
    blockOffset += size[0];
    std::size_t a = 1;
    for (; a < rank; ++a) {
      if (++idx[a] < size[a]) break;
      idx[a] = 0;
    }
    if (a >= rank) break;
  }
}

AxisLines linesOf(const std::vector<std::size_t>& dims, std::size_t axis) {
  AxisLines l;
  l.inner = 1;
  for (std::size_t a = 0; a < axis; ++a) l.inner *= dims[a];
  l.outer = 1;
  for (std::size_t a = axis + 1; a < dims.size(); ++a) l.outer *= dims[a];
  l.lineLength = dims[axis];
  return l;
}

/// Applies a banded operator along \p axis of \p x: returns (⊗ … A …) x.
grid::NdArray applyAxis(const BandedRows& a, const grid::NdArray& x, std::size_t axis) {
  grid::NdArray y;
  y.dims = x.dims;
  y.dims[axis] = a.rows();
  y.data.assign(grid::NdArray::count(y.dims), 0.0);
  a.applyAlongAxis(x.data.data(), linesOf(x.dims, axis), 0, y.data.data(), linesOf(y.dims, axis), 0, false);
  return y;
}

double quadraticForm(const grid::NdArray& x, const std::vector<const BandedRows*>& grams) {
  grid::NdArray y = x;
  for (std::size_t a = 0; a < x.rank(); ++a) y = applyAxis(*grams[a], y, a);
  return std::inner_product(x.data.begin(), x.data.end(), y.data.begin(), 0.0);
}

} // namespace

grid::NdArray extractBlock(const grid::NdArray& a, const std::vector<std::size_t>& lo,
                           const std::vector<std::size_t>& size) {
  grid::NdArray b(size);
  forEachRun(a.dims, lo, size, [&](std::size_t off, std::size_t boff, std::size_t len) {
    std::copy(a.data.begin() + std::ptrdiff_t(off), a.data.begin() + std::ptrdiff_t(off + len),
              b.data.begin() + std::ptrdiff_t(boff));
  });
  return b;
}

void insertBlock(grid::NdArray& a, const grid::NdArray& block, const std::vector<std::size_t>& lo) {
  forEachRun(a.dims, lo, block.dims, [&](std::size_t off, std::size_t boff, std::size_t len) {
    std::copy(block.data.begin() + std::ptrdiff_t(boff), block.data.begin() + std::ptrdiff_t(boff + len),
              a.data.begin() + std::ptrdiff_t(off));
  });
}

Pyramid decompose(const grid::NdArray& finest, const PyramidLayout& layout) { return decompose(grid::NdArray(finest), layout); }

Pyramid decompose(grid::NdArray&& finest, const PyramidLayout& layout) {
  assert(finest.dims == layout.scalingDims(layout.levels));
  Pyramid pyr;
  pyr.layout = layout;
  pyr.details.resize(std::size_t(layout.levels));
  const std::size_t rank = layout.rank();
  grid::NdArray cur = std::move(finest);
  for (int j = layout.levels - 1; j >= 0; --j) {
    analyzeInPlace(cur, layout, j); // no second array of the level's size
    // Split the Mallat layout into the scaling block and the 2^D − 1 detail sub-bands.
    auto& bands = pyr.details[std::size_t(j)];
    bands.resize(layout.bandCount());
    for (std::size_t b = 1; b <= layout.bandCount(); ++b) {
      const BandBox box = mallatBandBox(layout, j, b);
      bands[b - 1] = extractBlock(cur, box.lo, box.size);
    }
    cur = extractBlock(cur, std::vector<std::size_t>(rank, 0), layout.scalingDims(j));
  }
  pyr.coarse = std::move(cur);
  return pyr;
}

grid::NdArray reconstruct(const Pyramid& pyr, int level) {
  const PyramidLayout& layout = pyr.layout;
  assert(level >= 0 && level <= layout.levels);
  const std::size_t rank = layout.rank();
  grid::NdArray cur = pyr.coarse;
  for (int j = 0; j < level; ++j) {
    grid::NdArray mallat(layout.scalingDims(j + 1));
    insertBlock(mallat, cur, std::vector<std::size_t>(rank, 0));
    cur = grid::NdArray();
    std::vector<std::size_t> lo(rank);
    for (std::size_t b = 1; b <= layout.bandCount(); ++b) {
      for (std::size_t a = 0; a < rank; ++a) lo[a] = (b >> a) & 1 ? layout.scalingDims(j)[a] : 0;
      insertBlock(mallat, pyr.details[std::size_t(j)][b - 1], lo);
    }
    synthesizeInPlace(mallat, layout, j);
    cur = std::move(mallat);
  }
  return cur;
}

std::vector<double> channelEnergies(const Pyramid& pyr) {
  const PyramidLayout& layout = pyr.layout;
  const std::size_t rank = layout.rank();
  std::vector<double> energy(std::size_t(layout.levels) + 1, 0.0);
  std::vector<const BandedRows*> grams(rank);
  std::vector<std::shared_ptr<const BandedRows>> keep(rank);
  for (std::size_t a = 0; a < rank; ++a) {
    keep[a] = cachedGram(layout.order, layout.intervals(a, 0));
    grams[a] = keep[a].get();
  }
  energy[0] = quadraticForm(pyr.coarse, grams);
  for (int j = 0; j < layout.levels; ++j) {
    std::vector<std::shared_ptr<const LevelOperators>> ops(rank);
    for (std::size_t a = 0; a < rank; ++a) ops[a] = levelOperators(layout.order, layout.intervals(a, j));
    for (std::size_t b = 1; b <= layout.bandCount(); ++b) {
      for (std::size_t a = 0; a < rank; ++a) grams[a] = (b >> a) & 1 ? &ops[a]->psi : &ops[a]->phiCoarse;
      energy[std::size_t(j) + 1] += quadraticForm(pyr.details[std::size_t(j)][b - 1], grams);
    }
  }
  return energy;
}

} // namespace splinewave::wavelet
