// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Constraint polylines in 2-D point insertion (paper §3.3, Fig. 10): cells near a polyline
/// refine to the finest level so every lattice vertex within its width is kept, and the
/// polyline's own (generally off-lattice) vertices are inserted into the triangles containing
/// them with their lossless values.
#include "splinewave/constraint/polyline.hpp"
#include "splinewave/mesh/quadtree.hpp"
#include "splinewave/mesh/quadtree_triangulation.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace splinewave::mesh {

/// True when the closed box [x0, x1] × [y0, y1] comes within \p p.width of polyline \p p (its
/// segments, the closing one if closed, or its single vertex). Rank-2 polylines only.
bool boxNearPolyline(double x0, double y0, double x1, double y1, const constraint::Polyline& p);

/// Splits every leaf of \p tree within a polyline's width down to level \p maxLevel (the finest,
/// tree.levels(), in one-shot mode). Throws InvalidArgument for a polyline that is not rank 2.
/// Returns the number of splits.
std::size_t refineAlongPolylines(Quadtree& tree, const std::vector<constraint::Polyline>& polylines, int maxLevel);

/// Per sample of an N0 × N1 grid: 1 for the corners of every unit cell [x, x + 1] × [y, y + 1]
/// within a polyline's width (boxNearPolyline) — the lattice vertices that refineAlongPolylines
/// keeps at the finest level, for a mesher without a quadtree (greedy insertion). The cell
/// holding a polyline vertex then has all four corners, so inserting the vertex there
/// (insertPolylineVertices) changes no sample's error. Throws InvalidArgument for a polyline that
/// is not rank 2 or not valid, or a grid below 2 × 2.
std::vector<std::uint8_t> latticeNearPolylines(std::size_t n0, std::size_t n1,
                                               const std::vector<constraint::Polyline>& polylines);

/// Inserts the vertices of \p polylines into the lattice triangulation \p triangles of \p tree
/// (from triangulateLeaves): a vertex inside a triangle splits it into 3, one on an edge splits
/// the edge's two triangles into 2 each (orientation and crack-freeness are kept), one on a
/// lattice vertex (within 1e-9) replaces that vertex's value. New vertices get ids
/// N0 · N1 + k and their (x, y, value) is appended to \p extraPoints; value overrides of lattice
/// vertices go to \p overrides (sample index, value). Throws InvalidArgument for a vertex outside
/// [0, N0 − 1] × [0, N1 − 1] (naming the polyline and vertex) or a polyline not of rank 2.
void insertPolylineVertices(const Quadtree& tree, const std::vector<constraint::Polyline>& polylines,
                            std::vector<LatticeTriangle>& triangles, std::vector<std::array<double, 3>>& extraPoints,
                            std::vector<std::pair<std::int32_t, double>>& overrides);

} // namespace splinewave::mesh
