// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Sample-index coordinates → world coordinates, applied at export (meshes are built in
/// sample-index coordinates, see tri_mesh.hpp):
/// - GDAL raster (GeoTIFF, …): x, y from the geotransform at the *pixel centre*
///   (X = gt0 + (i+½)·gt1 + (j+½)·gt2, Y = gt3 + (i+½)·gt4 + (j+½)·gt5); z is the data value.
/// - NIfTI volume: voxel index × pixdim spacing + the qform offset (no rotation applied).
/// - raw + sidecar and everything else: index × spacing + origin.
/// For 2-D data the third coordinate passes through unchanged (it is the value).
#include "splinewave/grid/grid.hpp"

#include <array>

namespace splinewave::mesh {

/// An affine map p ↦ A·p + b of 3-D points.
struct WorldTransform {
  std::array<std::array<double, 3>, 3> linear{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::array<double, 3> offset{0, 0, 0};

  /// The transform for meshes of \p grid (rank 1, 2 or 3; a parametric surface — components
  /// "x","y","z" — maps identically since its points already are coordinates).
  static WorldTransform forGrid(const grid::Grid& grid);
  /// Applies the map.
  std::array<double, 3> apply(const std::array<double, 3>& p) const;
  /// det(A) < 0: the map mirrors, so exporters reverse triangle winding / swap two tetrahedron
  /// vertices to keep outward normals and positive volumes.
  bool mirrors() const;
};

} // namespace splinewave::mesh
