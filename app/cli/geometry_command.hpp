// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// What the geometry commands (mesh, iso, region) share: the input source with its warnings
// printed, the report keys they all start with, and the counts of the file written.
#include "splinewave/app/geometry_output.hpp"
#include "splinewave/app/report.hpp"
#include "splinewave/app/source.hpp"

#include <string>

namespace splinewave::cli {

/// app::openSource, warnings to stderr.
app::Source openInput(const std::string& path, std::size_t channels, bool decodeSamples = true);

/// input, output, dims, kind, channels_used, channels_total.
nlohmann::json geometryReport(const std::string& input, const std::string& output, const app::Source& source);

/// vertices, triangles, tetrahedra, polylines, segments: what the output file holds.
void putCounts(nlohmann::json& report, const app::GeometryCounts& counts);

/// The report with its timings as one JSON object on stdout (--json), or \p summary.
void finishReport(app::Report& report, bool json, const std::string& summary);

} // namespace splinewave::cli
