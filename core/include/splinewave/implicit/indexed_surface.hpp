// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A plain indexed triangle surface — what the fast surface extractors produce (an OpenMesh
/// TriMesh costs more to build than the extraction itself at 10⁶ triangles) — and its
/// conversion to the project's TriMesh.
#include "splinewave/mesh/tri_mesh.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace splinewave::implicit {

struct IndexedSurface {
  std::vector<std::array<double, 3>> points;             ///< sample-index coordinates
  std::vector<std::array<std::uint32_t, 3>> triangles;   ///< indices into points
};

/// \p surface as a TriMesh with value property \p value at every vertex (an isosurface's τ).
/// Triangles OpenMesh refuses as non-manifold go onto copied vertices (mesh::addTriangle).
mesh::TriMesh toTriMesh(const IndexedSurface& surface, double value);

} // namespace splinewave::implicit
