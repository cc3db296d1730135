// SPDX-License-Identifier: AGPL-3.0-or-later
// The N-D grid type (see grid.hpp).
#include "splinewave/grid/grid.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace splinewave::grid {

namespace {
template <typename T> double clampRound(double v) {
  if (std::isnan(v)) return 0.0;
  const double r = std::nearbyint(v);
  return std::clamp(r, double(std::numeric_limits<T>::lowest()), double(std::numeric_limits<T>::max()));
}
} // namespace

std::array<std::array<double, 3>, 3> MedicalGeometry::qformRotation() const {
  const double b = quaternB, c = quaternC, d = quaternD;
  const double a = std::sqrt(std::max(0.0, 1.0 - (b * b + c * c + d * d)));
  return {{{a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)},
           {2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b)},
           {2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b}}};
}

double storableValue(double v, ValueType type) {
  switch (type) {
  case ValueType::UInt8: return clampRound<std::uint8_t>(v);
  case ValueType::Int8: return clampRound<std::int8_t>(v);
  case ValueType::UInt16: return clampRound<std::uint16_t>(v);
  case ValueType::Int16: return clampRound<std::int16_t>(v);
  case ValueType::UInt32: return clampRound<std::uint32_t>(v);
  case ValueType::Int32: return clampRound<std::int32_t>(v);
  case ValueType::Float32:
    if (std::isfinite(v) && std::fabs(v) > double(std::numeric_limits<float>::max()))
      return v > 0 ? double(std::numeric_limits<float>::max()) : double(std::numeric_limits<float>::lowest());
    return double(float(v));
  case ValueType::Float64: return v;
  }
  return v;
}

double Grid::outputValue(double v) const {
  const bool scaled = medical && medical->sclSlope != 0 && std::isfinite(medical->sclSlope) &&
                      !(medical->sclSlope == 1 && medical->sclInter == 0);
  if (!scaled) return storableValue(v, sourceType);
  return storableValue((v - medical->sclInter) / medical->sclSlope, sourceType) * medical->sclSlope + medical->sclInter;
}

std::size_t valueTypeSize(ValueType type) {
  switch (type) {
  case ValueType::UInt8:
  case ValueType::Int8: return 1;
  case ValueType::UInt16:
  case ValueType::Int16: return 2;
  case ValueType::UInt32:
  case ValueType::Int32:
  case ValueType::Float32: return 4;
  case ValueType::Float64: return 8;
  }
  return 8;
}

const char* valueTypeName(ValueType type) {
  switch (type) {
  case ValueType::UInt8: return "uint8";
  case ValueType::Int8: return "int8";
  case ValueType::UInt16: return "uint16";
  case ValueType::Int16: return "int16";
  case ValueType::UInt32: return "uint32";
  case ValueType::Int32: return "int32";
  case ValueType::Float32: return "float32";
  case ValueType::Float64: return "float64";
  }
  return "float64";
}

std::optional<ValueType> parseValueType(const std::string& name) {
  for (ValueType t : {ValueType::UInt8, ValueType::Int8, ValueType::UInt16, ValueType::Int16,
                      ValueType::UInt32, ValueType::Int32, ValueType::Float32, ValueType::Float64})
    if (name == valueTypeName(t)) return t;
  return std::nullopt;
}

std::size_t Grid::size() const {
  if (dims.empty()) return 0;
  std::size_t n = 1;
  for (std::size_t d : dims) n *= d;
  return n;
}

bool Grid::hasNoData() const {
  return std::any_of(noData.begin(), noData.end(), [](std::uint8_t f) { return f != 0; });
}

std::size_t Grid::noDataCount() const {
  return std::size_t(std::count_if(noData.begin(), noData.end(), [](std::uint8_t f) { return f != 0; }));
}

std::pair<double, double> Grid::valueRange() const {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!noData.empty() && noData[i]) continue;
    lo = std::min(lo, values[i]);
    hi = std::max(hi, values[i]);
  }
  if (lo > hi) return {0.0, 0.0};
  return {lo, hi};
}

std::size_t Grid::linearIndex(const std::vector<std::size_t>& index) const {
  assert(index.size() == dims.size());
  std::size_t linear = 0;
  for (std::size_t a = dims.size(); a-- > 0;) {
    assert(index[a] < dims[a]);
    linear = linear * dims[a] + index[a];
  }
  return linear;
}

Grid Grid::filled(std::vector<std::size_t> dims, double value) {
  Grid g;
  g.dims = std::move(dims);
  g.values.assign(g.size(), value);
  g.spacing.assign(g.dims.size(), 1.0);
  g.origin.assign(g.dims.size(), 0.0);
  return g;
}

std::optional<std::uint64_t> checkedSampleCount(const std::vector<std::uint64_t>& dims) {
  if (dims.empty()) return std::nullopt;
  std::uint64_t n = 1;
  for (std::uint64_t d : dims) {
    if (d == 0 || d > kMaxSamples) return std::nullopt;
    if (n > kMaxSamples / d) return std::nullopt;
    n *= d;
  }
  if (n > kMaxSamples) return std::nullopt;
  return n;
}

} // namespace splinewave::grid
