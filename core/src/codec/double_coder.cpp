// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §3.3 "Compression of Constraints": "The position (x, y) and the data value are encoded
// separately using both delta and higher order arithmetic compression algorithms." Delta = XOR
// of consecutive IEEE-754 bit patterns (as in Gorilla / FPC floating-point compressors);
// arithmetic stage = adaptive binary range coder with context-selected bit-tree models
// (range_coder.hpp). Layout: see double_coder.hpp.
#include "splinewave/codec/double_coder.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <memory>
#include <string>

#include "splinewave/codec/range_coder.hpp"

namespace splinewave::codec {
namespace {

constexpr int kZeroCountContexts = 9; // previous z / 8, z in 0..64
constexpr int kGroupContexts = 8;     // up to 8 groups of 8 bits below the leading one

/// The adaptive state shared (in mirrored form) by encoder and decoder.
struct DoubleModels {
  std::array<BitModel, kZeroCountContexts> repeat{};
  std::array<BitTreeModel<6>, kZeroCountContexts> zeroCount{};
  std::array<BitTreeModel<8>, kGroupContexts> group{};
};

} // namespace

std::vector<std::uint8_t> encodeDoubles(std::span<const double> values) {
  auto models = std::make_unique<DoubleModels>();
  RangeEncoder encoder;
  std::uint64_t previous = 0;
  int context = 0;
  for (const double value : values) {
    const auto bits = std::bit_cast<std::uint64_t>(value);
    const std::uint64_t x = bits ^ previous;
    const int zeros = std::countl_zero(x); // 64 for x == 0
    const auto ctx = static_cast<std::size_t>(context);
    encoder.encodeBit(models->repeat[ctx], x == 0 ? 1u : 0u);
    if (x != 0) models->zeroCount[ctx].encode(encoder, static_cast<std::uint32_t>(zeros));
    int remaining = 63 - zeros; // bits below the leading one
    for (std::size_t group = 0; remaining > 0; ++group) {
      const int take = std::min(remaining, 8);
      remaining -= take;
      const auto chunk = static_cast<std::uint32_t>((x >> remaining) & ((1u << take) - 1));
      models->group[group].encode(encoder, chunk, take);
    }
    context = zeros / 8;
    previous = bits;
  }
  return encoder.finish();
}

Status decodeDoubles(std::span<const std::uint8_t> bytes, std::size_t count,
                     std::vector<double>& out) {
  out.clear();
  if (count > kMaxDoubleCount)
    return Status::failure("double count " + std::to_string(count) +
                               " exceeds the decoder limit of " + std::to_string(kMaxDoubleCount),
                           0);
  RangeDecoder decoder(bytes);
  if (decoder.corrupt() || decoder.overrun()) {
    return Status::failure(decoder.overrun() ? "double stream truncated (shorter than 5 bytes)"
                                             : "double stream corrupt (bad first bytes)",
                           0);
  }
  auto models = std::make_unique<DoubleModels>();
  // Reserve only what the input could plausibly hold; growth beyond is paced by consumed bytes.
  out.reserve(std::min(count, bytes.size() * 8));
  std::uint64_t previous = 0;
  int context = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const auto ctx = static_cast<std::size_t>(context);
    const int zeros = decoder.decodeBit(models->repeat[ctx]) != 0
                          ? 64
                          : static_cast<int>(models->zeroCount[ctx].decode(decoder));
    std::uint64_t x = zeros == 64 ? 0 : std::uint64_t{1} << (63 - zeros);
    int remaining = 63 - zeros;
    for (std::size_t group = 0; remaining > 0; ++group) {
      const int take = std::min(remaining, 8);
      remaining -= take;
      x |= std::uint64_t{models->group[group].decode(decoder, take)} << remaining;
    }
    if (decoder.overrun()) {
      out.clear();
      return Status::failure("double stream truncated at value " + std::to_string(i) + " of " +
                                 std::to_string(count),
                             bytes.size());
    }
    context = zeros / 8;
    previous ^= x;
    out.push_back(std::bit_cast<double>(previous));
  }
  if (!decoder.finishedCleanly()) {
    out.clear();
    return Status::failure(decoder.byteOffset() < bytes.size()
                               ? "double stream has bytes left after the last value"
                               : "double stream corrupt (final code mismatch)",
                           decoder.byteOffset());
  }
  return Status::success();
}

} // namespace splinewave::codec
