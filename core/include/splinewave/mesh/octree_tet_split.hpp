// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A conforming tetrahedralization straight from the octree leaves (paper §4.2: "the N-tree
/// type cell structure enables computation of very fast meshings using look-up tables"), the
/// fast alternative to TetGen. The tree is first balanced (2:1 across faces, edges and
/// corners). A leaf with no kept vertex on its boundary besides its corners is cut into the 6
/// tetrahedra of a Kuhn split reflected by the parity of its position, so that every face
/// diagonal joins the corners whose in-plane cell indices sum to an even number — which is
/// exactly the diagonal through the centre of a coarser neighbour's face. A leaf with extra
/// boundary vertices (a finer neighbour) is coned from an apex over its faces, each face
/// carrying extra vertices fanned from its face centre and the others cut by the parity
/// diagonal: the apex is one of the two corners whose cell indices have equal parity when the
/// three faces through it carry no extra vertex (their induced diagonal is then the parity
/// one), otherwise the cube centre. All mesh
/// vertices are samples (leaf and face centres of leaves of size ≥ 2 are integer points), so
/// every tetrahedron has positive volume, every interior face is shared by exactly two
/// tetrahedra, and the boundary faces cover exactly the domain border. Border cells clipped
/// at N − 1 (octree.hpp) are boxes with their lattice midpoints strictly inside, which is all
/// the construction needs: the rules above are applied to lattice positions and then clipped.
#include "splinewave/mesh/octree.hpp"
#include "splinewave/mesh/octree_refiner.hpp"
#include "splinewave/mesh/tet_mesh.hpp"

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

namespace splinewave::mesh {

/// Splits leaves of \p tree until no two leaves that touch (share a face, an edge or a corner)
/// differ by more than one level. Returns the number of splits. The tree only grows.
std::size_t balanceOctree(Octree& tree);

struct OctreeTetSplitReport {
  std::size_t leaves = 0;            ///< leaves of the balanced tree
  std::size_t kuhnLeaves = 0;        ///< leaves cut into 6 tetrahedra
  std::size_t transitionLeaves = 0;  ///< leaves coned from a corner or their centre
  std::size_t balanceSplits = 0;     ///< cells split by balancing
  std::size_t steinerPoints = 0;     ///< face and cube centres that are not kept vertices
  double balanceMs = 0, splitMs = 0;
};

/// Number of tetrahedra octreeTetSplit() would produce for \p tree (balanced on a copy).
std::size_t octreeTetSplitCount(const Octree& tree);

/// Value of the function at sample (x, y, z).
using SampleValue = std::function<double(std::uint32_t, std::uint32_t, std::uint32_t)>;

/// The piecewise-linear error of the split of \p tree, which must be balanced already
/// (balanceOctree): for every leaf, the largest |value(p) − L(p)| over the samples p in its
/// closed box, L the linear interpolant of \p value on the leaf's tetrahedra. Returns the
/// indices of the leaves whose error exceeds \p epsilon; \p maxError (optional) receives the
/// largest error of all samples. With a finite \p isovalue τ a leaf is also returned when L puts
/// one of its samples strictly on the other side of τ than value() does (a piece of the level
/// set f = τ that the tetrahedra would miss); NaN: no side check.
std::vector<std::size_t> octreeTetSplitErrorLeaves(const Octree& tree, const SampleValue& value, double epsilon,
                                                   double* maxError = nullptr,
                                                   double isovalue = std::numeric_limits<double>::quiet_NaN());

/// The conforming tetrahedral mesh of \p refiner's tree (balanced on a copy): points in
/// sample-index coordinates, values = refiner.value() at each point (the current field),
/// tetrahedra positively oriented. Requires refiner.step() ≥ 0 (else InvalidArgument).
TetMesh octreeTetSplit(const OctreeRefiner& refiner, OctreeTetSplitReport* report = nullptr);

} // namespace splinewave::mesh
