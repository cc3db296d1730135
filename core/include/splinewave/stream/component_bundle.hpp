// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A component bundle: several complete .swv streams in one file, one per named component (a
/// parametric surface's x, y and z coordinate grids, paper §4.3, compressed as 2-D grids of their
/// own). Layout (little-endian; docs/swv-format.md, "Component bundles"):
///
///     0  magic "SWVC"                      4 bytes
///     4  version (1)                       u16
///     6  component count K (1 … 8)         u8
///     7  reserved (0)                      u8
///     8  K × { name length L (1 … 32) u8, name L bytes, stream length u64 }
///        directory CRC-32 of bytes [0, here)  u32
///        the K streams, concatenated in directory order
///
/// Each stream is an ordinary SWV1 stream (stream_decoder.hpp) and decodes on its own.
#include "splinewave/codec/status.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace splinewave::stream {

inline constexpr std::array<std::uint8_t, 4> kBundleMagic{'S', 'W', 'V', 'C'};
inline constexpr std::uint16_t kBundleVersion = 1;
inline constexpr std::size_t kMaxBundleComponents = 8;

/// One component of a bundle: its name and its stream's byte range within the bundle.
struct BundleComponent {
  std::string name;
  std::uint64_t offset = 0, length = 0;
};

/// True if \p bytes start with the bundle magic.
bool isComponentBundle(std::span<const std::uint8_t> bytes);

/// The bundle of \p streams named \p names (same count, 1 … 8 components, names 1 … 32 bytes).
/// Throws InvalidArgument otherwise.
std::vector<std::uint8_t> writeComponentBundle(const std::vector<std::string>& names,
                                               const std::vector<std::span<const std::uint8_t>>& streams);

/// Reads the directory of the bundle \p bytes into \p components. Fails (naming the field and
/// its byte offset) on a wrong magic or version, a bad count or name, a directory CRC mismatch,
/// or streams that do not end exactly at the end of \p bytes (truncated or trailing bytes).
codec::Status readComponentBundle(std::span<const std::uint8_t> bytes, std::vector<BundleComponent>& components);

} // namespace splinewave::stream
