// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A view of a plain indexed triangle set at one data value — what a fast surface extractor
/// produces (implicit::IndexedSurface) — so exporters can write millions of triangles without
/// building an OpenMesh TriMesh first. Sample-index coordinates, like every mesh here.
#include <array>
#include <cstdint>
#include <span>

namespace splinewave::mesh {

struct TriangleSet {
  std::span<const std::array<double, 3>> points;
  std::span<const std::array<std::uint32_t, 3>> triangles; ///< indices into points
  double value = 0.0;                                       ///< e.g. the isovalue τ
};

} // namespace splinewave::mesh
