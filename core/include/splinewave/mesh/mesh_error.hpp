// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The true vertical error of a height-field mesh against every sample (issue 4's "true max
/// error": not the insertion's own estimate). Independent of how the mesh was made, so it also
/// measures baselines (uniform grids, decimated meshes).
#include "splinewave/mesh/quadtree_triangulation.hpp"
#include "splinewave/mesh/tri_mesh.hpp"

#include <cstddef>
#include <span>

namespace splinewave::mesh {

struct VerticalError {
  double maxError = 0.0; ///< max |z_mesh − sample| over covered samples
  double rmsError = 0.0; ///< RMS over covered samples
  std::size_t covered = 0;   ///< samples inside some triangle (in the (x, y) plane)
  std::size_t uncovered = 0; ///< samples no triangle covers (a valid terrain mesh has none)
  std::size_t worstSample = 0; ///< linear index of the sample with maxError
};

/// Rasterises every triangle of \p mesh (points (x, y, z), x and y in sample-index coordinates)
/// over the integer samples of an \p n0 × \p n1 grid and compares the linearly interpolated z
/// with \p samples (n0 · n1 values, x fastest). A sample covered by several triangles (shared
/// edges; overlaps of a folded mesh) takes the largest error. Samples flagged in \p skip
/// (optional, n0 · n1) are ignored. Throws InvalidArgument for mismatched sizes.
VerticalError verticalError(const TriMesh& mesh, std::span<const double> samples, std::size_t n0, std::size_t n1,
                            std::span<const std::uint8_t> skip = {});
/// The max error alone (as verticalError's maxError) of lattice triangles (vertex ids x + n0 · y
/// of the n0 × n1 lattice) whose vertex heights are \p heights (n0 · n1 values, e.g. another
/// channel's samples than the ones the triangles were made for): no mesh is built, no per-sample
/// buffer kept. Throws InvalidArgument for mismatched sizes or a vertex id outside the lattice.
double maxVerticalError(const std::vector<LatticeTriangle>& triangles, std::span<const double> heights,
                        std::span<const double> samples, std::size_t n0, std::size_t n1,
                        std::span<const std::uint8_t> skip = {});

} // namespace splinewave::mesh
