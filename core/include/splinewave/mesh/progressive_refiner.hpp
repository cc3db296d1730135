// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Channel-wise progressive point insertion (paper §4.2, eq. 9, Figs. 14 and 18). Channels map to
/// steps as in channel_layout.hpp: after channels 0 … s have arrived (the coarsest scaling channel
/// and the detail channels of levels 0 … s − 1), StreamDecoder::field(s + 1) is the level-s
/// function and step s works on its vertex lattice, every 2^(M − s)-th sample (plus the grid's
/// last row and column, where cells are clipped). Step 0 starts from the coarsest lattice (roots of
/// 2^M intervals); each step refines the lattice by 2 and cells may split one level deeper, with
/// ε(s) = ε0 · e^(M − s) (s = M, all channels: ε0). The tree grows and never shrinks.
///
/// Which vertices are checked: a leaf's split candidates (edge midpoints and centre of the next
/// level) against the bilinear interpolant of its corners, on the current function. Besides the
/// leaves of the previous level (whose candidates are the step's new lattice vertices) we re-test
/// coarser leaves too, because each channel changes the values at their candidates; otherwise a
/// cell rejected under the large early threshold could never refine. At the final step the
/// error-guarantee repair of quadtree_insertion.hpp runs (optional): the mesh is then within ε0
/// of the decoded function at every sample.
#include "splinewave/mesh/quadtree_insertion.hpp"
#include "splinewave/wavelet/bspline_field.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <span>

namespace splinewave::mesh {

struct ProgressiveSettings {
  ErrorTarget target = ErrorTarget::Absolute;
  double epsilon0 = 1.0;         ///< ε0: data units, or a fraction of the value range
  double valueRange = 0.0;       ///< RelativeToRange: the range ε0 is a fraction of (e.g. the stream header's
                                 ///< max − min); 0: the range of the current lattice values
  std::size_t maxTriangles = 0;  ///< TriangleBudget: the budget of every step
  SplitTest splitTest = SplitTest::NextLevelVertices; ///< AllSamples tests every current lattice vertex
  bool guaranteeAtFinalStep = true;
  std::vector<constraint::Polyline> constraints; ///< rank 2; forced at every step up to its level
  std::vector<std::uint8_t> noDataMask;          ///< empty or N0 · N1 (StreamDecoder::noDataMask())
};

class ProgressiveRefiner {
public:
  /// For an \p n0 × \p n1 grid decomposed with M = \p levels; \p components 1 (height field) or
  /// 3 (parametric surface, fields x, y, z, labels combined by OR, mesh mapped to 3-D). Throws
  /// InvalidArgument for bad dims, levels, components or settings.
  ProgressiveRefiner(std::size_t n0, std::size_t n1, int levels, ProgressiveSettings settings,
                     std::size_t components = 1);
  /// For the rank-2 transform \p plan (StreamDecoder::plan()).
  ProgressiveRefiner(const wavelet::TransformPlan& plan, ProgressiveSettings settings);

  /// Refines with the level-\p step function \p field (StreamDecoder::field(step + 1)) and returns
  /// the new mesh. \p step ∈ [0, M] and not below the previous step (steps may be skipped).
  const TerrainMesh& refine(const wavelet::BSplineField& field, int step);
  /// The same for several component fields (components() of them).
  const TerrainMesh& refine(std::span<const wavelet::BSplineField> fields, int step);
  /// The refinement alone: updates the tree and returns the crack-free lattice triangulation of
  /// its leaves (vertex ids = linear sample indices, see quadtree_triangulation.hpp) — a flat
  /// index buffer a viewer can upload directly; mesh() then builds the OpenMesh TriMesh lazily.
  const std::vector<LatticeTriangle>& refineLattice(std::span<const wavelet::BSplineField> fields, int step);
  const std::vector<LatticeTriangle>& refineLattice(const wavelet::BSplineField& field, int step);

  /// ε(s) of eq. 9 in data units for the current values (needs the range for RelativeToRange).
  double threshold(int step) const;
  /// M.
  int levels() const { return m_levels; }
  std::size_t components() const { return m_values.components; }
  /// The last step refined (−1 before the first).
  int step() const { return m_step; }
  const Quadtree& tree() const { return m_tree; }
  /// The mesh of the last step (built on first use after refineLattice()).
  const TerrainMesh& mesh();
  /// The lattice triangles of the last step.
  const std::vector<LatticeTriangle>& triangles() const { return m_triangles; }
  /// The lattice values of the last step (only its lattice is meaningful).
  const LatticeValues& values() const { return m_values; }

private:
  int m_levels;
  ProgressiveSettings m_settings;
  Quadtree m_tree;
  LatticeValues m_values;
  std::vector<LatticeTriangle> m_triangles;
  TerrainMesh m_mesh;
  bool m_meshValid = false;
  int m_step = -1;
};

} // namespace splinewave::mesh
