// SPDX-License-Identifier: AGPL-3.0-or-later
// Sample values in the narrowest exact type (compact_samples.hpp).
#include "splinewave/grid/compact_samples.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

namespace splinewave::grid {

namespace {

/// True if every value converts to T and back unchanged (no NaN, no rounding, no overflow).
template <class T>
bool fitsExactly(const std::vector<double>& values) {
  for (double v : values) {
    if constexpr (std::is_integral_v<T>) {
      if (!(v >= double(std::numeric_limits<T>::min()) && v <= double(std::numeric_limits<T>::max()))) return false;
      if (double(T(v)) != v || (v == 0 && std::signbit(v))) return false; // −0 would read back as +0
    } else {
      if (!std::isfinite(v) || double(T(v)) != v) return false;
    }
  }
  return true;
}

template <class T>
std::vector<T> narrowed(std::vector<double>& values) {
  std::vector<T> out(values.begin(), values.end());
  std::vector<double>().swap(values);
  return out;
}

} // namespace

CompactSamples::CompactSamples(std::span<const double> values) : m_values(values) {}

CompactSamples CompactSamples::take(std::vector<double>&& values) {
  CompactSamples s;
  if (fitsExactly<std::uint8_t>(values)) s.m_values = narrowed<std::uint8_t>(values);
  else if (fitsExactly<std::int8_t>(values)) s.m_values = narrowed<std::int8_t>(values);
  else if (fitsExactly<std::uint16_t>(values)) s.m_values = narrowed<std::uint16_t>(values);
  else if (fitsExactly<std::int16_t>(values)) s.m_values = narrowed<std::int16_t>(values);
  else if (fitsExactly<std::int32_t>(values)) s.m_values = narrowed<std::int32_t>(values);
  else if (fitsExactly<float>(values)) s.m_values = narrowed<float>(values);
  else s.m_values = std::move(values);
  return s;
}

std::size_t CompactSamples::size() const {
  return std::visit([](const auto& v) { return v.size(); }, m_values);
}

std::size_t CompactSamples::bytesPerSample() const {
  return std::visit([](const auto& v) { return sizeof(v[0]); }, m_values);
}

} // namespace splinewave::grid
