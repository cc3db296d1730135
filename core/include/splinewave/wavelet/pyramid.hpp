// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// N-D tensor-product wavelet pyramid: linear-time decomposition and reconstruction (paper §2.1,
/// Fig. 3, eqs. 2–4). One level at a time over all axes; the 2^D − 1 detail sub-bands of a level
/// form one channel (Fig. 7). Levels are numbered j = 0 (coarsest) … M (finest); see operators.hpp.
#include "splinewave/grid/nd_array.hpp"

#include <cstddef>
#include <vector>

namespace splinewave::wavelet {

/// Shape of a pyramid: order k, M levels, n_0 coarse intervals per axis (n_j = n_0 · 2^j).
struct PyramidLayout {
  int order = 4;
  int levels = 0;                          ///< M: number of detail levels
  std::vector<std::size_t> coarseIntervals; ///< n_0 per axis

  std::size_t rank() const { return coarseIntervals.size(); }
  /// n_j along \p axis.
  std::size_t intervals(std::size_t axis, int level) const { return coarseIntervals[axis] << level; }
  /// Scaling coefficient dims of level j: n_j + k − 1 per axis.
  std::vector<std::size_t> scalingDims(int level) const;
  /// Number of detail sub-bands per level, 2^D − 1. Band b ∈ [1, 2^D) has bit a set when it is a
  /// wavelet (detail) axis a and clear when it is a scaling axis.
  std::size_t bandCount() const { return (std::size_t(1) << rank()) - 1; }
  /// Dims of sub-band \p band of level j: n_j on detail axes, n_j + k − 1 on scaling axes.
  std::vector<std::size_t> bandDims(int level, std::size_t band) const;
  /// Total number of coefficients (scaling + all details) = product of finest scaling dims.
  std::size_t coefficientCount() const;
};

/// The coefficients of a decomposed function.
struct Pyramid {
  PyramidLayout layout;
  grid::NdArray coarse;                            ///< level-0 scaling coefficients
  std::vector<std::vector<grid::NdArray>> details; ///< details[j][band − 1], j = 0 … M − 1
};

/// Decomposes finest-level coefficients c_M (dims scalingDims(M)) into a pyramid.
Pyramid decompose(const grid::NdArray& finest, const PyramidLayout& layout);
/// The same, transforming \p finest in place (no copy of the finest level).
Pyramid decompose(grid::NdArray&& finest, const PyramidLayout& layout);

/// Reconstructs the scaling coefficients c_s of level \p level (0 … M) from the coarse
/// coefficients and the detail levels below \p level (finer details are ignored): the
/// progressive client's view after receiving channels 0 … level.
grid::NdArray reconstruct(const Pyramid& pyramid, int level);

/// One reconstruction step in place: \p mallat (dims scalingDims(level + 1)) holds c_level in its
/// low corner and the detail sub-bands of \p level in the Mallat layout (band b at offset
/// coarseSize on its detail axes); on return it holds c_{level+1} = P c_level + Q d_level, bit
/// for bit what reconstruct() computes, with a scratch of a few MB instead of a second array.
void synthesizeInPlace(grid::NdArray& mallat, const PyramidLayout& layout, int level);

/// One decomposition step in place: \p mallat (dims scalingDims(level + 1)) holds c_{level+1};
/// on return it holds c_level in its low corner and the detail sub-bands of \p level in the
/// Mallat layout (as synthesizeInPlace() reads them), bit for bit what decompose() computes,
/// with a scratch of a few MB instead of a second array.
void analyzeInPlace(grid::NdArray& mallat, const PyramidLayout& layout, int level);

/// Energy of each channel by eq. (5): entry 0 is cᵀ Φ_0 c (Kronecker Gram), entry j + 1 is
/// Σ_b d_bᵀ (⊗ Φ_j / Ψ_j) d_b. Their sum is ‖f‖²_{L2([0,1]^D)}.
std::vector<double> channelEnergies(const Pyramid& pyramid);

/// Copies the box [lo, lo + size) of \p a into a new array.
grid::NdArray extractBlock(const grid::NdArray& a, const std::vector<std::size_t>& lo,
                           const std::vector<std::size_t>& size);
/// Writes \p block into \p a at offset \p lo.
void insertBlock(grid::NdArray& a, const grid::NdArray& block, const std::vector<std::size_t>& lo);

} // namespace splinewave::wavelet
