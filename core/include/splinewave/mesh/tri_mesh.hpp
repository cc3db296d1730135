// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The triangle-mesh type of the whole project: OpenMesh's TriMesh with double-precision points
/// and a per-vertex data value. Used for adaptive terrain meshes (paper §4.2), parametric
/// surfaces (§4.3), interior/exterior regions (§5.1, Fig. 16a) and isosurfaces (§5.2).
///
/// Coordinates are *sample-index coordinates* of the source grid: sample (i, j[, k]) sits at
/// x = i, y = j[, z = k]. For a 2-D height field the point is (i, j, f) — z is the data value;
/// for a volume's isosurface it is (i, j, k) and the value property holds f. World coordinates
/// (geotransform, NIfTI spacing + qform offset, raw spacing + origin) are applied only on export,
/// by mesh::WorldTransform.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <array>
#include <cstdint>
#include <vector>

namespace splinewave::mesh {

struct TriMeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};

/// OpenMesh triangle mesh with Vec3d points.
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<TriMeshTraits>;

/// Name of the per-vertex `double` property holding the data value f at each vertex.
inline constexpr const char* kValuePropertyName = "splinewave:value";

/// The per-vertex value property of \p mesh, added if it is missing.
OpenMesh::VPropHandleT<double> valueProperty(TriMesh& mesh);
/// The per-vertex value property of \p mesh, or an invalid handle if it has none.
OpenMesh::VPropHandleT<double> findValueProperty(const TriMesh& mesh);

/// Adds triangle (a, b, c). If OpenMesh refuses it as non-manifold (a complex edge or vertex,
/// which degenerate isosurface configurations can produce), the triangle is added on fresh
/// copies of its three vertices instead, so no triangle is ever lost. Returns the face.
OpenMesh::FaceHandle addTriangle(TriMesh& mesh, OpenMesh::VertexHandle a, OpenMesh::VertexHandle b,
                                 OpenMesh::VertexHandle c);

/// An isoline or other polyline in sample-index coordinates (x, y, z); for a 2-D field's
/// isoline z = τ. \p closed: the last point connects back to the first (not repeated).
struct Polyline3 {
  std::vector<std::array<double, 3>> points;
  bool closed = false;
  double value = 0.0; ///< the isovalue τ it belongs to (or the data value of the path)
};

} // namespace splinewave::mesh
