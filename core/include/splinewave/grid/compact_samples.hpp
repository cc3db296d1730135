// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A grid's sample values held in the narrowest type that keeps every one of them exactly
/// (uint8, int8, uint16, int16, int32, float32, else float64), or a view of float64 values held
/// elsewhere. The compressor keeps the original samples this way while it transforms them: an
/// 8-bit MRI costs 1 byte a sample instead of 8.
#include <cstddef>
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

namespace splinewave::grid {

class CompactSamples {
public:
  /// A view of \p values (not copied: they must outlive this object).
  explicit CompactSamples(std::span<const double> values);
  /// Takes \p values, stores them in the narrowest exact type and frees the float64 vector.
  static CompactSamples take(std::vector<double>&& values);

  std::size_t size() const;
  /// Bytes a sample (8 for a view).
  std::size_t bytesPerSample() const;
  /// Calls f(std::span<const T>) with the values in their stored type T; returns its result.
  template <class F>
  decltype(auto) visit(F&& f) const {
    return std::visit([&](const auto& v) -> decltype(auto) { return f(std::span(v)); }, m_values);
  }

private:
  CompactSamples() = default;
  std::variant<std::span<const double>, std::vector<std::uint8_t>, std::vector<std::int8_t>, std::vector<std::uint16_t>,
               std::vector<std::int16_t>, std::vector<std::int32_t>, std::vector<float>, std::vector<double>>
      m_values;
};

} // namespace splinewave::grid
