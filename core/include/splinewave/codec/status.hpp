// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The result of decoding untrusted bytes. Decoders in splinewave::codec never throw on bad
/// input; they return a Status that says what was wrong and where.
#include <cstdint>
#include <string>
#include <utility>

namespace splinewave::codec {

/// Outcome of a decoder. ok == true means success (message empty, byteOffset 0). Otherwise
/// message says what was wrong and byteOffset is the offset, relative to the start of the
/// buffer handed to the decoder, of the byte at which the problem was detected.
struct Status {
  bool ok = true;
  std::string message;
  std::uint64_t byteOffset = 0;

  /// A successful status.
  static Status success() { return Status{}; }
  /// A failed status with \p what and the byte offset \p offset where it was detected.
  static Status failure(std::string what, std::uint64_t offset) {
    return Status{false, std::move(what), offset};
  }
  /// True on success.
  explicit operator bool() const { return ok; }
};

} // namespace splinewave::codec
