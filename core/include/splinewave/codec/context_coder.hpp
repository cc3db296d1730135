// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Context-modelling entropy coder for quantised wavelet coefficients (stream coder id 1; the
/// paper's Huffman/run-length coder of coefficient_coder.hpp stays coder id 0). Same integers,
/// same Fig. 7 channel order, fewer bytes: every binary decision goes through the adaptive range
/// coder of range_coder.hpp with a context taken from already-coded data.
///
/// One channel = one independent byte segment (its own range coder, all models reset), so
/// channels remain progressively decodable in order: channel c needs only channel c − 1 (its
/// "parent", for contexts) and its own segment.
///
/// Model, per band of the channel (bands in order, each in raster order, axis 0 fastest; every
/// band has its own model set, i.e. contexts are per band type and level):
///  - band flag: one adaptive bit "whole band is zero";
///  - neighbourhood activity n = 2|W| + 2|N| + |NW| + |NE| + |WW| + |NN| (+ 2|U| for rank ≥ 3;
///    W/WW = previous along axis 0, N/NN along axis 1, U along axis 2, NW/NE the diagonals of
///    axes 0/1) over already-coded coefficients of the same band;
///  - parent magnitude p = |parent(⌊(i + s)/2⌋ per axis, clamped)| from the previous channel:
///    band b of the parent channel when it has as many bands as this one, else its single band
///    (channel 1's parent is the coarse array), when the ranks agree; otherwise no parent. The
///    shift s = ⌈(2·parentDim − dim)/2⌉ when that is in 1..4 (scaling axes: n_j + k − 1 vs
///    n_{j−1} + k − 1), else 0, aligns the parent's support with the child's;
///  - quiet runs: a block of kContextRunLength coefficients along axis 0 whose causal
///    neighbours (W, the N row from one before to one past the block, the U plane) are all zero is
///    coded by one flag "all zero", else by the position of its first nonzero (4 bits, adaptive)
///    and the remaining coefficients one by one;
///  - coefficient: zero flag (context: class of n; when n = 0, the class of p relative to the
///    parent band's mean |value|), sign (context: signs of W and N), magnitude − 1 as an adaptive
///    exponent (unary over the bit width, context: class of n) and mantissa (the top two bits
///    below the leading one adaptive per exponent, the rest direct).
///  - probabilities: 16-bit adaptive estimates whose rate starts at 1/2 and settles at 1/128
///    (fast learning for the many small contexts), each decision coded with its 11-bit rounding
///    by RangeEncoder/RangeDecoder.
///  Measured on the DEM: the parent adds almost nothing beyond the neighbours (B-spline wavelet
///  bands are strongly correlated in space), so it only refines the empty-neighbourhood class.
///  - The coarse channel (empty parent) is coded as residuals from a causal predictor (left
///    neighbour in 1-D, MED/LOCO-I on axes 0/1 in 2-D, planar 3-D extrapolation clamped to the
///    neighbours' range for rank ≥ 3) with the same model on the residuals and no quiet runs.
///
/// Segment layout: the range coder's bytes (a leading 0, the code, 5 flush bytes). A valid
/// segment is consumed exactly and ends with code 0; the decoder rejects anything else.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "splinewave/codec/status.hpp"

namespace splinewave::codec {

/// Shape of one band: dims per axis, axis 0 fastest. A channel is a sequence of bands (the
/// coarse channel 0 has one band, the coarse array; a detail channel has 2^D − 1).
struct BandShape {
  std::vector<std::size_t> dims;
};

/// Coefficients per run block of the quiet-run escape.
inline constexpr std::size_t kContextRunLength = 16;

/// Encodes the channel \p values (concatenated bands of \p bands, each in raster order) into one
/// independent segment. \p parentValues / \p parentBands are the previous channel (empty for
/// channel 0, which selects predictive coding). Throws InvalidArgument when a value is INT32_MIN
/// (|v| must be < 2^31) or when the value counts do not match the band shapes.
std::vector<std::uint8_t> encodeChannelContext(std::span<const std::int32_t> values,
                                               std::span<const BandShape> bands,
                                               std::span<const std::int32_t> parentValues,
                                               std::span<const BandShape> parentBands);

/// Decodes a segment written by encodeChannelContext() with the same \p bands and parent into
/// \p out (replaced; sum of band sizes values). Untrusted \p segment: never reads outside it,
/// work is O(values + segment size). Fails (out empty, byteOffset relative to the segment) when
/// the segment ends early, has bytes after the code, does not end as a valid stream does, codes a
/// value with |v| ≥ 2^31, or a run position past its block; also when the band shapes describe
/// more than kMaxCoefficientCount values or parentValues does not match parentBands (offset 0).
Status decodeChannelContext(std::span<const std::uint8_t> segment, std::span<const BandShape> bands,
                            std::span<const std::int32_t> parentValues,
                            std::span<const BandShape> parentBands, std::vector<std::int32_t>& out);

} // namespace splinewave::codec
