// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Refinement of a tetrahedral mesh where the level set f = τ of the B-spline crosses it (paper
/// §5.2, issue 14): the linear cut of a coarse tetrahedron is a chord far from the curved level
/// set, so the tetrahedra the level set crosses are bisected until their cut follows the
/// B-spline within a tolerance given in sample spacings. Values at new points are the
/// B-spline's, so the refined mesh describes the same function.
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <cstddef>

namespace splinewave::implicit {

/// Default distance (in sample spacings) by which the cut surface may leave the level set.
inline constexpr double kDefaultSurfaceTolerance = 0.01;

struct LevelSetRefinementReport {
  std::size_t rounds = 0;         ///< marking rounds until no cut tetrahedron failed
  std::size_t bisectedEdges = 0;  ///< edges split (each one new point)
  std::size_t cutTetrahedra = 0;  ///< tetrahedra of the result that f = τ crosses
  /// Cut tetrahedra left failing at the shortest edge kMinimumEdge (those below the tolerance
  /// pass by their size) and the largest deviation estimate among them (sample spacings).
  std::size_t unresolvedTetrahedra = 0;
  double unresolvedDeviation = 0.0;
  /// True when the tetrahedron budget (kBudgetFactor × the input's + kBudgetExtra) stopped the
  /// refinement: the cut tetrahedra still failing then are counted unresolved too.
  bool budgetReached = false;
};

/// The refinement's tetrahedron budget: kBudgetFactor × the input's count + kBudgetExtra. Where
/// the B-spline hovers at τ over a region (plateaus of integer data at τ, ∇f → 0) the level set
/// has structure down to any scale; the budget keeps time and memory bounded there.
inline constexpr std::size_t kBudgetFactor = 3, kBudgetExtra = std::size_t(1) << 20;

/// Tetrahedra are not bisected below this longest edge (sample spacings): the level set of a
/// cubic B-spline bends on a scale of samples, and near its critical points (∇f → 0, where a
/// first-order estimate fails) refinement would otherwise go on down to the tolerance.
inline constexpr double kMinimumEdge = 1.0 / 16.0;

/// Conforming edge bisection of \p mesh (positively oriented, values = f at the points) along
/// f = τ of \p field (rank 3, sample-index coordinates). A tetrahedron is *cut* when its vertices
/// lie on both sides (f > τ interior, as in edge_crossing.hpp); its cut polygon joins the
/// B-spline crossings of its cut edges. A cut tetrahedron fails when, at the midpoints of the
/// polygon's vertex pairs or at its centroid, the first-order distance |f − τ| / |∇f| to the
/// level set exceeds \p tolerance (the estimate is capped by the distance to the nearest
/// crossing, which lies on the level set), or when the midpoint of one of its uncut edges lies
/// on the other side (the edge crosses twice). Each round bisects the longest edge of every
/// failing tetrahedron whose longest edge is longer than max(\p tolerance, kMinimumEdge) (below
/// the tolerance the polygon is within it of the crossings it joins; between the two the
/// tetrahedron is reported unresolved), in every tetrahedron that contains the edge — so the
/// result conforms wherever \p mesh did, and every tetrahedron stays positively oriented.
/// The new points get the B-spline's values. Rounds stop marking once the mesh has reached the
/// budget (kBudgetFactor); the rest is reported unresolved. \p tolerance ≤ 0 returns \p mesh
/// unchanged.
/// Throws InvalidArgument for a field of rank ≠ 3, values.size() ≠ points.size() or a
/// tolerance that is not finite.
mesh::TetMesh refineAlongLevelSet(const mesh::TetMesh& mesh, const wavelet::BSplineField& field, double tau,
                                  double tolerance = kDefaultSurfaceTolerance,
                                  LevelSetRefinementReport* report = nullptr);

} // namespace splinewave::implicit
