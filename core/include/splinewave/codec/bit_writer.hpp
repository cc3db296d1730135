// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// MSB-first bit packing: the first bit written becomes the most significant bit of byte 0.
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace splinewave::codec {

/// Appends bit fields to a growing byte buffer, most significant bit first. Bits are kept in a
/// 64-bit accumulator and flushed 32 at a time; finish() pads the last byte with zero bits.
class BitWriter {
public:
  /// Appends the low \p count bits of \p value, most significant of them first.
  /// \p count in [0, 32]; bits of \p value above \p count are ignored.
  void writeBits(std::uint32_t value, int count) {
    assert(count >= 0 && count <= 32);
    if (count == 0) return;
    const std::uint64_t masked = count == 32 ? value : (value & ((std::uint32_t{1} << count) - 1));
    m_accumulator = (m_accumulator << count) | masked;
    m_accumulatorBits += count;
    if (m_accumulatorBits >= 32) flushWord();
  }

  /// Appends one bit (0 or nonzero = 1).
  void writeBit(bool bit) { writeBits(bit ? 1u : 0u, 1); }

  /// Pads with zero bits up to the next byte boundary (no-op when already aligned).
  void alignToByte();

  /// Number of bits written so far (before padding).
  std::uint64_t bitCount() const {
    return m_bytes.size() * 8 + static_cast<std::uint64_t>(m_accumulatorBits);
  }

  /// Pads to a byte boundary and returns the bytes; the writer is left empty and reusable.
  std::vector<std::uint8_t> finish();

private:
  void flushWord();

  std::vector<std::uint8_t> m_bytes;
  std::uint64_t m_accumulator = 0; ///< the low m_accumulatorBits bits are pending
  int m_accumulatorBits = 0;       ///< always < 32 between calls
};

} // namespace splinewave::codec
