// SPDX-License-Identifier: AGPL-3.0-or-later
// libFuzzer target for the server side of `splinewave serve`: request path checks, Range
// headers and ROI queries — the parsing SwvServer::handle does before touching a file (the
// router itself is covered by tests/core/net/swv_server_test.cpp). Built from those sources
// alone, so the fuzz build stays small. Input: lines "path", "Range value", "query string".
#include "splinewave/error.hpp"
#include "splinewave/net/http_range.hpp"
#include "splinewave/net/request_path.hpp"
#include "splinewave/net/roi_query.hpp"

#include <cstdlib>
#include <string>
#include <vector>

namespace {

std::vector<std::string> lines(std::string_view s, std::size_t n) {
  std::vector<std::string> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto e = s.find('\n');
    out[i] = std::string(s.substr(0, e));
    if (e == std::string_view::npos) break;
    s.remove_prefix(e + 1);
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> queryArgs(const std::string& q) {
  std::vector<std::pair<std::string, std::string>> args;
  std::size_t i = 0;
  while (i <= q.size() && args.size() < 32) {
    const std::size_t j = std::min(q.find('&', i), q.size());
    const std::string part = q.substr(i, j - i);
    const auto eq = part.find('=');
    args.emplace_back(part.substr(0, eq), eq == std::string::npos ? "" : part.substr(eq + 1));
    i = j + 1;
  }
  return args;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace splinewave::net;
  const std::vector<std::string> f = lines(std::string_view(reinterpret_cast<const char*>(data), size), 3);
  const std::uint64_t fileSize = size ? data[0] * 7u : 0u;
  const RangeRequest r = parseRangeHeader(f[1], fileSize);
  if (r.kind == RangeKind::Single && !(r.first <= r.last && r.last < fileSize)) std::abort();
  if (const auto p = safeRelativePath(f[0])) {
    // No component may be empty, hidden, "." or "..".
    if (p->empty() || p->front() == '/' || p->front() == '.' || p->find("/.") != std::string::npos || p->find("//") != std::string::npos)
      std::abort();
  }
  try {
    const RoiQuery q = parseRoiQuery(queryArgs(f[2]));
    if (canonicalRoiQuery(q) != canonicalRoiQuery(parseRoiQuery(queryArgs(f[2])))) std::abort();
    (void)roiRegion(q, q.center.size());
  } catch (const splinewave::InvalidArgument&) {
  }
  return 0;
}
