// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave analyze IN [--order K] [--levels M] [--json]`: the wavelet analysis of a grid
// (paper §2.1) — per-channel energy by eq. (5), its total against an independent quadrature of
// ‖f‖², and the max error of a full decompose + reconstruct — without compressing.
#include "cli_commands.hpp"
#include "json_report.hpp"
#include "settings_options.hpp"

#include "splinewave/app/analysis.hpp"
#include "splinewave/io/grid_io.hpp"

#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace splinewave::cli {

namespace {

struct AnalyzeOptions {
  std::string input;
  bool json = false;
  SettingOptions compression;
};

void runAnalyze(const AnalyzeOptions& o) {
  Stopwatch clock;
  const grid::Grid g = io::readGrid(o.input);
  const double readMs = clock.lap();
  const nlohmann::json s = o.compression.values();
  app::Analysis a = app::analyzeGrid(g, s["order"].get<int>(), s["levels"].get<int>());
  a.timingsMs["read"] = readMs;
  nlohmann::json j = app::toJson(a);
  j["input"] = o.input;
  if (o.json) {
    printJson(j);
    return;
  }
  std::ostringstream out;
  out << o.input << ": " << dimsString(a.dims) << ", order " << a.order << ", " << a.levels << " levels, values ["
      << a.valueMin << ", " << a.valueMax << "]\n";
  out << std::scientific << std::setprecision(6);
  for (std::size_t c = 0; c < a.channelEnergy.size(); ++c)
    out << "  channel " << c << (c == 0 ? " (coarse)" : "") << ": energy " << a.channelEnergy[c] << "\n";
  out << "  total (eq. 5) " << a.energyTotal << ", by quadrature " << a.energyQuadrature << " (relative difference "
      << std::abs(a.energyTotal - a.energyQuadrature) / std::max(1e-300, std::abs(a.energyQuadrature)) << ")\n";
  out << "  max |reconstruct(decompose(f)) − f| = " << a.maxReconstructionError << "\n";
  std::cout << out.str();
}

Registrar registerAnalyze([](CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "analyze", "Wavelet analysis of a grid: channel energies (eq. 5), their total by quadrature, round-trip error");
  cmd->add_option("input", o->input, "Input grid (GeoTIFF and other GDAL rasters, NIfTI, raw + sidecar)")->required();
  addSettingOptions(cmd, app::kCompression, {"order", "levels"}, o->compression);
  cmd->add_flag("--json", o->json, "Print one JSON object on stdout");
  cmd->callback([o] { runAnalyze(*o); });
});

} // namespace

} // namespace splinewave::cli
