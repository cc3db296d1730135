// SPDX-License-Identifier: AGPL-3.0-or-later
// HTTP byte ranges: Range request headers (RFC 9110 §14.2) and Content-Range (§14.4).
#include "splinewave/net/http_range.hpp"

namespace splinewave::net {

std::string_view trimOws(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = char(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = char(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

std::optional<std::uint64_t> parseDecimal(std::string_view s) {
  if (s.empty() || s.size() > 19) return std::nullopt;
  std::uint64_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + std::uint64_t(c - '0');
  }
  return v;
}

RangeRequest parseRangeHeader(std::string_view value, std::uint64_t size) {
  RangeRequest r;
  value = trimOws(value);
  if (value.empty()) return r;
  r.kind = RangeKind::Ignored;
  const auto eq = value.find('=');
  if (eq == std::string_view::npos || !equalsIgnoreCase(trimOws(value.substr(0, eq)), "bytes")) return r;
  const std::string_view spec = trimOws(value.substr(eq + 1));
  if (spec.find(',') != std::string_view::npos) return r; // several ranges: the whole object
  const auto dash = spec.find('-');
  if (dash == std::string_view::npos) return r;
  const std::string_view a = trimOws(spec.substr(0, dash)), b = trimOws(spec.substr(dash + 1));
  if (a.empty()) { // suffix: the last n bytes
    const auto n = parseDecimal(b);
    if (!n) return r;
    if (*n == 0 || size == 0) return RangeRequest{RangeKind::Unsatisfiable, 0, 0};
    const std::uint64_t take = *n < size ? *n : size;
    return RangeRequest{RangeKind::Single, size - take, size - 1};
  }
  const auto first = parseDecimal(a);
  if (!first) return r;
  std::uint64_t last = ~std::uint64_t(0);
  if (!b.empty()) {
    const auto l = parseDecimal(b);
    if (!l || *l < *first) return r;
    last = *l;
  }
  if (*first >= size) return RangeRequest{RangeKind::Unsatisfiable, 0, 0};
  return RangeRequest{RangeKind::Single, *first, last < size ? last : size - 1};
}

std::optional<ContentRange> parseContentRange(std::string_view value) {
  value = trimOws(value);
  const auto sp = value.find(' ');
  if (sp == std::string_view::npos || !equalsIgnoreCase(value.substr(0, sp), "bytes")) return std::nullopt;
  const std::string_view rest = trimOws(value.substr(sp + 1));
  const auto slash = rest.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  const std::string_view range = trimOws(rest.substr(0, slash)), total = trimOws(rest.substr(slash + 1));
  ContentRange cr;
  if (total != "*") {
    cr.total = parseDecimal(total);
    if (!cr.total) return std::nullopt;
  }
  if (range == "*") {
    if (!cr.total) return std::nullopt;
    cr.unsatisfied = true;
    return cr;
  }
  const auto dash = range.find('-');
  if (dash == std::string_view::npos) return std::nullopt;
  const auto first = parseDecimal(range.substr(0, dash)), last = parseDecimal(range.substr(dash + 1));
  if (!first || !last || *first > *last) return std::nullopt;
  if (cr.total && *last >= *cr.total) return std::nullopt;
  cr.first = *first;
  cr.last = *last;
  return cr;
}

std::string formatContentRange(std::uint64_t first, std::uint64_t last, std::uint64_t total) {
  return "bytes " + std::to_string(first) + "-" + std::to_string(last) + "/" + std::to_string(total);
}

} // namespace splinewave::net
