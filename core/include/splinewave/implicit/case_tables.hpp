// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Look-up tables of the surface extractors, derived programmatically at first use (not copied):
/// marching tetrahedra on one tetrahedron (16 cases, paper §5.2, Fig. 16b), marching tetrahedra
/// on the 6 Kuhn tetrahedra of a cube and marching cubes (256 cases each).
///
/// Conventions. A tetrahedron's vertices are 0…3, positively oriented; a cube's corners are
/// c = x + 2y + 4z. Case bit i is set when vertex / corner i is interior (f > τ). Triangles are
/// listed as edge indices and wound so that their normals (right-hand rule) point toward
/// *decreasing* f — out of the interior region.
#include <array>
#include <cstdint>
#include <vector>

namespace splinewave::implicit {

/// The 6 edges of a tetrahedron as vertex pairs: 01, 02, 03, 12, 13, 23.
const std::array<std::array<int, 2>, 6>& tetEdges();

/// Triangles (as tetEdges() indices) of the isosurface piece in one positively oriented
/// tetrahedron, per case: 0 triangles for cases 0 and 15, 1 when one vertex differs, 2 (a
/// quadrilateral) when two do. The winding is valid for any crossing points inside the edges.
struct TetCaseTable {
  std::array<std::vector<std::array<std::uint8_t, 3>>, 16> triangles;
};
const TetCaseTable& tetCaseTable();

/// A cube edge: from corner `from` to corner `to` = from | dir, no coordinate decreasing.
struct CubeEdge {
  std::uint8_t from, to, dir; ///< dir = to ^ from ∈ 1…7 (bit a: moves along axis a)
};
/// The 19 cube edges: the 12 axis edges (ids 0…11), the 6 face diagonals of the Kuhn
/// subdivision (12…17), and the body diagonal 0–7 (18).
const std::array<CubeEdge, 19>& cubeEdges();

/// Triangles per 8-bit cube case, as cubeEdges() indices, flattened: case c owns
/// triangles[offset[c] … offset[c + 1]).
struct CubeCaseTable {
  std::array<std::uint32_t, 257> offset{};
  std::vector<std::array<std::uint8_t, 3>> triangles;
};

/// Marching cubes (Lorensen–Cline) with only the 12 axis edges. Built by walking the cube's
/// faces: each face contributes the segments between its crossed edges, an ambiguous face
/// (diagonal corners interior) always separates its two interior corners — a rule that depends
/// only on the face, so neighbouring cubes agree and the surface has no holes; the segments
/// close into loops, each triangulated as a fan.
const CubeCaseTable& marchingCubesTable();

/// Marching tetrahedra on the cube's 6 Kuhn tetrahedra (mesh::kuhnTetrahedra()), all 19 edges.
const CubeCaseTable& kuhnTetrahedraTable();

} // namespace splinewave::implicit
