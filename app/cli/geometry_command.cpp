// SPDX-License-Identifier: AGPL-3.0-or-later
#include "geometry_command.hpp"

#include "json_report.hpp"

#include <iostream>

namespace splinewave::cli {

app::Source openInput(const std::string& path, std::size_t channels, bool decodeSamples) {
  app::Source s = app::openSource(path, channels, decodeSamples);
  for (const auto& w : s.warnings) std::cerr << "splinewave: warning: " << path << ": " << w << "\n";
  return s;
}

nlohmann::json geometryReport(const std::string& input, const std::string& output, const app::Source& source) {
  nlohmann::json r;
  r["input"] = input;
  r["output"] = output;
  r["dims"] = source.samples.dims;
  r["kind"] = std::string(app::kindName(source.kind));
  r["channels_used"] = source.stepsUsed;
  r["channels_total"] = source.stepsAvailable;
  return r;
}

void putCounts(nlohmann::json& report, const app::GeometryCounts& c) {
  report["vertices"] = c.vertices;
  report["triangles"] = c.triangles;
  report["tetrahedra"] = c.tetrahedra;
  report["polylines"] = c.polylines;
  report["segments"] = c.segments;
  report["format"] = c.format;
  report["written"] = {{"format", c.format},
                       {"points", c.vertices},
                       {"triangles", c.triangles},
                       {"tetrahedra", c.tetrahedra},
                       {"polylines", c.polylines}};
}

void finishReport(app::Report& report, bool json, const std::string& summary) {
  report.values["timings_ms"] = report.timings;
  if (json) printJson(report.values);
  else std::cout << summary << "\n";
}

} // namespace splinewave::cli
