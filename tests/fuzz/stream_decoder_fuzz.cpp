// SPDX-License-Identifier: AGPL-3.0-or-later
// libFuzzer target for the .swv decoder (header, index, channels, mask, constraints). Built by
// scripts/fuzz.sh with clang -fsanitize=fuzzer,address,undefined. The input is fed in two
// chunks split at a position taken from its first byte, so the progressive paths are exercised.
#include "splinewave/stream/stream_decoder.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace splinewave;
  if (size < 1) return 0;
  const std::span<const std::uint8_t> all(data + 1, size - 1);
  // Legitimately huge grids decode to huge outputs; keep the fuzzer to small declared sizes.
  stream::StreamHeader h;
  if (all.size() >= 10 && stream::parseHeader(all, h).ok) {
    std::uint64_t n = 1;
    for (auto d : h.originalDims) n *= d;
    if (n > (1u << 20)) return 0;
  }
  const std::size_t split = all.empty() ? 0 : data[0] % (all.size() + 1);
  stream::StreamDecoder decoder;
  decoder.feed(all.first(split));
  decoder.feed(all.subspan(split));
  (void)decoder.finish();
  if (decoder.channelsDecoded() > 0) {
    const auto g = decoder.grid(decoder.channelsDecoded());
    (void)g;
  }
  return 0;
}
