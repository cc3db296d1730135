// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Chaining the directed segments of marching triangles (one per crossed triangle, between two
/// edge crossings) into maximal polylines (paper §5.1): shared by the isolines of a triangle mesh
/// and of a full lattice.
#include "splinewave/mesh/tri_mesh.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace splinewave::implicit {

/// A directed segment between two crossings (indices into the crossing points); the interior
/// (f > τ) lies on its left seen from +z.
struct IsolineSegment {
  std::int32_t from, to;
};

/// Appends to \p out the polylines of \p segments over \p points at isovalue \p tau: open
/// polylines first, starting where no segment comes in (the boundary), in the order of their
/// first point; then the closed ones (last point not repeated), in the order of their first
/// segment. Each crossing has at most one outgoing and one incoming segment on a consistently
/// oriented manifold mesh; anything else is still walked without loss.
void chainSegments(std::span<const IsolineSegment> segments, std::span<const std::array<double, 3>> points, double tau,
                   std::vector<mesh::Polyline3>& out);
/// The same over crossings given as (x, y): the polylines' points are (x, y, \p tau).
void chainSegments(std::span<const IsolineSegment> segments, std::span<const std::array<double, 2>> points, double tau,
                   std::vector<mesh::Polyline3>& out);

} // namespace splinewave::implicit
