// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Lossless coder for sequences of doubles (constraint coordinates and data values, paper §3.3):
/// delta coding on the IEEE-754 bit patterns plus adaptive arithmetic coding. Bit-exact for every
/// pattern: -0.0, denormals, infinities, huge values and NaN payloads all round-trip unchanged.
///
/// Model, per value u (64-bit pattern) with p = the previous pattern (0 before the first):
///   x = u XOR p; z = leading zero bits of x (64 when x == 0, i.e. a repeated value);
///   context c = previous value's z / 8 (0..8, 0 for the first value);
///   a "repeat" bit (x == 0) with the bit model of context c; if not a repeat, z (0..63) with
///   the 6-bit bit-tree model of context c, then the 63 - z bits of x below its leading 1, in groups of 8 from the top, each group with
///   a bit-tree model chosen by the group's index (0..7; the last group may be shorter).
/// The byte stream is the range coder's (range_coder.hpp); the value count is not stored.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "splinewave/codec/status.hpp"

namespace splinewave::codec {

/// Largest count decodeDoubles() accepts (bounds what a hostile count can ask for).
inline constexpr std::size_t kMaxDoubleCount = std::size_t{1} << 28;

/// Encodes \p values losslessly (bit patterns, any values). Empty input gives the 5-byte
/// range-coder flush.
std::vector<std::uint8_t> encodeDoubles(std::span<const double> values);

/// Decodes exactly \p count doubles written by encodeDoubles() into \p out (replaced).
/// Fails when \p count > kMaxDoubleCount, the stream is truncated or damaged (first byte not 0,
/// a read past the end, bytes left over, or a final code that a valid stream never ends with);
/// out is then empty. Work is O(count) and output grows only as input is consumed, so hostile
/// input can neither hang nor make it allocate more than the bytes can describe.
Status decodeDoubles(std::span<const std::uint8_t> bytes, std::size_t count,
                     std::vector<double>& out);

} // namespace splinewave::codec
