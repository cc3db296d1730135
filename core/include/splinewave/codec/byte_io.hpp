// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Little-endian byte writing and bounds-checked reading for the .swv format. The reader never
/// reads past its buffer: a short read sets a failure status naming the field and byte offset.
#include "splinewave/codec/status.hpp"

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace splinewave::codec {

class ByteWriter {
public:
  std::vector<std::uint8_t>& bytes() { return m_bytes; }
  std::size_t size() const { return m_bytes.size(); }
  template <class T> void put(T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T)); // the formats are little-endian; so are our targets
    m_bytes.insert(m_bytes.end(), b, b + sizeof(T));
  }
  void putBytes(std::span<const std::uint8_t> b) { m_bytes.insert(m_bytes.end(), b.begin(), b.end()); }
  /// Overwrites a previously written value at \p offset.
  template <class T> void patch(std::size_t offset, T value) { std::memcpy(&m_bytes[offset], &value, sizeof(T)); }

private:
  std::vector<std::uint8_t> m_bytes;
};

class ByteReader {
public:
  explicit ByteReader(std::span<const std::uint8_t> bytes, std::uint64_t base = 0) : m_bytes(bytes), m_base(base) {}
  /// Reads a T named \p field; on a short buffer records the failure and returns T{}.
  template <class T> T get(const char* field) {
    T value{};
    if (!m_status.ok) return value;
    if (m_bytes.size() - m_pos < sizeof(T)) {
      m_status = codec::Status::failure(std::string("truncated at field ") + field, m_base + m_pos);
      return value;
    }
    std::memcpy(&value, m_bytes.data() + m_pos, sizeof(T));
    m_pos += sizeof(T);
    return value;
  }
  /// The next \p n bytes (empty span and failure if fewer remain).
  std::span<const std::uint8_t> getBytes(std::uint64_t n, const char* field) {
    if (!m_status.ok) return {};
    if (m_bytes.size() - m_pos < n) {
      m_status = codec::Status::failure(std::string("truncated at field ") + field, m_base + m_pos);
      return {};
    }
    auto s = m_bytes.subspan(m_pos, std::size_t(n));
    m_pos += std::size_t(n);
    return s;
  }
  /// Records a validation failure of \p field at the offset just before it was read.
  void fail(const std::string& message, std::size_t fieldSize) {
    if (m_status.ok) m_status = codec::Status::failure(message, m_base + m_pos - std::min(m_pos, fieldSize));
  }
  std::size_t position() const { return m_pos; }
  const codec::Status& status() const { return m_status; }

private:
  std::span<const std::uint8_t> m_bytes;
  std::uint64_t m_base;
  std::size_t m_pos = 0;
  codec::Status m_status;
};

} // namespace splinewave::codec
