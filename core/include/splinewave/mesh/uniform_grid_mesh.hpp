// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Full-lattice meshes of a uniform grid: every sample is a vertex. The "uniform grid" baseline
/// of the adaptive meshes (paper §4.2) and the input of the implicit reconstructions (§5) at full
/// resolution. Coordinates are sample-index coordinates (see tri_mesh.hpp, tet_mesh.hpp).
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/mesh/tri_mesh.hpp"

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace splinewave::mesh {

/// Triangulates a 2-D grid of dims {nx, ny} (x fastest, nx, ny ≥ 2): vertex (i, j) at point
/// (i, j, f_ij) with value property f_ij; each cell [i, i+1] × [j, j+1] is split along the
/// diagonal (i, j)–(i+1, j+1) into 2 triangles, counter-clockwise seen from +z. Result:
/// nx·ny vertices, 2 (nx − 1)(ny − 1) triangles, boundary = grid border.
/// Throws InvalidArgument if dims is not 2-D with both extents ≥ 2 or values has the wrong size.
TriMesh uniformGridTriMesh(const std::vector<std::size_t>& dims, std::span<const double> values);

/// The 6 Kuhn (Freudenthal) tetrahedra of the unit cube as corner indices c = x + 2y + 4z, each
/// a monotone path 0 → e_a → e_a + e_b → 7, ordered so that every one is positively oriented.
/// All their edges run from a corner to a corner with no smaller coordinate.
const std::array<std::array<int, 4>, 6>& kuhnTetrahedra();

/// Tetrahedralizes a 3-D grid of dims {nx, ny, nz} (x fastest, all ≥ 2): point (i, j, k) with its
/// value, 6 Kuhn tetrahedra per cell (kuhnTetrahedra()), positively oriented and conforming (the
/// same face diagonals in neighbouring cells). Result: nx·ny·nz points, 6 (nx−1)(ny−1)(nz−1)
/// tetrahedra of volume 1/6 each. Throws InvalidArgument for wrong dims or values size, or
/// more than 2^32 points.
TetMesh uniformGridTetMesh(const std::vector<std::size_t>& dims, std::span<const double> values);

} // namespace splinewave::mesh
