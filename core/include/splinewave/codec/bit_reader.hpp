// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// MSB-first bit unpacking from an untrusted byte buffer (the inverse of BitWriter).
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <span>

namespace splinewave::codec {

/// Reads bit fields, most significant bit first, from a byte span it does not own. Never
/// reads outside the span: bits past the end read as zero and consuming them sets error(),
/// after which every read returns 0. Internally a 64-bit window is refilled 8 bytes at a time
/// where at least 8 bytes remain, byte by byte near the end.
///
/// Hot-path use (what the entropy decoder does): refill(), then peek()/consume() up to
/// 56 bits in total before the next refill(). readBits() does all of that safely for one field.
class BitReader {
public:
  /// Reads from \p data; the span must outlive the reader.
  explicit BitReader(std::span<const std::uint8_t> data)
      : m_data(data.data()), m_size(data.size()) {}

  /// Tops the window up to at least 57 valid bits, or to every remaining bit near the end.
  void refill() {
    if (m_size - m_next >= 8) { // then m_windowBits <= 63: the slow path never ran
      const std::uint64_t word = loadBigEndian64(m_data + m_next);
      // Bits below m_windowBits may be ORed again with the same values: harmless.
      m_window |= word >> m_windowBits;
      m_next += static_cast<std::size_t>((63 - m_windowBits) >> 3);
      m_windowBits |= 56;
    } else {
      while (m_windowBits <= 56 && m_next < m_size) {
        m_window |= std::uint64_t{m_data[m_next++]} << (56 - m_windowBits);
        m_windowBits += 8;
      }
    }
  }

  /// The next \p count bits (count in [1, 32]) without consuming them; bits past the end of
  /// the buffer (or not yet refilled) read as zero.
  std::uint32_t peek(int count) const {
    assert(count >= 1 && count <= 32);
    return static_cast<std::uint32_t>(m_window >> (64 - count));
  }

  /// Drops \p count bits (count in [0, 32]). If fewer valid bits are in the window (the
  /// buffer ended), sets error() and empties the window.
  void consume(int count) {
    assert(count >= 0 && count <= 32);
    if (count > m_windowBits) {
      m_error = true;
      m_window = 0;
      m_windowBits = 0;
      m_next = m_size;
      return;
    }
    m_window <<= count;
    m_windowBits -= count;
  }

  /// Reads \p count bits (count in [0, 32]) as an unsigned value, MSB first. Returns 0 and sets
  /// error() when the buffer has fewer than \p count bits left (or error() was already set).
  std::uint32_t readBits(int count) {
    assert(count >= 0 && count <= 32);
    if (count == 0) return 0;
    refill();
    const std::uint32_t value = peek(count);
    consume(count);
    return m_error ? 0 : value;
  }

  /// Reads one bit (see readBits).
  bool readBit() { return readBits(1) != 0; }

  /// Skips to the next byte boundary of the buffer (no-op when aligned).
  void alignToByte() { consume(static_cast<int>(bitsRemaining() % 8)); }

  /// Bits not yet consumed, including zero padding of the last byte.
  std::uint64_t bitsRemaining() const {
    return m_error ? 0 : (m_size - m_next) * 8 + static_cast<std::uint64_t>(m_windowBits);
  }

  /// Bits consumed so far.
  std::uint64_t bitPosition() const { return std::uint64_t{m_size} * 8 - bitsRemaining(); }

  /// Offset of the byte holding the next unread bit (m_size once everything is consumed):
  /// what a Status reports as byteOffset.
  std::uint64_t byteOffset() const { return bitPosition() / 8; }

  /// True once a read went past the end of the buffer.
  bool error() const { return m_error; }

private:
  /// 8 bytes at \p p as a big-endian word (compiles to one load + byte swap).
  static std::uint64_t loadBigEndian64(const std::uint8_t* p) {
    std::uint64_t word = 0;
    for (int i = 0; i < 8; ++i) word = (word << 8) | p[i];
    return word;
  }

  const std::uint8_t* m_data;
  std::size_t m_size;
  std::size_t m_next = 0;      ///< next byte not yet in the window
  std::uint64_t m_window = 0;  ///< valid bits are the top m_windowBits; below them zeros or
                               ///< the following stream bits
  int m_windowBits = 0;
  bool m_error = false;
};

} // namespace splinewave::codec
