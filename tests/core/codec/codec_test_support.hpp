// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Test data shared by the codec tests.
#include "splinewave/codec/huffman_table.hpp"

#include <cstdint>

namespace splinewave::codec::testing {

/// Symbol counts 1, 1, 2, 3, 5, … — the histogram whose unlimited Huffman code would need
/// 63-bit codes, so it exercises the length limit and codes of every allowed length.
inline SymbolHistogram fibonacciHistogram() {
  SymbolHistogram histogram{};
  std::uint64_t a = 1, b = 1;
  for (auto& count : histogram) {
    count = a;
    const auto next = a + b;
    a = b;
    b = next;
  }
  return histogram;
}

} // namespace splinewave::codec::testing
