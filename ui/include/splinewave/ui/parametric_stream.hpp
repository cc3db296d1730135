// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Parametric surfaces in the studio: the application layer's three coordinate streams
/// (splinewave/app/parametric_streams.hpp) under the studio's names.
#include "splinewave/app/dataset_kind.hpp"
#include "splinewave/app/parametric_streams.hpp"
#include "splinewave/app/surface_meshing.hpp"

#include <memory>

namespace splinewave::ui {

using app::combinedReport;
using app::compressSurface;
using app::coordinateGrid;
using app::DecodedSurface;
using app::decodeSurface;
using app::ParametricStreams;

/// True for a parametric surface grid (app::classify).
inline bool isParametricSurface(const grid::Grid& g) {
  return app::classify(g) == app::DatasetKind::ParametricSurface;
}

/// The adaptive mesh of parametric surface \p g (paper §4.3) with ε = \p epsilon0 × the
/// bounding-box diagonal: app::meshSurface, as `splinewave mesh --epsilon-rel ε0` makes it.
inline std::shared_ptr<const mesh::TriMesh> surfaceMesh(const grid::Grid& g, double epsilon0) {
  app::MeshSettings settings = app::meshSettings(app::defaults(app::kReconstruction));
  settings.epsilonRel = epsilon0;
  app::Report report;
  return std::make_shared<const mesh::TriMesh>(app::meshSurface(g, settings, report).mesh);
}

} // namespace splinewave::ui
