// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Which entropy coder codes a stream's channels (the .swv header's coder byte).
#include <cstdint>

namespace splinewave::codec {

/// 0: the paper's Huffman / run-length coder (§3.2); 1: the context-modelling arithmetic coder
/// of codec/context_coder.hpp (same integers, fewer bytes); 2: the embedded bit-plane coder of
/// codec/bitplane_coder.hpp (rate-scalable inside a channel; streams of format version 2).
enum class Coder : std::uint8_t { Paper = 0, Context = 1, Bitplane = 2 };

} // namespace splinewave::codec
