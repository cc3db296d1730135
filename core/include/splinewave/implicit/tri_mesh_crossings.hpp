// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The crossings of f(x, y) = τ with the edges of a terrain triangle mesh (paper §5.1), shared by
/// the isolines and the interior/exterior regions: one crossing point per crossed edge.
#include "splinewave/implicit/method.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace splinewave::implicit {

/// f at every vertex of \p mesh, by vertex index: the value property, or the point's z if the
/// mesh has no value property.
std::vector<double> vertexValues(const mesh::TriMesh& mesh);

struct TriMeshCrossings {
  std::vector<std::uint8_t> interior;           ///< per vertex: f > τ
  std::vector<std::int32_t> edgeCrossing;       ///< per edge: index into points, or −1
  std::vector<std::array<double, 3>> points;    ///< crossing points (x, y, τ)
};

/// Classifies every vertex of \p mesh against \p tau (values from vertexValues) and places one
/// crossing on every edge whose ends differ: with Method::BSpline by bsplineCrossing on
/// \p field (rank 2, evaluated at the points' (x, y)), otherwise by linear interpolation of the
/// vertex values. Throws InvalidArgument if BSpline is asked without a rank-2 field.
TriMeshCrossings triMeshCrossings(const mesh::TriMesh& mesh, const wavelet::BSplineField* field,
                                  const std::vector<double>& values, double tau, Method method);

/// One triangle seen by the marching-triangles table: its halfedges h[i] (from v[i] to
/// v[(i + 1) % 3]), vertex indices, case bits (bit i: v[i] interior) and, when the case is
/// crossed (bits ∉ {0, 7}), the index `lone` of the vertex alone on its side.
struct FaceCase {
  OpenMesh::HalfedgeHandle h[3];
  std::size_t v[3] = {};
  unsigned bits = 0;
  int lone = -1;
  /// Crossing (index into TriMeshCrossings::points) on the lone vertex's outgoing edge (h[lone])
  /// and on its incoming edge (h[lone − 1]).
  std::int32_t outgoing = -1, incoming = -1;
};

/// The case of face \p f of \p mesh; false for a face that is not a triangle.
bool faceCase(const mesh::TriMesh& mesh, OpenMesh::FaceHandle f, const TriMeshCrossings& crossings, FaceCase& out);

} // namespace splinewave::implicit
