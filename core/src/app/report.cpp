// SPDX-License-Identifier: AGPL-3.0-or-later
// Report helpers of the application layer.
#include "splinewave/app/report.hpp"

#include <cmath>

namespace splinewave::app {

nlohmann::json jsonNumber(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string dimsString(const std::vector<std::size_t>& dims) {
  std::string s;
  for (std::size_t a = 0; a < dims.size(); ++a) {
    if (a) s += 'x';
    s += std::to_string(dims[a]);
  }
  return s;
}

} // namespace splinewave::app
