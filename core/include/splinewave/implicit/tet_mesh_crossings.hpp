// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Crossings of f = τ on the edges of a tetrahedral mesh (paper §5.2), each edge's computed once
/// and shared — by the isosurface and by the interior/exterior volumes.
#include "splinewave/implicit/method.hpp"
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace splinewave::implicit {

class TetMeshCrossings {
public:
  /// Classifies every point of \p mesh (mesh.values > τ is interior). Method::BSpline needs a
  /// rank-3 \p field (evaluated at the points' coordinates); the others interpolate the values
  /// linearly. Keeps references to \p mesh and \p field. Throws InvalidArgument for a missing
  /// field or values.size() != points.size().
  TetMeshCrossings(const mesh::TetMesh& mesh, const wavelet::BSplineField* field, double tau, Method method);

  bool interior(std::uint32_t point) const { return m_interior[point] != 0; }
  /// Case bits of tetrahedron \p t: bit i set when its vertex i is interior.
  unsigned caseBits(std::size_t t) const;
  /// Index (into points()) of the crossing on edge (a, b), whose ends must differ; computed on
  /// first request.
  std::uint32_t crossing(std::uint32_t a, std::uint32_t b);
  const std::vector<std::array<double, 3>>& points() const { return m_points; }

private:
  const mesh::TetMesh& m_mesh;
  const wavelet::BSplineField* m_field;
  double m_tau;
  Method m_method;
  std::vector<std::uint8_t> m_interior;
  std::unordered_map<std::uint64_t, std::uint32_t> m_edges;
  std::vector<std::array<double, 3>> m_points;
};

} // namespace splinewave::implicit
