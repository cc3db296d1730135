// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A final greedy vertex-removal pass after 2-D point insertion that keeps the error guarantee:
/// interior vertices are removed by halfedge collapse onto a neighbour, cheapest first (priority
/// queue on the resulting max error), and a collapse is taken only if every new triangle stays
/// counter-clockwise in (x, y) and every sample inside the new triangles is within ε of them. So
/// the mesh stays crack-free and oriented, its boundary stays the grid border (border vertices
/// are never removed), and its max vertical error against every sample stays ≤ ε. Vertices within
/// a constraint polyline's width and the polyline's own vertices are never removed.
#include "splinewave/constraint/polyline.hpp"
#include "splinewave/mesh/quadtree_insertion.hpp"

#include <span>

namespace splinewave::mesh {

/// Simplifies \p terrain.mesh (points (x, y, f)) against \p samples (N0 · N1, the values the
/// mesh was built on) with threshold \p epsilon; updates vertexSample and vertexNoData (the tree
/// is left as the insertion built it). Returns the number of vertices removed. Throws
/// InvalidArgument for ε < 0 or a sample count that does not match.
std::size_t removeVerticesWithinError(TerrainMesh& terrain, std::span<const double> samples, std::size_t n0,
                                      std::size_t n1, double epsilon,
                                      const std::vector<constraint::Polyline>& constraints = {});

} // namespace splinewave::mesh
