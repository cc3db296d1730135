// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// CRC-32 (the zlib / PNG / gzip polynomial) of byte ranges, for the channel index of .swv.
#include <cstdint>
#include <span>

namespace splinewave::codec {

/// CRC-32 of \p bytes (initial value 0, as zlib's crc32(0, ...)); crc32("123456789") ==
/// 0xCBF43926. Any size, never fails.
std::uint32_t crc32(std::span<const std::uint8_t> bytes);

/// Continues a CRC: crc32Update(crc32(a), b) == crc32(a followed by b).
std::uint32_t crc32Update(std::uint32_t crc, std::span<const std::uint8_t> bytes);

} // namespace splinewave::codec
