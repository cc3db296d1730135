// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// `analyze`: the multiresolution analysis of a grid without compression — the channels' energies
/// by eq. (5), their total against an independent quadrature of ‖f‖², and the round trip error
/// of a full decomposition and reconstruction (paper §2.1).
#include "splinewave/app/report.hpp"
#include "splinewave/grid/grid.hpp"

#include <vector>

namespace splinewave::app {

struct Analysis {
  std::vector<std::size_t> dims;
  int order = 0, levels = 0;
  double valueMin = 0, valueMax = 0;
  std::vector<double> channelEnergy;   ///< eq. (5): entry 0 the coarse channel, then levels 0 … M − 1
  double energyTotal = 0;              ///< their sum = ‖f‖² over the unit domain (data units²)
  double energyQuadrature = 0;         ///< ‖f‖² by Gauss–Legendre quadrature of the finest function
  double maxReconstructionError = 0;   ///< max |reconstruct(decompose(samples)) − samples| over valid samples
  nlohmann::json timingsMs = nlohmann::json::object();
};

/// Analyses \p grid (no-data filled smoothly first) with order \p order and \p levels (−1:
/// default). Throws InvalidSetting for a bad order or level count.
Analysis analyzeGrid(const grid::Grid& grid, int order = 4, int levels = -1);

/// The JSON form (keys dims, order, levels, value_range, channel_energy, energy_total,
/// energy_quadrature, max_reconstruction_error, timings_ms).
nlohmann::json toJson(const Analysis& analysis);

} // namespace splinewave::app
