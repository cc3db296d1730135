// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Adaptive 2-D point insertion on a height field (paper §4.2, Fig. 13) in one shot on the
/// complete function (the finest lattice = all samples), with a threshold in data units, as a
/// fraction of the value range, or a triangle budget; constraint polylines (§3.3); and the
/// error guarantee: with a threshold, the triangle mesh's vertical error against every sample
/// is ≤ ε (a repair pass splits the leaf of every triangle that violates it, until none does).
///
/// No-data: the insertion runs on the filled values (grid::fillNoData, as the transform uses
/// them), so no-data regions are meshed like data; TerrainMesh::vertexNoData flags the vertices
/// on no-data samples and noDataFaces() the triangles whose three vertices are all no-data, so
/// an exporter can drop them.
#include "splinewave/constraint/polyline.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/mesh/lattice_values.hpp"
#include "splinewave/mesh/quadtree.hpp"
#include "splinewave/mesh/quadtree_triangulation.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <cstdint>
#include <vector>

namespace splinewave::mesh {

/// What stops the refinement.
enum class ErrorTarget {
  Absolute,        ///< ε in data units (metres for a DEM)
  RelativeToRange, ///< ε = epsilon · (max − min) of the valid samples
  TriangleBudget   ///< refine worst cells first until maxTriangles would be exceeded
};

/// When a cell splits.
enum class SplitTest {
  NextLevelVertices, ///< the paper's test: midpoints + centre vs the bilinear interpolant of the corners
  AllSamples         ///< every sample of the cell vs the better of its two triangulations
};

struct InsertionSettings {
  ErrorTarget target = ErrorTarget::Absolute;
  double epsilon = 1.0;           ///< Absolute / RelativeToRange, ≥ 0
  std::size_t maxTriangles = 0;   ///< TriangleBudget, ≥ 2
  SplitTest splitTest = SplitTest::AllSamples;
  bool guarantee = true;          ///< repair until the max error ≤ ε (threshold targets only)
  int levels = -1;                ///< roots of 2^levels intervals; −1: one root covering the grid
  std::vector<constraint::Polyline> constraints; ///< rank 2, sample-index coordinates
  /// Threshold targets: after insertion, remove vertices greedily while the max error stays ≤ ε
  /// (guaranteed_simplification.hpp). Fewer triangles, more time; the tree stays as inserted.
  bool simplify = false;
};

/// What the refinement did.
struct InsertionReport {
  std::size_t splits = 0;        ///< by the split test (or the budget queue)
  std::size_t forcedSplits = 0;  ///< along constraint polylines
  std::size_t repairSplits = 0;  ///< by the guarantee
  std::size_t repairPasses = 0;  ///< triangulate-and-check rounds of the guarantee (≥ 1 when on)
  std::size_t removedVertices = 0; ///< by the simplification pass
};

/// Refines \p tree on \p values (same N0 × N1) with per-component thresholds \p epsilon (size
/// values.components; a component splits a cell when its deviation exceeds its ε, components
/// are combined by OR). Cells split down to level \p maxLevel; only samples on the lattice of
/// \p stride (2^(M − s) at progression step s, 1 for all samples) are looked at. With
/// \p guarantee, repairs until every lattice triangle is within ε on every available sample: the
/// leaf of each violating triangle splits and its children split further by the all-sample
/// test, and the leaves are triangulated again, until no triangle violates ε. \p triangles
/// (optional) receives the final triangulateLeaves(tree, &values, stride) when \p guarantee is on.
void refineToThreshold(Quadtree& tree, const LatticeValues& values, const std::vector<double>& epsilon, SplitTest test,
                       bool guarantee, int maxLevel, std::int32_t stride, InsertionReport* report = nullptr,
                       std::vector<LatticeTriangle>* triangles = nullptr);

/// Refines \p tree worst cell first (priority queue on the split test's error, data units, max
/// over components) while the triangle count stays ≤ \p maxTriangles.
void refineToBudget(Quadtree& tree, const LatticeValues& values, std::size_t maxTriangles, SplitTest test, int maxLevel,
                    std::int32_t stride, InsertionReport* report = nullptr);

/// A terrain mesh and what went into it.
struct TerrainMesh {
  TriMesh mesh;                          ///< points (i, j, f), value property f, CCW seen from +z
  std::vector<std::uint8_t> vertexNoData;///< per vertex index: 1 on a no-data sample
  std::vector<std::int32_t> vertexSample;///< per vertex index: linear sample index, or −1 for a constraint vertex
  Quadtree tree;                         ///< the final cell tree (its kept() are the labels)
  double epsilon = 0.0;                  ///< threshold used, data units (0 for a budget)
  InsertionReport report;
};

/// Triangulates the leaves of \p tree → TerrainMesh (constraint vertices inserted, no-data flags
/// from \p noDataMask, empty or N0 · N1). \p embedding Components3 (a parametric surface) takes
/// no constraints. \p triangles: triangulateLeaves(tree, &values, stride) if already at hand.
/// Used by meshTerrain and the progressive refiner.
TerrainMesh buildTerrainMesh(Quadtree tree, const LatticeValues& values, std::int32_t stride,
                             const std::vector<constraint::Polyline>& constraints,
                             const std::vector<std::uint8_t>& noDataMask,
                             LatticeEmbedding embedding = LatticeEmbedding::HeightField,
                             const std::vector<LatticeTriangle>* triangles = nullptr);

/// One-shot insertion on the samples of a 2-D grid (dims {N0, N1}, both ≥ 2; no-data filled
/// first). Throws InvalidArgument for another rank, a negative ε, a budget below 2, levels
/// outside −1 … 30, or a bad constraint.
TerrainMesh meshTerrain(const grid::Grid& grid, const InsertionSettings& settings);

/// One-shot insertion on a complete function (e.g. StreamDecoder::field(all channels) or
/// wavelet::GridFunction::finest()): evaluated at every sample of the \p n0 × \p n1 grid.
TerrainMesh meshTerrain(const wavelet::BSplineField& field, std::size_t n0, std::size_t n1,
                        const InsertionSettings& settings, const std::vector<std::uint8_t>& noDataMask = {});

/// The threshold of \p settings (Absolute or RelativeToRange) in data units: ε, or ε · (max − min)
/// of component 0 of \p heights over the samples not flagged in \p noDataMask (empty: all).
/// Throws InvalidArgument for a negative or NaN ε.
double thresholdInDataUnits(const LatticeValues& heights, const InsertionSettings& settings,
                            const std::vector<std::uint8_t>& noDataMask = {});

/// One-shot insertion on lattice values (1 component). The core of both overloads above.
TerrainMesh meshTerrain(const LatticeValues& heights, const InsertionSettings& settings,
                        const std::vector<std::uint8_t>& noDataMask = {});

/// Per face of \p mesh: 1 when all three vertices are flagged in \p vertexNoData.
std::vector<std::uint8_t> noDataFaces(const TriMesh& mesh, const std::vector<std::uint8_t>& vertexNoData);

/// The values of \p field on the lattice of \p stride (multiples of stride and the last row and
/// column) of an n0 × n1 grid, written into \p out (resized to n0 · n1; other entries 0).
void evaluateOnLattice(const wavelet::BSplineField& field, std::size_t n0, std::size_t n1, std::int32_t stride,
                       LatticeValues& out, std::size_t component = 0, std::size_t components = 1);

/// Default M for one-shot insertion: the smallest M with 2^M ≥ max(N0, N1) − 1 (one root).
int oneRootLevels(std::size_t n0, std::size_t n1);

} // namespace splinewave::mesh
