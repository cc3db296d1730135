// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// A file written through a buffer of about 1 MB, for exporters that stream their content instead
// of formatting it whole in memory (internal to core/src/mesh).
#include "splinewave/error.hpp"

#include <cstdio>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace splinewave::mesh::detail {

/// Opens \p path for writing (truncating it); errors name \p target (the file the user asked for,
/// when \p path is its temporary). The caller appends to text and calls flushIfFull().
class BufferedFile {
public:
  static constexpr std::size_t kBufferBytes = std::size_t(1) << 20;

  BufferedFile(const std::string& path, std::string target) : m_target(std::move(target)), m_file(std::fopen(path.c_str(), "wb")) {
    if (m_file == nullptr) throw FileError(m_target, "cannot open its temporary file for writing");
    text.reserve(kBufferBytes + 4096);
  }
  ~BufferedFile() {
    if (m_file != nullptr) std::fclose(m_file);
  }
  BufferedFile(const BufferedFile&) = delete;
  BufferedFile& operator=(const BufferedFile&) = delete;

  std::string text; ///< appended to by the caller, written out by flushIfFull() / flush()

  void flushIfFull() {
    if (text.size() >= kBufferBytes) flush();
  }
  void flush() {
    if (!text.empty() && std::fwrite(text.data(), 1, text.size(), m_file) != text.size()) fail();
    text.clear();
  }
  /// Appends the bytes of \p v (trivially copyable) to the buffer.
  template <class T>
  void put(const T& v) {
    text.append(reinterpret_cast<const char*>(&v), sizeof v);
    flushIfFull();
  }
  /// Appends the whole content of the file at \p path.
  void append(const std::string& path) {
    flush();
    std::FILE* in = std::fopen(path.c_str(), "rb");
    if (in == nullptr) throw FileError(m_target, "cannot reopen a temporary file of it");
    std::vector<char> block(kBufferBytes);
    std::size_t n;
    bool ok = true;
    while (ok && (n = std::fread(block.data(), 1, block.size(), in)) > 0) ok = std::fwrite(block.data(), 1, n, m_file) == n;
    ok = ok && !std::ferror(in);
    std::fclose(in);
    if (!ok) fail();
  }
  /// Flushes and closes; throws FileError when any write failed.
  void close() {
    flush();
    const bool ok = std::fclose(m_file) == 0;
    m_file = nullptr;
    if (!ok) fail();
  }

private:
  [[noreturn]] void fail() { throw FileError(m_target, "write failed (disk full?)"); }
  std::string m_target;
  std::FILE* m_file;
};

} // namespace splinewave::mesh::detail
