// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Crack-free triangulation of the quadtree leaves (paper §4.2 "the leaves of the tree represent
/// the remaining cells and can be triangulated"). Each leaf becomes the convex polygon of its
/// corners plus every kept vertex lying on its sides (the corners of finer neighbours — the
/// would-be T-junctions); that polygon is triangulated without new vertices: a leaf without such
/// vertices by the better of its two diagonals, otherwise by clipping ears at its true corners
/// (shortest chord first, never leaving a degenerate remainder). So every interior edge is
/// shared by exactly two triangles, there are no T-junctions, the boundary is the grid border,
/// all triangles are counter-clockwise seen from +z in (i, j), and a leaf with k extra boundary
/// vertices gives k + 2 triangles (total 2V − B − 2).
#include "splinewave/mesh/lattice_values.hpp"
#include "splinewave/mesh/quadtree.hpp"
#include "splinewave/mesh/tri_mesh.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace splinewave::mesh {

/// A triangle of the lattice: vertices as linear sample indices x + N0 · y, counter-clockwise
/// in (x, y); \p cell is the leaf it belongs to.
struct LatticeTriangle {
  std::int32_t v[3];
  std::int32_t cell;
};

/// Triangulates the leaves of \p tree. \p values (optional, same N0 × N1) chooses the diagonal
/// of plain leaves: the one with the smaller max deviation over the available samples inside
/// the leaf (multiples of \p stride, see LatticeValues), or, with no sample inside, the one
/// whose end values differ least; without values the diagonal (x0, y0)–(x1, y1) is used.
std::vector<LatticeTriangle> triangulateLeaves(const Quadtree& tree, const LatticeValues* values = nullptr,
                                               std::int32_t stride = 1);

/// triangulateLeaves, appended to \p out (whose capacity is reused).
void triangulateLeaves(const Quadtree& tree, const LatticeValues* values, std::int32_t stride,
                       std::vector<LatticeTriangle>& out);

/// The triangles of one leaf \p c (as triangulateLeaves makes them), appended to \p out.
void triangulateLeaf(const Quadtree& tree, std::int32_t c, const LatticeValues* values, std::int32_t stride,
                     std::vector<LatticeTriangle>& out);

/// How lattice vertices map to mesh points.
enum class LatticeEmbedding {
  HeightField, ///< point (x, y, f) with f = component 0; value property f
  Components3  ///< point (c0, c1, c2) — a parametric surface mapped to 3-D; value property c2
};

/// Builds the OpenMesh TriMesh of \p triangles: one vertex per used sample in increasing linear
/// index, then the \p extraPoints (x, y, f) (ids N0 · N1 + k, HeightField only: off-lattice
/// constraint vertices), faces in order (face i = triangle i). \p sampleOfVertex (optional)
/// receives each vertex's id. Components3 needs values.components ≥ 3 (InvalidArgument
/// otherwise). With \p twins (optional: per half-edge 3t + k, v[k] → v[k + 1], its opposite, −1
/// on the border, as GreedyTriangulation::twins) the connectivity is written directly instead of
/// searched face by face (several times faster); the triangles must then form one manifold
/// triangulation whose border is a single loop (e.g. the grid's rectangle), and the mesh is the
/// same as without them.
TriMesh latticeMesh(const std::vector<LatticeTriangle>& triangles, const LatticeValues& values,
                    LatticeEmbedding embedding, std::vector<std::int32_t>* sampleOfVertex = nullptr,
                    const std::vector<std::array<double, 3>>& extraPoints = {},
                    const std::vector<std::int32_t>* twins = nullptr);
/// latticeMesh into the empty \p mesh (e.g. one a shared_ptr already owns: OpenMesh meshes
/// have no move constructor, so returning or wrapping one copies it). InvalidArgument if
/// \p mesh is not empty.
void latticeMesh(TriMesh& mesh, const std::vector<LatticeTriangle>& triangles, const LatticeValues& values,
                 LatticeEmbedding embedding, std::vector<std::int32_t>* sampleOfVertex = nullptr,
                 const std::vector<std::array<double, 3>>& extraPoints = {},
                 const std::vector<std::int32_t>* twins = nullptr);

/// The half-edge twins of \p triangles (vertex ids < \p vertexCount) in latticeMesh's format:
/// per half-edge 3t + k (v[k] → v[k + 1]) the half-edge running the other way, −1 on the border.
/// Found through each vertex's outgoing half-edges (linear in the triangles), so latticeMesh can
/// write the connectivity directly. Empty if the triangles are not a consistently oriented
/// manifold (an edge used twice in the same direction): then build face by face.
std::vector<std::int32_t> latticeTwins(const std::vector<LatticeTriangle>& triangles, std::size_t vertexCount);

} // namespace splinewave::mesh
