// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Tetrahedra from the octree's kept vertices with TetGen (paper §4.2 used qhull; plain
/// Delaunay of a point set, switches "zQ": zero-based, quiet — no "-q", which returns an empty
/// mesh on a bare point set). Exact grid points are co-spherical, which sends TetGen's
/// predicates down their slow exact paths; an optional tiny deterministic jitter of the input
/// (the true coordinates are restored in the output) avoids that. Tetrahedra of zero volume at
/// the true coordinates (from co-planar points, e.g. hull faces) are dropped, so every output
/// tetrahedron has positive volume.
#include "splinewave/mesh/octree_refiner.hpp"
#include "splinewave/mesh/tet_mesh.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace splinewave::mesh {

/// How co-spherical input (grid points) is made generic for TetGen.
enum class TetgenPerturbation {
  None,    ///< exact points: plain Delaunay; conforming, slowest on grids
  Jitter,  ///< move each point by a deterministic offset of at most amplitude per axis, mesh,
           ///< restore the true coordinates and drop the tetrahedra that become flat (positive
           ///< volumes fill the domain, but faces next to a dropped sliver are not matched)
  Weights  ///< exact coordinates, weighted Delaunay (TetGen "-w") with deterministic weights in
           ///< [0, amplitude): a regular triangulation, conforming, no flat tetrahedra
};

struct TetgenOptions {
  TetgenPerturbation perturbation = TetgenPerturbation::Weights;
  double amplitude = 1e-6;  ///< sample units (jitter) or squared sample units (weights)
};

struct TetgenReport {
  std::size_t inputPoints = 0;      ///< distinct points given to TetGen
  std::size_t tetgenTets = 0;       ///< tetrahedra TetGen returned
  std::size_t droppedFlat = 0;      ///< zero volume at the true coordinates
  std::size_t droppedInverted = 0;  ///< negative at the true coordinates while positive jittered
  std::size_t unusedPoints = 0;     ///< input points in no tetrahedron (weights can hide points)
  double tetgenMs = 0;              ///< time inside TetGen
};

/// Delaunay tetrahedralization of \p points (sample-index coordinates) carrying \p values
/// (same size). Duplicate points are merged (the later value wins). Output tetrahedra are
/// positively oriented with positive volume. Throws InvalidArgument for mismatched sizes,
/// fewer than 4 points or non-finite coordinates, and splinewave::Error when TetGen fails
/// (its error code in the message).
TetMesh tetgenTetrahedralize(const std::vector<std::array<double, 3>>& points, const std::vector<double>& values,
                             const TetgenOptions& options = {}, TetgenReport* report = nullptr);

/// The kept vertices of \p refiner's tree (values = the current field) plus the vertices of
/// its constraint polylines (their lossless values), tetrahedralized as above. Requires
/// refiner.step() ≥ 0 (else InvalidArgument).
TetMesh tetgenTetrahedralize(const OctreeRefiner& refiner, const TetgenOptions& options = {},
                             TetgenReport* report = nullptr);

} // namespace splinewave::mesh
