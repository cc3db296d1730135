// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §3.3 "Compression of Constraints": the "higher order arithmetic compression" stage. An
// adaptive binary range coder after LZMA (I. Pavlov, LZMA SDK, public domain; the scheme of
// G. N. N. Martin, "Range encoding", 1979): 32-bit range, byte-wise carry propagation via a
// cached byte, 11-bit probabilities adapted by 1/32 of the error.
#include "splinewave/codec/range_coder.hpp"

namespace splinewave::codec {
namespace {
constexpr std::uint32_t kTopValue = RangeEncoder::kTopValue;
} // namespace

void RangeEncoder::shiftLow() {
  if (static_cast<std::uint32_t>(m_low) < 0xFF000000u || (m_low >> 32) != 0) {
    const auto carry = static_cast<std::uint8_t>(m_low >> 32);
    std::uint8_t pending = m_cache;
    do {
      m_bytes.push_back(static_cast<std::uint8_t>(pending + carry));
      pending = 0xFF;
    } while (--m_cacheSize != 0);
    m_cache = static_cast<std::uint8_t>(m_low >> 24);
  }
  ++m_cacheSize;
  m_low = (m_low & 0x00FFFFFFu) << 8;
}

void RangeEncoder::encodeDirectBits(std::uint32_t value, int count) {
  for (int i = count - 1; i >= 0; --i) {
    m_range >>= 1;
    if ((value >> i) & 1u) m_low += m_range;
    while (m_range < kTopValue) {
      m_range <<= 8;
      shiftLow();
    }
  }
}

std::vector<std::uint8_t> RangeEncoder::finish() {
  for (int i = 0; i < 5; ++i) shiftLow();
  return std::move(m_bytes);
}

RangeDecoder::RangeDecoder(std::span<const std::uint8_t> data)
    : m_data(data.data()), m_size(data.size()) {
  if (nextByte() != 0) m_corrupt = true;
  for (int i = 0; i < 4; ++i) m_code = (m_code << 8) | nextByte();
  if (m_code == m_range) m_corrupt = true;
}

std::uint32_t RangeDecoder::decodeDirectBits(int count) {
  std::uint32_t value = 0;
  for (int i = 0; i < count; ++i) {
    m_range >>= 1;
    unsigned bit = 0;
    if (m_code >= m_range) {
      m_code -= m_range;
      bit = 1;
    }
    value = (value << 1) | bit;
    while (m_range < kTopValue) {
      m_range <<= 8;
      m_code = (m_code << 8) | nextByte();
    }
  }
  return value;
}

} // namespace splinewave::codec
