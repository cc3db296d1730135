// SPDX-License-Identifier: AGPL-3.0-or-later
// MSB-first bit packing for the entropy coder of paper §3.2 ("WriteBits(l, i): appends the last
// l bits of i to the bitstream").
#include "splinewave/codec/bit_writer.hpp"

#include <utility>

namespace splinewave::codec {

void BitWriter::flushWord() {
  m_accumulatorBits -= 32;
  const auto word = static_cast<std::uint32_t>(m_accumulator >> m_accumulatorBits);
  m_bytes.push_back(static_cast<std::uint8_t>(word >> 24));
  m_bytes.push_back(static_cast<std::uint8_t>(word >> 16));
  m_bytes.push_back(static_cast<std::uint8_t>(word >> 8));
  m_bytes.push_back(static_cast<std::uint8_t>(word));
}

void BitWriter::alignToByte() {
  const int pad = (8 - m_accumulatorBits % 8) % 8;
  writeBits(0, pad);
}

std::vector<std::uint8_t> BitWriter::finish() {
  alignToByte();
  while (m_accumulatorBits > 0) {
    m_accumulatorBits -= 8;
    m_bytes.push_back(static_cast<std::uint8_t>(m_accumulator >> m_accumulatorBits));
  }
  m_accumulator = 0;
  std::vector<std::uint8_t> out = std::move(m_bytes);
  m_bytes.clear();
  return out;
}

} // namespace splinewave::codec
