// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/codec/crc32.hpp"

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

namespace splinewave::codec {
namespace {

std::span<const std::uint8_t> asBytes(std::string_view text) {
  return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

TEST(CodecCrc32, MatchesTheCheckValue) {
  EXPECT_EQ(crc32(asBytes("123456789")), 0xCBF43926u);
  EXPECT_EQ(crc32({}), 0u);
}

TEST(CodecCrc32, UpdateContinuesACrc) {
  const std::string_view text = "The quick brown fox jumps over the lazy dog";
  EXPECT_EQ(crc32(asBytes(text)), 0x414FA339u);
  EXPECT_EQ(crc32Update(crc32(asBytes(text.substr(0, 10))), asBytes(text.substr(10))),
            crc32(asBytes(text)));
}

} // namespace
} // namespace splinewave::codec
