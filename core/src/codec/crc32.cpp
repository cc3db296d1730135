// SPDX-License-Identifier: AGPL-3.0-or-later
// CRC-32 (ISO-HDLC / zlib polynomial 0xEDB88320, reflected) for the channel index of the .swv
// bitstream (DESIGN.md "Bitstream"); not from the paper. Delegates to zlib.
#include "splinewave/codec/crc32.hpp"

#include <zlib.h>

#include <algorithm>
#include <limits>

namespace splinewave::codec {

std::uint32_t crc32Update(std::uint32_t crc, std::span<const std::uint8_t> bytes) {
  uLong value = crc;
  const std::uint8_t* data = bytes.data();
  std::size_t size = bytes.size();
  constexpr std::size_t kChunk = std::numeric_limits<uInt>::max();
  while (size > 0) {
    const std::size_t n = std::min(size, kChunk);
    value = ::crc32(value, data, static_cast<uInt>(n));
    data += n;
    size -= n;
  }
  return static_cast<std::uint32_t>(value);
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes) { return crc32Update(0, bytes); }

} // namespace splinewave::codec
