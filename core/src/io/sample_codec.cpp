// SPDX-License-Identifier: AGPL-3.0-or-later
// Sample encoding/decoding for every grid::ValueType (see sample_codec.hpp).
#include "splinewave/io/sample_codec.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace splinewave::io {

using grid::ValueType;

bool hostIsLittleEndian() { return std::endian::native == std::endian::little; }

namespace {

template <typename T> T loadSample(const unsigned char* p, bool swapBytes) {
  unsigned char buf[sizeof(T)];
  std::memcpy(buf, p, sizeof(T));
  if (swapBytes) std::reverse(buf, buf + sizeof(T));
  T v;
  std::memcpy(&v, buf, sizeof(T));
  return v;
}

template <typename T> void storeSample(T v, bool swapBytes, unsigned char* p) {
  unsigned char buf[sizeof(T)];
  std::memcpy(buf, &v, sizeof(T));
  if (swapBytes) std::reverse(buf, buf + sizeof(T));
  std::memcpy(p, buf, sizeof(T));
}

template <typename T> void decodeAs(const unsigned char* bytes, std::size_t n, bool swap, double* out) {
  for (std::size_t i = 0; i < n; ++i) out[i] = double(loadSample<T>(bytes + i * sizeof(T), swap));
}

template <typename T> void encodeAs(const double* in, std::size_t n, ValueType type, bool swap,
                                    unsigned char* bytes) {
  for (std::size_t i = 0; i < n; ++i)
    storeSample<T>(static_cast<T>(storableValue(in[i], type)), swap, bytes + i * sizeof(T));
}

} // namespace

bool isFloatType(ValueType type) { return type == ValueType::Float32 || type == ValueType::Float64; }

double lowestValue(ValueType type) {
  switch (type) {
  case ValueType::UInt8: return 0;
  case ValueType::Int8: return std::numeric_limits<std::int8_t>::lowest();
  case ValueType::UInt16: return 0;
  case ValueType::Int16: return std::numeric_limits<std::int16_t>::lowest();
  case ValueType::UInt32: return 0;
  case ValueType::Int32: return std::numeric_limits<std::int32_t>::lowest();
  case ValueType::Float32: return double(std::numeric_limits<float>::lowest());
  case ValueType::Float64: return std::numeric_limits<double>::lowest();
  }
  return 0;
}

void decodeSamples(const unsigned char* bytes, std::size_t count, ValueType type, bool swapBytes,
                   double* out) {
  switch (type) {
  case ValueType::UInt8: return decodeAs<std::uint8_t>(bytes, count, swapBytes, out);
  case ValueType::Int8: return decodeAs<std::int8_t>(bytes, count, swapBytes, out);
  case ValueType::UInt16: return decodeAs<std::uint16_t>(bytes, count, swapBytes, out);
  case ValueType::Int16: return decodeAs<std::int16_t>(bytes, count, swapBytes, out);
  case ValueType::UInt32: return decodeAs<std::uint32_t>(bytes, count, swapBytes, out);
  case ValueType::Int32: return decodeAs<std::int32_t>(bytes, count, swapBytes, out);
  case ValueType::Float32: return decodeAs<float>(bytes, count, swapBytes, out);
  case ValueType::Float64: return decodeAs<double>(bytes, count, swapBytes, out);
  }
}

void encodeSamples(const double* in, std::size_t count, ValueType type, bool swapBytes,
                   unsigned char* bytes) {
  switch (type) {
  case ValueType::UInt8: return encodeAs<std::uint8_t>(in, count, type, swapBytes, bytes);
  case ValueType::Int8: return encodeAs<std::int8_t>(in, count, type, swapBytes, bytes);
  case ValueType::UInt16: return encodeAs<std::uint16_t>(in, count, type, swapBytes, bytes);
  case ValueType::Int16: return encodeAs<std::int16_t>(in, count, type, swapBytes, bytes);
  case ValueType::UInt32: return encodeAs<std::uint32_t>(in, count, type, swapBytes, bytes);
  case ValueType::Int32: return encodeAs<std::int32_t>(in, count, type, swapBytes, bytes);
  case ValueType::Float32: return encodeAs<float>(in, count, type, swapBytes, bytes);
  case ValueType::Float64: return encodeAs<double>(in, count, type, swapBytes, bytes);
  }
}

} // namespace splinewave::io
