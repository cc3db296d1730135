// SPDX-License-Identifier: AGPL-3.0-or-later
// Request paths → files inside the served folder (no traversal, no symlink escape).
#include "splinewave/net/request_path.hpp"

namespace splinewave::net {

std::optional<std::string> safeRelativePath(std::string_view path) {
  if (path.empty() || path.front() != '/' || path.size() > 1024) return std::nullopt;
  std::string out;
  std::size_t components = 0;
  std::size_t i = 1;
  while (i <= path.size()) {
    const std::size_t j = std::min(path.find('/', i), path.size());
    const std::string_view c = path.substr(i, j - i);
    if (c.empty() || c.front() == '.' || c.find('\\') != std::string_view::npos || c.find('\0') != std::string_view::npos)
      return std::nullopt;
    if (++components > 16) return std::nullopt;
    if (!out.empty()) out += '/';
    out.append(c);
    i = j + 1;
  }
  return out;
}

std::optional<std::filesystem::path> resolveInside(const std::filesystem::path& root, const std::string& relative) {
  std::error_code ec;
  const std::filesystem::path base = std::filesystem::canonical(root, ec);
  if (ec) return std::nullopt;
  const std::filesystem::path full = std::filesystem::canonical(base / relative, ec);
  if (ec) return std::nullopt;
  // Inside: base is a proper prefix of full, component by component.
  auto b = base.begin(), f = full.begin();
  for (; b != base.end(); ++b, ++f)
    if (f == full.end() || *b != *f) return std::nullopt;
  if (f == full.end()) return std::nullopt; // the folder itself
  if (!std::filesystem::is_regular_file(full, ec) || ec) return std::nullopt;
  return full;
}

} // namespace splinewave::net
