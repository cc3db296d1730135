// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The client's reading of an HTTP response to a range request: header lines as libcurl hands
/// them over, the strong validator (ETag, else Last-Modified), and the decision what to do
/// with the body — the checklist of hosts that ignore Range (200), send a wrong Content-Range,
/// compress the body, or replaced the object (validator changed). Pure code on untrusted text,
/// fuzzed by tests/fuzz/http_response_fuzz.cpp.
#include "splinewave/net/http_range.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace splinewave::net {

/// The status line and the headers that matter, of the last response block (a redirect or
/// `100 Continue` block is replaced by the next status line).
struct ResponseHead {
  int status = 0;                            ///< 0 until a status line arrived
  std::optional<std::uint64_t> contentLength;
  std::string contentRange;                  ///< raw value ("" if absent)
  std::string etag, lastModified, contentEncoding;

  /// Takes one header line (with or without CRLF): `HTTP/x[.y] NNN …` starts a new block;
  /// `Name: value` lines fill the fields above (case-insensitive names, folded duplicates keep
  /// the first); anything else is ignored. Never throws.
  void addLine(std::string_view line);
};

/// The strong validator of a response: a strong ETag (not `W/`), else Last-Modified, else none.
struct Validator {
  std::string value;  ///< the header value as sent (quotes kept), "" = none
  bool isEtag = false;
  bool empty() const { return value.empty(); }
  bool operator==(const Validator&) const = default;
};
Validator validatorOf(const ResponseHead& head);

/// What the client asked for: bytes first … last (inclusive); last = kToEnd when the size is
/// not known yet (the speculative first request asks 0 … 64 KiB − 1 and accepts a shorter one).
struct RangeAsk {
  std::uint64_t first = 0, last = 0;
  bool lastIsCap = false; ///< true: the server may end earlier at the object's end (size unknown)
};

/// The verdict on a response head.
enum class ResponseAction {
  Partial,   ///< 206 with the range asked (or its clipped end): body starts at `first`
  Whole,     ///< 200: the whole object, body starts at byte 0 (Range ignored) — read it progressively
  Changed,   ///< the object is not the one read so far (validator or size differs)
  Retry,     ///< transient: 5xx, 408, 429, 416 or a Content-Range other than the one asked
  Fatal      ///< 4xx, a compressed body, a 206 without a usable Content-Range, …
};

struct ResponseVerdict {
  ResponseAction action = ResponseAction::Fatal;
  std::uint64_t bodyOffset = 0;               ///< object offset of the first body byte
  std::optional<std::uint64_t> objectSize;    ///< from Content-Range total or a 200's length
  Validator validator;
  std::string message;                        ///< why (for Changed, Retry, Fatal)
};

/// Judges \p head for the request \p ask, given what is known of the object so far
/// (\p known: empty before the first response; \p knownSize: 0 = unknown). Never throws.
ResponseVerdict checkResponse(const ResponseHead& head, const RangeAsk& ask, const Validator& known,
                              std::uint64_t knownSize);

} // namespace splinewave::net
