// SPDX-License-Identifier: AGPL-3.0-or-later
// Classification of a grid into the kinds the paper reconstructs (§4.1 curves, §4.2 terrain and
// volumes, §4.3 parametric surfaces).
#include "splinewave/app/dataset_kind.hpp"

namespace splinewave::app {

std::size_t displayRank(const std::vector<std::size_t>& dims) {
  std::size_t rank = dims.size();
  while (rank > 0 && dims[rank - 1] == 1) --rank;
  return rank;
}

DatasetKind classify(const grid::Grid& g) {
  if (g.values.size() != g.size()) return DatasetKind::Unsupported;
  return classifyShape(g);
}

DatasetKind classifyShape(const grid::Grid& g) {
  if (g.dims.empty()) return DatasetKind::Unsupported;
  if (!g.components.empty()) {
    if (g.dims.size() == 2 && g.dims[0] >= 2 && (g.dims[1] == 2 || g.dims[1] == 3) &&
        g.components.size() == g.dims[1])
      return DatasetKind::ParametricCurve;
    if (g.dims.size() == 3 && g.dims[0] >= 2 && g.dims[1] >= 2 && g.dims[2] == 3 &&
        g.components == std::vector<std::string>{"x", "y", "z"})
      return DatasetKind::ParametricSurface;
    return DatasetKind::Unsupported;
  }
  switch (displayRank(g.dims)) {
  case 1: return g.dims[0] >= 2 ? DatasetKind::Curve : DatasetKind::Unsupported;
  case 2: return DatasetKind::Terrain;
  case 3: return DatasetKind::Volume;
  default: return DatasetKind::Unsupported;
  }
}

std::string_view kindName(DatasetKind kind) {
  switch (kind) {
  case DatasetKind::Curve: return "curve";
  case DatasetKind::ParametricCurve: return "parametric curve";
  case DatasetKind::Terrain: return "terrain";
  case DatasetKind::ParametricSurface: return "parametric surface";
  case DatasetKind::Volume: return "volume";
  case DatasetKind::Unsupported: break;
  }
  return "unsupported";
}

} // namespace splinewave::app
