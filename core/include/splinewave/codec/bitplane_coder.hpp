// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Embedded bit-plane coder of a channel's quantised, band-weighted coefficients (stream coder
/// id 2, codec::Coder::Bitplane): set partitioning in the manner of SPECK (W. A. Pearlman,
/// A. Islam, N. Nagaraj, A. Said, "Efficient, low-complexity image coding with a
/// set-partitioning embedded block coder", IEEE TCSVT 14(11), 2004), whose significance,
/// sign and refinement decisions are coded bit-plane by bit-plane with the adaptive binary range
/// coder of range_coder.hpp under small contexts (neighbour significance as in EBCOT,
/// D. Taubman, IEEE TIP 9(7), 2000; the sorting / refinement pass structure of SPIHT, A. Said &
/// W. A. Pearlman, IEEE TCSVT 6(3), 1996).
///
/// Algorithm, per channel (bands as codec::BandShape, each an N-D box, axis 0 fastest; ranks
/// above 3 fold the trailing axes into axis 2):
///  - top plane T = ⌊log2 max |v|⌋ (−1: the channel is all zero and its segment is empty);
///  - the list of insignificant sets (LIS) starts with one box per band; plane n = T … 0 runs
///    a sorting pass — every LIS box, smallest first, is tested for max |v| ≥ 2^n; a
///    significant box is split in two along every axis longer than 1 and its children tested at
///    once (the last child of a split whose other children are insignificant is significant
///    without a decision); a significant single coefficient codes its sign and joins the list
///    of significant coefficients (LSP) — then, for n < T, a refinement pass codes bit n of every
///    coefficient that was significant before plane n;
///  - contexts: set significance by band, log2 of the box volume and the significant
///    coefficients just outside the box's first corner along each axis (0 / 1 / 2+); coefficient
///    significance by band and the number of significant neighbours (±1 along each axis,
///    0 / 1 / 2 / 3+); sign by band and the sign of the previous neighbour along axis 0;
///    refinement by band and first or later refinement;
///  - reconstruction of a coefficient known down to plane p: its known bits plus 3·2^(p−3) for
///    p ≥ 3 (3/8 of its interval of width 2^p: wavelet magnitudes fall off inside an interval, so
///    its lower part is likelier; measured +0.2–0.3 dB over the middle on the DEM), plus 2^(p−1)
///    for p = 1, 2; p = 0 is exact.
///
/// Passes: pass 0 is the sorting pass of plane T; then pass 2i − 1 is the sorting pass and pass
/// 2i the refinement pass of plane T − i, 2T + 1 passes in all. The encoder records after every
/// pass the prefix length that decodes it (RangeEncoder::decodableSize()); the stream index keeps
/// those ends (BitplanePasses) so a client can stop at any pass.
///
/// Embedding: any prefix of a segment decodes. Passes whose end lies inside the prefix decode
/// exactly; the next pass decodes decision by decision until the range decoder first needs a
/// byte past the prefix (every decision before that point depends only on real bytes), so a
/// prefix gives a coarser quantisation of the channel (the dead-zone quantiser of step 2^n with
/// a partial plane). A segment cut by the writer inside a pass is written from an encoder that
/// went on past the cut, so its bytes are a true prefix.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "splinewave/codec/context_coder.hpp"
#include "splinewave/codec/status.hpp"

namespace splinewave::codec {

/// Largest top plane: magnitudes stay below 2^31.
inline constexpr int kBitplaneMaxPlane = 30;

/// What the stream index records of one bit-plane segment.
struct BitplanePasses {
  int topPlane = -1;               ///< T; −1 for an all-zero channel (no passes, empty segment)
  std::vector<std::uint64_t> ends; ///< prefix length that decodes pass i, nondecreasing; the
                                   ///< complete passes of the segment (a longer segment holds
                                   ///< part of pass ends.size() after them)
};

/// Passes of a channel whose top plane is \p topPlane: 2T + 1 (0 for T = −1).
std::size_t bitplanePassCount(int topPlane);
/// Plane of pass \p pass for top plane \p topPlane, and whether it is a refinement pass.
int bitplanePassPlane(int topPlane, std::size_t pass);
bool bitplanePassIsRefinement(std::size_t pass);

/// One pass as the encoder saw it.
struct BitplanePassInfo {
  std::uint64_t end = 0;       ///< RangeEncoder::decodableSize() after the pass
  double distortionDrop = 0;   ///< decrease of Σ (v − reconstruction)² over the pass (integer units²)
};

/// Codes a channel pass by pass. Keeps the channel's values (a copy) and the coder's state, so
/// passes of several channels can be interleaved by a caller that truncates at a byte budget.
class BitplaneEncoder {
public:
  /// \p values: the channel (concatenated bands of \p bands in raster order). Throws
  /// InvalidArgument when a value is INT32_MIN or the count does not match the bands.
  BitplaneEncoder(std::span<const std::int32_t> values, std::span<const BandShape> bands);
  ~BitplaneEncoder();
  BitplaneEncoder(BitplaneEncoder&&) noexcept;
  BitplaneEncoder& operator=(BitplaneEncoder&&) noexcept;

  int topPlane() const;
  /// Passes coded so far.
  std::size_t passesCoded() const;
  /// True when every pass (down to plane 0) is coded.
  bool done() const;
  /// Codes the next pass; precondition !done().
  BitplanePassInfo encodePass();
  /// Σ v² of the channel (the distortion before any pass, integer units²).
  double energy() const;
  /// Flushes and returns the segment (every pass coded so far); empty for an all-zero channel.
  /// The encoder must not be used afterwards.
  std::vector<std::uint8_t> finish();
  /// The segment finish() would return now, leaving the encoder able to code more passes.
  std::vector<std::uint8_t> flushedCopy() const;

private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// Encodes every pass of \p values into one segment; \p passes receives the index entry.
std::vector<std::uint8_t> encodeChannelBitplane(std::span<const std::int32_t> values, std::span<const BandShape> bands,
                                                BitplanePasses& passes);

/// Decodes \p segment (a segment written with \p passes, or any prefix of one) into \p out
/// (replaced; the bands' coefficient count). Untrusted input: never reads outside the segment,
/// work is bounded by the coefficient count times the planes. Fails (out empty, byteOffset
/// relative to the segment) when \p passes is inconsistent (top plane outside −1…30, more ends
/// than passes, ends decreasing, a nonempty segment for T = −1, bytes beyond the last end
/// when every pass is complete), when a pass does not end at its recorded end, when a complete
/// segment has bytes after its code, or when the bands describe more than
/// kMaxCoefficientCount values (offset 0).
Status decodeChannelBitplane(std::span<const std::uint8_t> segment, std::span<const BandShape> bands,
                             const BitplanePasses& passes, std::vector<std::int32_t>& out);

} // namespace splinewave::codec
