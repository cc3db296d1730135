// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Splitting option texts into fields (--roi "cx,cy;rx,ry;…", --window "X0:X1,Y0:Y1").
#include <string>
#include <vector>

namespace splinewave::cli {

/// \p s without leading and trailing spaces and tabs.
std::string trim(const std::string& s);
/// The fields of \p s between the separators \p sep (empty fields kept; one field if none).
std::vector<std::string> split(const std::string& s, char sep);

} // namespace splinewave::cli
