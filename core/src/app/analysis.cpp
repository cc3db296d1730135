// SPDX-License-Identifier: AGPL-3.0-or-later
// The multiresolution analysis of a grid (paper §2.1, eq. 5): decomposition, per-channel energy,
// an independent quadrature of the total, and the reconstruction round trip.
#include "splinewave/app/analysis.hpp"

#include "splinewave/grid/fill_no_data.hpp"
#include "splinewave/wavelet/pyramid.hpp"
#include "splinewave/wavelet/quadrature_norm.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <algorithm>
#include <cmath>

namespace splinewave::app {

Analysis analyzeGrid(const grid::Grid& input, int order, int levels) {
  Stopwatch clock;
  Analysis a;
  a.dims = input.dims;
  std::tie(a.valueMin, a.valueMax) = input.valueRange();
  grid::Grid g = input;
  if (g.hasNoData()) grid::fillNoData(g);
  grid::NdArray samples(g.dims);
  samples.data = g.values;
  const wavelet::TransformPlan plan = wavelet::planTransform(g.dims, order, levels);
  a.order = plan.layout.order;
  a.levels = plan.layout.levels;
  a.timingsMs["prepare"] = clock.lap();

  const wavelet::Pyramid pyramid = wavelet::forwardTransform(samples, plan);
  a.timingsMs["decompose"] = clock.lap();
  a.channelEnergy = wavelet::channelEnergies(pyramid);
  for (double e : a.channelEnergy) a.energyTotal += e;
  a.timingsMs["energy"] = clock.lap();

  const wavelet::BSplineField finest = wavelet::fieldAtLevel(pyramid, plan, plan.layout.levels);
  a.energyQuadrature = wavelet::squaredNormByQuadrature(finest);
  a.timingsMs["quadrature"] = clock.lap();

  const grid::NdArray back = wavelet::inverseTransform(pyramid, plan, plan.layout.levels);
  for (std::size_t i = 0; i < input.values.size() && i < back.data.size(); ++i) {
    if (!input.noData.empty() && input.noData[i]) continue;
    a.maxReconstructionError = std::max(a.maxReconstructionError, std::abs(back.data[i] - input.values[i]));
  }
  a.timingsMs["reconstruct"] = clock.lap();
  return a;
}

nlohmann::json toJson(const Analysis& a) {
  nlohmann::json j;
  j["dims"] = a.dims;
  j["order"] = a.order;
  j["levels"] = a.levels;
  j["value_range"] = {jsonNumber(a.valueMin), jsonNumber(a.valueMax)};
  nlohmann::json e = nlohmann::json::array();
  for (double v : a.channelEnergy) e.push_back(jsonNumber(v));
  j["channel_energy"] = e;
  j["energy_total"] = jsonNumber(a.energyTotal);
  j["energy_quadrature"] = jsonNumber(a.energyQuadrature);
  j["max_reconstruction_error"] = jsonNumber(a.maxReconstructionError);
  j["timings_ms"] = a.timingsMs;
  return j;
}

} // namespace splinewave::app
