// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The constraint polylines a .swv stream carries (paper §3.3, lossless), read straight from the
/// stream's bytes — its header and constraints section — without decoding a channel: what a
/// viewer draws over a stream it shows, at whatever lattice, before or without decoding it whole.
#include "splinewave/codec/status.hpp"
#include "splinewave/constraint/polyline.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace splinewave::stream {

/// Decodes the constraint polylines of the stream \p bytes into \p out (empty if it has none).
/// Checks the header (parseHeader), that the section lies within \p bytes and its CRC; the status
/// names the problem and the byte offset (a truncated stream: the section's end).
codec::Status readStreamConstraints(std::span<const std::uint8_t> bytes, std::vector<constraint::Polyline>& out);

} // namespace splinewave::stream
