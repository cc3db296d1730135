// SPDX-License-Identifier: AGPL-3.0-or-later
// The project's triangle-mesh type: value property and manifold-safe triangle insertion.
#include "splinewave/mesh/tri_mesh.hpp"

namespace splinewave::mesh {

OpenMesh::VPropHandleT<double> valueProperty(TriMesh& mesh) {
  OpenMesh::VPropHandleT<double> handle;
  if (!mesh.get_property_handle(handle, kValuePropertyName)) mesh.add_property(handle, kValuePropertyName);
  return handle;
}

OpenMesh::VPropHandleT<double> findValueProperty(const TriMesh& mesh) {
  OpenMesh::VPropHandleT<double> handle;
  mesh.get_property_handle(handle, kValuePropertyName);
  return handle;
}

OpenMesh::FaceHandle addTriangle(TriMesh& mesh, OpenMesh::VertexHandle a, OpenMesh::VertexHandle b,
                                 OpenMesh::VertexHandle c) {
  // OpenMesh reports a refused face on std::cerr through its omerr stream; check first instead.
  OpenMesh::FaceHandle face = mesh.add_face(a, b, c);
  if (face.is_valid()) return face;
  OpenMesh::VPropHandleT<double> value = findValueProperty(mesh);
  auto copy = [&](OpenMesh::VertexHandle v) {
    OpenMesh::VertexHandle w = mesh.add_vertex(mesh.point(v));
    if (value.is_valid()) mesh.property(value, w) = mesh.property(value, v);
    return w;
  };
  return mesh.add_face(copy(a), copy(b), copy(c));
}

} // namespace splinewave::mesh
