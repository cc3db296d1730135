// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// File-name helpers shared by the readers and writers (internal to core/src/io).
#include <string>

namespace splinewave::io::detail {

/// True if \p s ends with \p suffix (case-sensitive).
inline bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

} // namespace splinewave::io::detail
