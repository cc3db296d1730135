// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Interior and exterior volumes of a tetrahedral mesh cut along the isosurface f = τ (paper
/// §5.2, Fig. 16b, Table 3).
#include "splinewave/implicit/level_set_refinement.hpp"
#include "splinewave/implicit/method.hpp"
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace splinewave::implicit {

/// The 10 local vertices of one cut tetrahedron in the numbering of Table 3: v0…v3 the
/// tetrahedron's vertices, v4…v9 the crossings on edges v2v3, v0v2, v1v2, v0v3, v1v3, v0v1.
inline constexpr std::array<std::array<int, 2>, 6> kTable3Edges = {{{2, 3}, {0, 2}, {1, 2}, {0, 3}, {1, 3}, {0, 1}}};

/// Both sides of one tetrahedron, as quadruples of local vertex numbers 0…9 (see kTable3Edges).
struct TetPieces {
  std::vector<std::array<int, 4>> interior, exterior;
};

/// Table 3 for one tetrahedron: \p interiorBits (bit i: v_i interior), \p points the 10 local
/// vertices (the crossings of uncrossed edges are ignored), \p keys a global key per local
/// vertex. The 5 base cases and their complements: no crossing → the whole tetrahedron to its
/// side; one vertex alone → 1 tetrahedron on its side and a prism (3 tetrahedra) on the other;
/// two and two → a prism (3 tetrahedra) on each side. Prisms are split through the minimum-key
/// vertex of each of their quadrilateral faces, so that tetrahedra sharing a face split it alike
/// (the cut meshes conform); Table 3's own fixed diagonals do not guarantee that, so the piece
/// lists match Table 3 in case structure and counts but not always in diagonals. Every piece is
/// returned positively oriented; pieces of zero volume (a crossing at a vertex) are dropped.
TetPieces splitTetrahedron(unsigned interiorBits, const std::array<std::array<double, 3>, 10>& points,
                           const std::array<std::uint64_t, 10>& keys);

/// Both sides of a tetrahedral mesh.
struct Volumes {
  mesh::TetMesh interior; ///< f > τ
  mesh::TetMesh exterior; ///< f ≤ τ
  /// The volumes of the two sides of the function's level set: for Method::BSpline with a
  /// tolerance > 0 the pieces' volumes corrected, per cut triangle, by the volume between it and
  /// the B-spline's level set (levelSetHeightIntegral); otherwise the pieces' volumes (for
  /// Method::Linear exactly the sides of the linear interpolant). They sum to the mesh's volume.
  double interiorVolume = 0.0, exteriorVolume = 0.0;
  double tolerance = 0.0;                ///< the surface tolerance used (sample spacings; 0: none)
  LevelSetRefinementReport refinement;   ///< what refineAlongLevelSet did
};

/// Cuts every tetrahedron of \p mesh (positively oriented) along f = τ with splitTetrahedron,
/// crossings as in marchingTetrahedra (\p method, \p field rank 3 for BSpline). For BSpline with
/// \p tolerance > 0 (sample spacings) the mesh is first refined with refineAlongLevelSet, so the
/// cut follows the B-spline's level set within the tolerance, and the reported volumes are
/// corrected to the level set itself (see Volumes). Original points keep their values, crossing
/// points get value τ; each side lists only the points it uses. The two sides' meshes sum to
/// mesh::totalVolume(mesh) and both are conforming. Throws InvalidArgument for BSpline without a
/// rank-3 field or a tolerance that is not finite.
Volumes splitVolume(const mesh::TetMesh& mesh, const wavelet::BSplineField* field, double tau,
                    Method method = Method::BSpline, double tolerance = kDefaultSurfaceTolerance);

} // namespace splinewave::implicit
