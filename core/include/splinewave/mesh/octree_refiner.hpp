// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Octree point insertion on a 3-D field (paper §4.2, eq. 9): a cell's new lattice vertices
/// (edge midpoints, face centres, centre) are compared with the trilinear interpolant of its 8
/// corners and the cell splits into 8 when one differs by more than ε.
///
/// Progressive use (one call per arriving channel; channel c carries level c − 1, see
/// wavelet/channel_layout.hpp — channel 0 the coarse scaling coefficients, channel j + 1 the
/// 2³ − 1 = 7 detail sub-bands of level j):
/// \code
///   OctreeRefiner r(plan.sampleDims, plan.layout.levels, settings);
///   for (std::size_t c = 1; c <= decoder.channelsDecoded(); ++c) r.addLevel(decoder.field(c));
/// \endcode
/// Step s = 0 starts from the level-0 vertex lattice (spacing 2^M); step s ≥ 1 refines the
/// lattice by 2 and checks only the vertices new at step s (a coordinate an odd multiple of
/// 2^(M−s)) inside every leaf coarser than that lattice, against ε(s) = ε0 · e^(M−s) (eq. 9,
/// s = M the final step). A leaf that fails splits and its children are checked again in the
/// same step. The tree grows and never shrinks. The lattice of step s is every 2^(M−s)-th
/// sample plus the last sample of each axis (border cells are clipped there, octree.hpp); the
/// corners of border cells that had to be split finer than that are evaluated point by point.
///
/// One-shot use: refineOneShot() on the complete function, or refineToBudget() for a
/// tetrahedron budget (worst cells first). Coordinates are sample-index coordinates; every
/// kept vertex is a sample (x, y, z) with 0 ≤ x < N_0 etc.
#include "splinewave/constraint/polyline.hpp"
#include "splinewave/mesh/octree.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace splinewave::mesh {

struct OctreeRefineSettings {
  /// ε0 in data units, or (relativeEpsilon) as a fraction of the value range.
  double epsilon = 0.0;
  bool relativeEpsilon = false;
  /// The value range for a relative ε (e.g. StreamHeader valueMax − valueMin); NaN: the range
  /// of the field on the lattice of the first step that is refined (one-shot: all samples).
  double valueRange = std::numeric_limits<double>::quiet_NaN();
  /// Progressive only: scale ε by e^(M−s) (eq. 9). Off: ε0 at every step.
  bool exponentialThreshold = true;
  /// Rank-3 constraint polylines (sample-index coordinates, width in samples): every lattice
  /// vertex within width of the path is kept (at each step, the lattice of that step).
  std::vector<constraint::Polyline> constraints;
  /// One-shot PiecewiseLinear only: an isovalue τ whose level set the mesh must see at every
  /// sample — leaves are also split until the octree split puts no sample strictly on the other
  /// side of τ than the field does (interior volumes and isosurfaces, paper §5.2). NaN: off.
  double isovalue = std::numeric_limits<double>::quiet_NaN();
};

/// What one-shot insertion compares with the trilinear interpolant of a cell.
enum class OneShotCheck {
  Midpoints,  ///< the paper: the cell's 19 new vertices (edge midpoints, face centres, centre)
  AllSamples, ///< every sample in the cell: the trilinear error of every leaf is ≤ ε
  /// AllSamples, then the tree is balanced and leaves are split until the conforming octree
  /// split (octree_tet_split.hpp) of the tree is within ε of every sample: the guarantee for
  /// the mesh octreeTetSplit() returns (already balanced, so it adds no vertex).
  PiecewiseLinear
};

/// Counts of one step.
struct OctreeStepReport {
  int level = 0;               ///< s
  double epsilon = 0.0;        ///< ε(s) in data units
  std::size_t splits = 0;      ///< cells split in this step (threshold + constraints)
  std::size_t leaves = 0, keptVertices = 0;
  double evaluateMs = 0.0, refineMs = 0.0;
};

class OctreeRefiner {
public:
  /// A refiner for a grid of \p dims samples (3 axes, each ≥ 2) and \p levels = M (the
  /// transform's levels: root cells of 2^M samples). Throws InvalidArgument for a rank other
  /// than 3, bad dims or levels, ε < 0 or not finite, or a constraint of rank ≠ 3.
  OctreeRefiner(const std::vector<std::size_t>& dims, int levels, OctreeRefineSettings settings = {});

  /// Progressive step s = step() + 1 with \p field = the function of channels 0 … s (level s;
  /// field.rank() must be 3). Throws InvalidArgument after step M or after a one-shot call.
  OctreeStepReport addLevel(const wavelet::BSplineField& field);

  /// One-shot insertion on the complete \p field from the level-0 cells down to size 1 with
  /// ε0 (no eq. 9 scaling). Only on a fresh refiner (else InvalidArgument).
  OctreeStepReport refineOneShot(const wavelet::BSplineField& field, OneShotCheck check = OneShotCheck::AllSamples);

  /// One-shot with a budget: splits the cell of largest trilinear error (over all its samples)
  /// first, until the conforming octree split (octree_tet_split.hpp) would exceed
  /// \p maxTetrahedra; the result has at most that many (unless the level-0 cells with their
  /// constraints already need more): the longest prefix of the greedy split order that fits.
  /// A split next to a border lying only 1–3 samples past a cell boundary forces a layer of
  /// small cells along that border (and balancing spreads it), so the count can jump past the
  /// budget at once and less of it is used. ε is ignored. Only on a fresh refiner. The budget
  /// counts the octree split's tetrahedra; TetGen's Delaunay of the same kept vertices has
  /// about 0.8× as many on the MRI.
  OctreeStepReport refineToBudget(const wavelet::BSplineField& field, std::size_t maxTetrahedra);

  const Octree& tree() const { return m_tree; }
  /// Steps done: −1 before the first, M after the last (and after one-shot).
  int step() const { return m_step; }
  int levels() const { return m_tree.levels(); }
  const std::array<std::size_t, 3>& dims() const { return m_tree.dims(); }
  /// ε(s) in data units (ε0 · e^(M−s) when progressive and exponential, else ε0).
  double epsilon(int s) const;
  const OctreeRefineSettings& settings() const { return m_settings; }

  /// The current field's value at sample (x, y, z): from the last lattice evaluation, else
  /// evaluated (requires step() ≥ 0).
  double value(std::uint32_t x, std::uint32_t y, std::uint32_t z) const;
  /// The current field (of the last step).
  const wavelet::BSplineField& field() const { return m_field; }

private:
  void evaluateLattice(const wavelet::BSplineField& field, std::uint32_t spacing, OctreeStepReport& report);
  /// Max |f − trilinear| over the points of leaf \p node on the lattice of \p spacing
  /// (corners skipped; onlyOdd: points with a coordinate an odd multiple of spacing), stopping
  /// early once above \p stopAbove.
  double cellError(const OctreeNode& node, std::uint32_t spacing, bool onlyOdd, double stopAbove) const;
  std::size_t applyConstraints(std::uint32_t spacing);
  OctreeStepReport beginOneShot(const wavelet::BSplineField& field, const char* caller);
  void finishStep(OctreeStepReport& report, int step, double refineMs);
  void resolveRange();

  OctreeRefineSettings m_settings;
  Octree m_tree;
  int m_step = -1;
  bool m_oneShot = false;
  double m_range = std::numeric_limits<double>::quiet_NaN();
  double m_latticeMin = 0, m_latticeMax = 0;
  std::vector<double> m_values; ///< per sample, NaN where not evaluated in the last step
  wavelet::BSplineField m_field;
};

} // namespace splinewave::mesh
