// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/app/view_lattice.hpp"

#include "splinewave/error.hpp"
#include "splinewave/stream/grid_metadata.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

namespace splinewave::app {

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

} // namespace

wavelet::BSplineField viewField(const stream::StreamHeader& header, wavelet::BSplineField gridField, const ViewLattice& lattice) {
  std::vector<double> step;
  for (std::size_t a : activeAxes(lattice, header)) step.push_back(lattice.step[a]);
  gridField.scaleSampleAxes(step);
  return gridField;
}

wavelet::BSplineField viewField(const stream::StreamDecoder& decoder, std::size_t channels, const ViewLattice& lattice) {
  return viewField(decoder.header(), decoder.field(channels), lattice);
}

namespace {

/// \p field on \p lattice, its unit one lattice step (\p latticeUnits, viewField's) or one grid sample.
grid::Grid evaluate(const stream::StreamDecoder& decoder, const wavelet::BSplineField& field, const ViewLattice& lattice,
                    bool latticeUnits) {
  const stream::StreamHeader& h = decoder.header();
  const std::vector<std::size_t> axes = activeAxes(lattice, h);
  std::vector<std::vector<double>> coords;
  for (std::size_t a : axes) {
    std::vector<double> c(lattice.dims[a]);
    const double first = lattice.firstPosition(a);
    for (std::size_t i = 0; i < c.size(); ++i)
      c[i] = latticeUnits ? first / lattice.step[a] + double(i) : first + double(i) * lattice.step[a];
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
  grid::placeOnSubLattice(g, lattice);
  const std::vector<std::uint8_t>& mask = decoder.noDataMask();
  if (!mask.empty()) { // the nearest sample's flag
    g.noData.assign(g.values.size(), 0);
    std::vector<std::size_t> index(g.dims.size(), 0);
    for (std::size_t i = 0; i < g.values.size(); ++i) {
      std::size_t source = 0, stride = 1;
      for (std::size_t a = 0; a < g.dims.size(); ++a) {
        const auto n = std::size_t(h.originalDims[a]);
        source += lattice.nearestSample(a, index[a], n) * stride;
        stride *= n;
      }
      g.noData[i] = mask[source];
      for (std::size_t a = 0; a < index.size() && ++index[a] == g.dims[a]; ++a) index[a] = 0;
    }
  }
  return g;
}

} // namespace

grid::Grid evaluateView(const stream::StreamDecoder& decoder, const wavelet::BSplineField& field, const ViewLattice& lattice) {
  return evaluate(decoder, field, lattice, true);
}

grid::Grid evaluateGridField(const stream::StreamDecoder& decoder, const wavelet::BSplineField& gridField,
                             const ViewLattice& lattice) {
  return evaluate(decoder, gridField, lattice, false);
}

} // namespace splinewave::app
