// SPDX-License-Identifier: AGPL-3.0-or-later
// Text-header field parsing shared by the NRRD and MetaImage readers (see text_header.hpp).
#include "text_header.hpp"

#include "splinewave/error.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

namespace splinewave::io::detail {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string where(const HeaderField& f) { return "line " + std::to_string(f.line) + ": field '" + f.key + "': "; }

std::vector<double> parseNumbers(const std::string& path, const HeaderField& f, int expected) {
  std::vector<double> out;
  for (const std::string& w : words(f.value)) {
    double v = 0;
    const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
    if (r.ec != std::errc() || r.ptr != w.data() + w.size() || !std::isfinite(v))
      throw FileError(path, where(f) + "'" + w + "' is not a number");
    out.push_back(v);
  }
  if (expected >= 0 && out.size() != std::size_t(expected))
    throw FileError(path, where(f) + "expected " + std::to_string(expected) + " numbers, found " +
                              std::to_string(out.size()) + " ('" + f.value + "')");
  return out;
}

std::vector<std::uint64_t> parseCounts(const std::string& path, const HeaderField& f, int expected,
                                       std::uint64_t minimum) {
  std::vector<std::uint64_t> out;
  for (double v : parseNumbers(path, f, expected)) {
    if (v != std::floor(v) || v < double(minimum) || v > 9.0e15)
      throw FileError(path, where(f) + "'" + f.value + "' must be whole numbers of at least " + std::to_string(minimum));
    out.push_back(std::uint64_t(v));
  }
  return out;
}

std::int64_t parseInteger(const std::string& path, const HeaderField& f) {
  const double v = parseNumbers(path, f, 1)[0];
  if (v != std::floor(v) || std::fabs(v) > 9.0e15) throw FileError(path, where(f) + "'" + f.value + "' is not an integer");
  return std::int64_t(v);
}

} // namespace splinewave::io::detail
