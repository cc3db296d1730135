// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// The command line's output helpers: the --json object (exactly one on stdout) and the
// application layer's report helpers under their CLI names.
#include "splinewave/app/report.hpp"
#include "splinewave/util/file_bytes.hpp"

#include <nlohmann/json.hpp>

namespace splinewave::cli {

using app::dimsString;
using app::jsonNumber;
using app::Stopwatch;
using util::readFileBytes;
using util::writeFileAtomic;

/// Prints \p report as one JSON object (indented, non-finite numbers as null) and a newline on
/// stdout.
void printJson(const nlohmann::json& report);

} // namespace splinewave::cli
