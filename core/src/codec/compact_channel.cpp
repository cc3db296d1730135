// SPDX-License-Identifier: AGPL-3.0-or-later
// Quantised channel values in the narrowest integer type (see compact_channel.hpp).
#include "splinewave/codec/compact_channel.hpp"

#include <algorithm>
#include <limits>

namespace splinewave::codec {

namespace {

template <class T> bool fits(std::int32_t lo, std::int32_t hi) {
  return lo >= std::numeric_limits<T>::min() && hi <= std::numeric_limits<T>::max();
}

template <class T> void dequantizeRange(const std::vector<T>& q, std::size_t begin, std::size_t count, double step,
                                        double weight, double* out) {
  for (std::size_t i = 0; i < count; ++i) out[i] = double(q[begin + i]) * step / weight;
}

} // namespace

CompactChannel::CompactChannel(const std::vector<std::int32_t>& q) : m_size(q.size()) {
  if (q.empty()) return;
  const auto [lo, hi] = std::minmax_element(q.begin(), q.end());
  if (fits<std::int8_t>(*lo, *hi)) {
    m_width = 1;
    m_i8.assign(q.begin(), q.end());
  } else if (fits<std::int16_t>(*lo, *hi)) {
    m_width = 2;
    m_i16.assign(q.begin(), q.end());
  } else {
    m_width = 4;
    m_i32 = q;
  }
}

void CompactChannel::dequantize(std::size_t begin, std::size_t count, double step, double weight, double* out) const {
  if (m_width == 1) dequantizeRange(m_i8, begin, count, step, weight, out);
  else if (m_width == 2) dequantizeRange(m_i16, begin, count, step, weight, out);
  else dequantizeRange(m_i32, begin, count, step, weight, out);
}

} // namespace splinewave::codec
