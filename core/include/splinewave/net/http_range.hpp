// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// HTTP byte ranges (RFC 9110 §14): the server's reading of a `Range` request header and the
/// client's reading of a `Content-Range` response header. Pure functions on untrusted text:
/// they never throw and never allocate from a number in the input (fuzzed by
/// tests/fuzz/http_request_fuzz.cpp and tests/fuzz/http_response_fuzz.cpp).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace splinewave::net {

/// What a server does with a `Range` header for a representation of `size` bytes.
enum class RangeKind {
  None,          ///< no Range header: 200 with the whole representation
  Single,        ///< one satisfiable range: 206 with bytes first … last
  Unsatisfiable, ///< valid syntax, no byte inside: 416 with `Content-Range: bytes */size`
  Ignored        ///< malformed, another unit or several ranges: ignored (RFC 9110 §14.2), 200
};

struct RangeRequest {
  RangeKind kind = RangeKind::None;
  std::uint64_t first = 0, last = 0; ///< inclusive, valid when kind == Single (last < size)
};

/// Interprets the value of a `Range` header (\p value, without the name; empty = absent) for a
/// representation of \p size bytes. Accepts `bytes=a-b`, `bytes=a-` and `bytes=-n` (suffix),
/// case-insensitive unit, optional whitespace; a range past the end is clipped; several ranges
/// are Ignored (the whole representation is sent, as object stores do); numbers longer than
/// 19 digits are malformed.
RangeRequest parseRangeHeader(std::string_view value, std::uint64_t size);

/// A parsed `Content-Range: bytes first-last/total` (or `bytes */total` on a 416).
struct ContentRange {
  bool unsatisfied = false;          ///< the `*/total` form
  std::uint64_t first = 0, last = 0; ///< inclusive (when !unsatisfied)
  std::optional<std::uint64_t> total; ///< absent for `/*`
};

/// Parses a `Content-Range` value; nullopt when malformed (first > last, last ≥ total, other
/// unit, missing parts, overflow).
std::optional<ContentRange> parseContentRange(std::string_view value);

/// `bytes first-last/total`.
std::string formatContentRange(std::uint64_t first, std::uint64_t last, std::uint64_t total);

/// Trims spaces and tabs (HTTP optional whitespace) from both ends.
std::string_view trimOws(std::string_view s);

/// Case-insensitive ASCII comparison.
bool equalsIgnoreCase(std::string_view a, std::string_view b);

/// Parses an unsigned decimal of 1 … 19 digits covering the whole of \p s; nullopt otherwise.
std::optional<std::uint64_t> parseDecimal(std::string_view s);

} // namespace splinewave::net
