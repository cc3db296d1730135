// SPDX-License-Identifier: AGPL-3.0-or-later
// Reading range responses (RFC 9110 §14.4 Content-Range, §15.3.7 206, §15.5.17 416, §13.1.5
// If-Range and strong validators §8.8.1).
#include "splinewave/net/response_check.hpp"

namespace splinewave::net {

namespace {

std::string_view stripEol(std::string_view s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == '\n')) s.remove_suffix(1);
  return s;
}

void keepFirst(std::string& field, std::string_view value) {
  if (field.empty()) field.assign(value.substr(0, 1024)); // a validator longer than 1 KiB is cut, never grown
}

} // namespace

void ResponseHead::addLine(std::string_view line) {
  line = stripEol(line);
  if (line.size() >= 5 && line.substr(0, 5) == "HTTP/") {
    *this = ResponseHead{};
    const auto sp = line.find(' ');
    if (sp != std::string_view::npos && line.size() >= sp + 4) {
      const auto code = parseDecimal(line.substr(sp + 1, 3));
      if (code && *code >= 100 && *code <= 999) status = int(*code);
    }
    return;
  }
  const auto colon = line.find(':');
  if (colon == std::string_view::npos || colon == 0) return;
  const std::string_view name = trimOws(line.substr(0, colon)), value = trimOws(line.substr(colon + 1));
  if (equalsIgnoreCase(name, "content-length")) {
    if (!contentLength) contentLength = parseDecimal(value);
  } else if (equalsIgnoreCase(name, "content-range")) {
    keepFirst(contentRange, value);
  } else if (equalsIgnoreCase(name, "etag")) {
    keepFirst(etag, value);
  } else if (equalsIgnoreCase(name, "last-modified")) {
    keepFirst(lastModified, value);
  } else if (equalsIgnoreCase(name, "content-encoding")) {
    keepFirst(contentEncoding, value);
  }
}

Validator validatorOf(const ResponseHead& head) {
  if (!head.etag.empty() && !(head.etag.size() >= 2 && head.etag[0] == 'W' && head.etag[1] == '/'))
    return Validator{head.etag, true};
  if (!head.lastModified.empty()) return Validator{head.lastModified, false};
  return Validator{};
}

ResponseVerdict checkResponse(const ResponseHead& head, const RangeAsk& ask, const Validator& known,
                              std::uint64_t knownSize) {
  ResponseVerdict v;
  v.validator = validatorOf(head);
  auto fail = [&](ResponseAction a, std::string msg) {
    v.action = a;
    v.message = std::move(msg);
    return v;
  };
  const std::string status = "HTTP " + std::to_string(head.status);
  if (head.status == 0) return fail(ResponseAction::Retry, "no HTTP status line");
  if (head.status == 408 || head.status == 429 || head.status >= 500)
    return fail(ResponseAction::Retry, status + " (transient)");
  if (head.status == 416) {
    const auto cr = parseContentRange(head.contentRange);
    if (knownSize && cr && cr->unsatisfied && cr->total && *cr->total != knownSize)
      return fail(ResponseAction::Changed, status + ": the object is now " + std::to_string(*cr->total) + " bytes, was " +
                                               std::to_string(knownSize));
    return fail(ResponseAction::Retry, status + " (range not satisfiable" +
                                           (head.contentRange.empty() ? "" : ", Content-Range: " + head.contentRange) + ")");
  }
  if (head.status != 200 && head.status != 206)
    return fail(ResponseAction::Fatal, status + (head.status == 404 ? " (not found)" : head.status == 403 ? " (forbidden)" : ""));
  if (!head.contentEncoding.empty() && !equalsIgnoreCase(head.contentEncoding, "identity"))
    return fail(ResponseAction::Fatal, "the server compressed the body (Content-Encoding: " + head.contentEncoding +
                                           "); byte ranges need the stored bytes (turn gzip off for .swv)");
  if (!known.empty() && !v.validator.empty() && !(known == v.validator))
    return fail(ResponseAction::Changed, std::string("the object changed while it was read (") +
                                             (known.isEtag ? "ETag " : "Last-Modified ") + known.value + " -> " + v.validator.value + ")");
  if (!known.empty() && v.validator.empty() && head.status == 200)
    return fail(ResponseAction::Changed, "the object lost its validator (" + known.value + ") and was sent whole: treated as changed");
  if (head.status == 200) {
    if (head.contentLength) {
      if (knownSize && *head.contentLength != knownSize)
        return fail(ResponseAction::Changed, "the object is now " + std::to_string(*head.contentLength) + " bytes, was " +
                                                 std::to_string(knownSize));
      v.objectSize = head.contentLength;
    } else if (knownSize) {
      v.objectSize = knownSize;
    }
    v.action = ResponseAction::Whole;
    v.bodyOffset = 0;
    return v;
  }
  // 206
  const auto cr = parseContentRange(head.contentRange);
  if (!cr || cr->unsatisfied)
    return fail(ResponseAction::Retry, status + " with " +
                                           (head.contentRange.empty() ? std::string("no Content-Range")
                                                                      : "a malformed Content-Range \"" + head.contentRange + "\""));
  if (cr->total && knownSize && *cr->total != knownSize)
    return fail(ResponseAction::Changed, "the object is now " + std::to_string(*cr->total) + " bytes, was " + std::to_string(knownSize));
  const std::uint64_t total = cr->total ? *cr->total : knownSize;
  const bool endOk = cr->last == ask.last || (ask.lastIsCap && cr->last < ask.last && total && cr->last + 1 == total) ||
                     (total && ask.last >= total && cr->last + 1 == total);
  if (cr->first != ask.first || !endOk)
    return fail(ResponseAction::Retry, "Content-Range \"" + head.contentRange + "\" is not the range asked (bytes " +
                                           std::to_string(ask.first) + "-" + std::to_string(ask.last) + ")");
  if (head.contentLength && *head.contentLength != cr->last - cr->first + 1)
    return fail(ResponseAction::Retry, "Content-Length " + std::to_string(*head.contentLength) + " disagrees with Content-Range \"" +
                                           head.contentRange + "\"");
  v.action = ResponseAction::Partial;
  v.bodyOffset = cr->first;
  if (total) v.objectSize = total;
  return v;
}

} // namespace splinewave::net
