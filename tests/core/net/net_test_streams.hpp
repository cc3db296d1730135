// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Test streams for the network tests, generated (no machine path): a smooth 2-D field with
// deterministic pseudo-random detail, every coefficient kept at many bits so the stream has
// several channels and runs past the client's first 64 KiB request.
#include "splinewave/compress/compressor.hpp"
#include "splinewave/grid/grid.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace splinewave::test {

inline grid::Grid wavyGrid(std::size_t n, unsigned seed = 7) {
  grid::Grid g = grid::Grid::filled({n, n}, 0.0);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 3.0);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i)
      g.values[i + n * j] = std::sin(9.0 * double(i) / double(n)) * std::cos(7.0 * double(j) / double(n)) * 100 + noise(rng);
  return g;
}

inline std::vector<std::uint8_t> wavyStream(std::size_t n, int bits = 22, unsigned seed = 7) {
  compress::CompressSettings s;
  s.oracle = compress::OracleMethod::None;
  s.quantBits = bits;
  return compress::compressGrid(wavyGrid(n, seed), s);
}

inline void writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

} // namespace splinewave::test
