// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Adaptive binary arithmetic coding (a range coder in the style of LZMA: 32-bit range,
/// carry propagation through a cached byte, 11-bit adaptive bit probabilities with shift-5
/// adaptation) and bit-tree models for multi-bit symbols. Used by the lossless constraint coder
/// of paper §3.3.
///
/// Stream layout: the encoder emits a leading zero byte, then the arithmetic code; finish()
/// flushes 5 bytes. A decoder of a complete, valid stream consumes exactly all its bytes and ends
/// with code() == 0 — decoders check both to detect damage.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace splinewave::codec {

/// Probability that the next bit is 0, in units of 2^-kProbabilityBits; starts at 1/2.
struct BitModel {
  static constexpr int kProbabilityBits = 11;
  static constexpr std::uint32_t kOne = 1u << kProbabilityBits;
  static constexpr int kAdaptShift = 5;
  std::uint16_t probability = kOne / 2;
};

/// Range encoder writing into an internal byte buffer.
class RangeEncoder {
public:
  /// Renormalization threshold of the range (shared with RangeDecoder).
  static constexpr std::uint32_t kTopValue = 1u << 24;

  /// Codes \p bit (0 or 1) with \p model and adapts the model.
  void encodeBit(BitModel& model, unsigned bit);
  /// Codes the low \p count bits (count in [0, 32]) of \p value with probability 1/2 each,
  /// most significant first.
  void encodeDirectBits(std::uint32_t value, int count);
  /// Flushes the coder and returns the bytes; the encoder must not be used afterwards.
  std::vector<std::uint8_t> finish();
  /// Bytes a decoder consumes (RangeDecoder::byteOffset()) once it has decoded every bit coded so
  /// far: the bytes emitted, the pending carry bytes and the 4 bytes of the low end. It equals
  /// the size finish() would return now, and any prefix of the final stream that long decodes
  /// every bit coded so far (later bytes only refine the code value inside the current range).
  std::uint64_t decodableSize() const { return m_bytes.size() + m_cacheSize + 4; }

private:
  void shiftLow();

  std::uint64_t m_low = 0;
  std::uint32_t m_range = 0xFFFFFFFFu;
  std::uint8_t m_cache = 0;
  std::uint64_t m_cacheSize = 1;
  std::vector<std::uint8_t> m_bytes;
};

/// Range decoder over an untrusted byte span (not owned). Never reads outside the span: bytes
/// past the end read as 0 and set overrun(). A nonzero first byte sets corrupt().
class RangeDecoder {
public:
  /// Starts decoding \p data (reads the 5 initial bytes).
  explicit RangeDecoder(std::span<const std::uint8_t> data);
  /// Decodes one bit with \p model and adapts the model (same model sequence as the encoder).
  unsigned decodeBit(BitModel& model);
  /// Decodes \p count (0..32) equiprobable bits, most significant first.
  std::uint32_t decodeDirectBits(int count);
  /// True once the decoder needed a byte past the end of the span.
  bool overrun() const { return m_overrun; }
  /// True when the stream's first byte was not 0 or the initial code was out of range.
  bool corrupt() const { return m_corrupt; }
  /// True when decoding ended exactly as a valid stream does: no overrun, all bytes consumed,
  /// code == 0.
  bool finishedCleanly() const { return !m_overrun && !m_corrupt && m_next == m_size && m_code == 0; }
  /// Offset of the next byte to be read (for Status::byteOffset).
  std::uint64_t byteOffset() const { return m_next; }

private:
  std::uint8_t nextByte() {
    if (m_next < m_size) return m_data[m_next++];
    m_overrun = true;
    return 0;
  }

  const std::uint8_t* m_data;
  std::size_t m_size;
  std::size_t m_next = 0;
  std::uint32_t m_range = 0xFFFFFFFFu;
  std::uint32_t m_code = 0;
  bool m_overrun = false;
  bool m_corrupt = false;
};

// Hot paths, inline.
inline void RangeEncoder::encodeBit(BitModel& model, unsigned bit) {
  const std::uint32_t bound = (m_range >> BitModel::kProbabilityBits) * model.probability;
  if (bit == 0) {
    m_range = bound;
    model.probability = static_cast<std::uint16_t>(
        model.probability + ((BitModel::kOne - model.probability) >> BitModel::kAdaptShift));
  } else {
    m_low += bound;
    m_range -= bound;
    model.probability =
        static_cast<std::uint16_t>(model.probability - (model.probability >> BitModel::kAdaptShift));
  }
  while (m_range < RangeEncoder::kTopValue) {
    m_range <<= 8;
    shiftLow();
  }
}

inline unsigned RangeDecoder::decodeBit(BitModel& model) {
  const std::uint32_t bound = (m_range >> BitModel::kProbabilityBits) * model.probability;
  unsigned bit;
  if (m_code < bound) {
    m_range = bound;
    model.probability = static_cast<std::uint16_t>(
        model.probability + ((BitModel::kOne - model.probability) >> BitModel::kAdaptShift));
    bit = 0;
  } else {
    m_code -= bound;
    m_range -= bound;
    model.probability =
        static_cast<std::uint16_t>(model.probability - (model.probability >> BitModel::kAdaptShift));
    bit = 1;
  }
  while (m_range < RangeEncoder::kTopValue) {
    m_range <<= 8;
    m_code = (m_code << 8) | nextByte();
  }
  return bit;
}

/// Adaptive model for \p Bits-bit symbols: a binary tree of 2^Bits - 1 bit models, coded
/// MSB first. Partial symbols of fewer bits walk the top levels of the same tree.
template <int Bits> class BitTreeModel {
public:
  static_assert(Bits >= 1 && Bits <= 16);
  /// Codes the low \p bits (default Bits, in [0, Bits]) bits of \p symbol.
  void encode(RangeEncoder& encoder, std::uint32_t symbol, int bits = Bits) {
    std::uint32_t node = 1;
    for (int i = bits - 1; i >= 0; --i) {
      const unsigned bit = (symbol >> i) & 1u;
      encoder.encodeBit(m_models[node], bit);
      node = (node << 1) | bit;
    }
  }
  /// Decodes a symbol of \p bits bits (default Bits, in [0, Bits]) coded by encode().
  std::uint32_t decode(RangeDecoder& decoder, int bits = Bits) {
    std::uint32_t node = 1;
    for (int i = 0; i < bits; ++i) node = (node << 1) | decoder.decodeBit(m_models[node]);
    return node - (std::uint32_t{1} << bits);
  }

private:
  std::array<BitModel, std::size_t{1} << Bits> m_models{};
};

} // namespace splinewave::codec
