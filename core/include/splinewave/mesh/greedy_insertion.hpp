// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Greedy point insertion on a height field's sample lattice with an incrementally maintained
/// Delaunay triangulation (the terrain approximation of Garland & Heckbert, "Fast Polygonal
/// Approximation of Terrains and Height Fields", 1995, the method hmm implements; our own code):
/// start from the two triangles of the grid's rectangle, give every triangle its worst sample
/// (found by rasterising the triangle over the lattice), and repeatedly insert the worst sample
/// of the worst triangle, restoring the Delaunay condition by edge flips and re-rasterising only
/// the triangles that changed. "Worst" is to within 9 %: the queue is a bucket per 1/8 octave of
/// the error, newest first within a bucket (O(1) per step, local memory traffic). Everything
/// lives in flat arrays reserved up front (no allocation per step).
///
/// Guarantee: with a threshold ε, it stops only when every lattice sample is within ε of the
/// triangle that covers it (the rasterisation visits every sample of every triangle, boundary
/// samples included), so the mesh's max vertical error against the values it was built on is
/// ≤ ε, exactly as measured by mesh::verticalError.
///
/// Constraint polylines are honoured through forced vertices (meshTerrainGreedy below).
#include "splinewave/mesh/lattice_values.hpp"
#include "splinewave/mesh/quadtree_insertion.hpp"
#include "splinewave/mesh/quadtree_triangulation.hpp"

#include <cstdint>
#include <vector>

namespace splinewave::mesh {

/// What the greedy insertion did.
struct GreedyInsertionReport {
  std::size_t insertions = 0;        ///< samples inserted (beyond the 4 corners)
  std::size_t flips = 0;             ///< Delaunay edge flips
  std::size_t rasterisedSamples = 0; ///< sample visits while finding worst samples (the work)
  double maxError = 0.0;             ///< max vertical error of the insertion's result over the lattice (before any removal)
  std::size_t removedVertices = 0;   ///< vertices taken out by the removal (removeVertices)
};

/// The triangulation: triangles over linear sample indices (x + N0 · y), counter-clockwise in
/// (x, y), LatticeTriangle::cell = −1; they cover [0, N0 − 1] × [0, N1 − 1] without overlap.
struct GreedyTriangulation {
  std::vector<LatticeTriangle> triangles;
  std::vector<std::int32_t> twins; ///< per half-edge 3t + k (v[k] → v[k + 1]): its opposite, −1 on the border
  std::int32_t seamColumn = -1;    ///< a tile column border no triangle crosses, −1: one tile column
  GreedyInsertionReport report;
};

/// Greedy insertion on \p heights (1 component, N0, N1 ≥ 2). Stops when the worst sample is
/// within \p epsilon (data units, ≥ 0), or — with \p maxTriangles > 0 — before the triangle count
/// would exceed it (then the error bound is whatever was reached, report.maxError). Deterministic:
/// the same input gives the same triangles in the same order. Throws InvalidArgument for a
/// negative ε, a budget of 1, the wrong component count, a grid below 2 × 2, more than 2^31
/// samples or a side above 2^20.
///
/// With a threshold the grid is cut into tiles of about 96 × 96
/// samples (one tile below ~144 samples a side) meshed independently — on \p threads threads, 0: one per idle core — that share
/// their sides' vertices (a 1-D greedy approximation of each shared side within ε), so the
/// result is crack-free, the same for any thread count, Delaunay within each tile, and its time
/// grows linearly with the samples (each tile's working set stays in cache). GreedyTriangulation::
/// seamColumn names a tile column border that no triangle crosses (for removeLatticeVertices).
///
/// With \p removeVertices (a threshold only, no budget), each tile starts from a grid of seed
/// vertices every 16 samples, inserted without rasterising the triangles in between (the first
/// levels' large triangles: ~6 % of the work on the DEM at 10–20 m), and guaranteed vertex
/// removal follows (lattice_vertex_removal.hpp), which also takes out the seeds the result does
/// not need (on the DEM the counts stay within ±0.5 % of unseeded ones): each tile's own vertices right after the tile is meshed, on the
/// same worker while its values are in cache (removeLatticeVerticesInWindow), then the shared
/// sides' vertices (removeLatticeVerticesOnLines); every sample stays within ε, the result is
/// the same for any thread count, report.removedVertices counts them and seamColumn is −1.
///
/// \p forced (optional, N0 · N1 entries): samples that are vertices from the start — inserted
/// before the greedy order (on shared tile sides as part of the seams) and never removed; e.g. the
/// lattice around constraint polylines (latticeNearPolylines). Throws InvalidArgument for a
/// \p forced of the wrong size.
GreedyTriangulation greedyInsertion(const LatticeValues& heights, double epsilon, std::size_t maxTriangles = 0,
                                    unsigned threads = 0, bool removeVertices = false,
                                    const std::vector<std::uint8_t>* forced = nullptr);

/// One-shot terrain mesh by greedy insertion with \p settings' target (Absolute, RelativeToRange
/// over the valid samples of \p noDataMask, or TriangleBudget); settings.simplify (threshold
/// targets) removes vertices in the tiles (greedyInsertion's removeVertices),
/// report.removedVertices. settings.constraints (rank-2 polylines) are honoured as meshTerrain
/// honours them: every lattice vertex at the corners of a cell within a polyline's width is a
/// vertex from the start and stays (latticeNearPolylines), and the polylines' own vertices are
/// inserted with their lossless values into the cells holding them (insertPolylineVertices, extra
/// vertices with vertexSample −1) — which changes no sample's error, so every sample stays within
/// ε. (Like the quadtree's, the polyline's segments are not forced to be mesh edges.) Without
/// constraints the TerrainMesh's tree is empty, with them a single root cell; vertexSample /
/// vertexNoData are filled as meshTerrain does. Throws InvalidArgument for a polyline that is
/// not rank 2 or has a vertex outside the grid.
TerrainMesh meshTerrainGreedy(const LatticeValues& heights, const InsertionSettings& settings,
                              const std::vector<std::uint8_t>& noDataMask = {});

} // namespace splinewave::mesh
