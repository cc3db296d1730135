// SPDX-License-Identifier: AGPL-3.0-or-later
#include "json_report.hpp"

#include <iostream>

namespace splinewave::cli {

void printJson(const nlohmann::json& report) { std::cout << report.dump(2) << "\n" << std::flush; }

} // namespace splinewave::cli
