// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/app/view_lattice.hpp"

#include "splinewave/error.hpp"
#include "splinewave/stream/grid_metadata.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

namespace splinewave::app {

bool ViewLattice::full() const {
  return std::all_of(step.begin(), step.end(), [](double s) { return s == 1.0; });
}

std::size_t ViewLattice::size() const {
  return std::accumulate(dims.begin(), dims.end(), std::size_t(1), std::multiplies<>());
}

ViewLattice viewLattice(std::span<const std::size_t> dims, std::size_t maxPerAxis, std::size_t maxPoints) {
  if (maxPerAxis < 2) throw InvalidArgument("maxPerAxis: a lattice needs at least 2 points per axis");
  ViewLattice v;
  v.dims.assign(dims.begin(), dims.end());
  v.step.assign(dims.size(), 1.0);
  std::size_t longest = 1, total = 1;
  for (std::size_t n : dims) longest = std::max(longest, n), total *= std::max<std::size_t>(n, 1);
  // One factor for every axis: the view keeps the data's aspect ratio.
  double factor = std::min(1.0, double(maxPerAxis) / double(longest));
  const std::size_t rank = std::size_t(std::count_if(dims.begin(), dims.end(), [](std::size_t n) { return n > 1; }));
  if (maxPoints > 0 && total > maxPoints && rank > 0)
    factor = std::min(factor, std::pow(double(maxPoints) / double(total), 1.0 / double(rank)));
  if (factor >= 1.0) return v;
  for (std::size_t a = 0; a < dims.size(); ++a) {
    const std::size_t n = dims[a];
    if (n < 2) continue;
    const std::size_t l = std::clamp<std::size_t>(std::size_t(std::floor(double(n) * factor)), 2, n);
    v.dims[a] = l;
    v.step[a] = double(n - 1) / double(l - 1);
  }
  return v;
}

namespace {

/// The lattice's axes that the field has (the grid's axes of more than one sample).
std::vector<std::size_t> activeAxes(const ViewLattice& lattice, const stream::StreamHeader& h) {
  if (lattice.dims.size() != h.originalDims.size())
    throw InvalidArgument("lattice: rank " + std::to_string(lattice.dims.size()) + " for a grid of rank " +
                          std::to_string(h.originalDims.size()));
  std::vector<std::size_t> axes;
  for (std::size_t a = 0; a < h.originalDims.size(); ++a)
    if (h.originalDims[a] > 1) axes.push_back(a);
  return axes;
}

/// The georeference and the NIfTI axes of a grid whose pixels are \p step times larger.
void scaleMetadata(grid::Grid& g, const std::vector<double>& step) {
  for (std::size_t a = 0; a < g.spacing.size() && a < step.size(); ++a) g.spacing[a] *= step[a];
  if (g.geo && step.size() >= 2) {
    auto& gt = g.geo->geoTransform;
    gt[1] *= step[0], gt[4] *= step[0];
    gt[2] *= step[1], gt[5] *= step[1];
  }
  if (g.medical)
    for (auto& row : g.medical->srow)
      for (std::size_t c = 0; c < 3 && c < step.size(); ++c) row[c] *= step[c];
}

} // namespace

wavelet::BSplineField viewField(const stream::StreamDecoder& decoder, std::size_t channels, const ViewLattice& lattice) {
  const std::vector<std::size_t> axes = activeAxes(lattice, decoder.header());
  wavelet::BSplineField f = decoder.field(channels);
  std::vector<double> step;
  for (std::size_t a : axes) step.push_back(lattice.step[a]);
  f.scaleSampleAxes(step);
  return f;
}

grid::Grid evaluateView(const stream::StreamDecoder& decoder, const wavelet::BSplineField& field,
                        const ViewLattice& lattice) {
  const stream::StreamHeader& h = decoder.header();
  const std::vector<std::size_t> axes = activeAxes(lattice, h);
  std::vector<std::vector<double>> coords;
  for (std::size_t a : axes) {
    std::vector<double> c(lattice.dims[a]);
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = double(i);
    coords.push_back(std::move(c));
  }
  grid::NdArray values = field.evaluateLattice(coords);
  grid::Grid g;
  g.dims = lattice.dims;
  g.values = std::move(values.data);
  g.spacing = h.spacing;
  g.origin = h.origin;
  g.sourceType = h.sourceType;
  stream::applyMetadataJson(h.metadataJson, g);
  scaleMetadata(g, lattice.step);
  const std::vector<std::uint8_t>& mask = decoder.noDataMask();
  if (!mask.empty()) { // the nearest sample's flag
    g.noData.assign(g.values.size(), 0);
    std::vector<std::size_t> index(g.dims.size(), 0);
    for (std::size_t i = 0; i < g.values.size(); ++i) {
      std::size_t source = 0, stride = 1;
      for (std::size_t a = 0; a < g.dims.size(); ++a) {
        const auto n = std::size_t(h.originalDims[a]);
        source += std::min(n - 1, std::size_t(std::lround(double(index[a]) * lattice.step[a]))) * stride;
        stride *= n;
      }
      g.noData[i] = mask[source];
      for (std::size_t a = 0; a < index.size() && ++index[a] == g.dims[a]; ++a) index[a] = 0;
    }
  }
  return g;
}

} // namespace splinewave::app
