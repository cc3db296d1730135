// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A decoded channel's quantised values (paper §3.2, eq. 8) kept in the narrowest signed integer
/// type that holds them (1, 2 or 4 bytes a coefficient instead of a float64 each), dequantised on
/// demand with exactly dequantizeChannel()'s arithmetic, so a decoder holds the coefficients in
/// a quarter to an eighth of the memory and still reconstructs bit for bit.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace splinewave::codec {

class CompactChannel {
public:
  CompactChannel() = default;
  explicit CompactChannel(const std::vector<std::int32_t>& q);

  std::size_t size() const { return m_size; }
  /// Bytes per stored value: 1, 2 or 4 (0 when empty).
  std::size_t bytesPerValue() const { return m_width; }
  /// out[i] = double(q[begin + i]) · step / weight for i < count.
  void dequantize(std::size_t begin, std::size_t count, double step, double weight, double* out) const;

private:
  std::size_t m_size = 0, m_width = 0;
  std::vector<std::int8_t> m_i8;
  std::vector<std::int16_t> m_i16;
  std::vector<std::int32_t> m_i32;
};

} // namespace splinewave::codec
