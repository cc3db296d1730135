// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The true error of a tetrahedral mesh's piecewise-linear interpolant against every sample of
/// a volume (the 3-D counterpart of mesh_error.hpp): independent of how the mesh was made
/// (octree split, TetGen, a uniform grid), so it scores every tetrahedralization alike.
#include "splinewave/mesh/tet_mesh.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace splinewave::mesh {

struct VolumeError {
  double maxError = 0.0;      ///< max |L(p) − sample(p)| over covered samples
  double rmsError = 0.0;      ///< RMS over covered samples
  std::size_t covered = 0;    ///< samples inside some tetrahedron
  std::size_t uncovered = 0;  ///< samples no tetrahedron contains (a mesh of the whole box has none)
  std::size_t worstSample = 0;///< linear index of the sample with maxError
};

/// Rasterises every tetrahedron of \p mesh over the integer samples of a grid of \p dims
/// (3 axes, x fastest) and compares the linear interpolant of the point values with \p samples.
/// A sample inside several tetrahedra (shared faces) takes the largest error; samples flagged
/// in \p skip (optional, same size) are ignored. Throws InvalidArgument for mismatched sizes.
VolumeError volumeError(const TetMesh& mesh, std::span<const double> samples, const std::vector<std::size_t>& dims,
                        std::span<const std::uint8_t> skip = {});

} // namespace splinewave::mesh
