// SPDX-License-Identifier: AGPL-3.0-or-later
// Volumes of a tetrahedral mesh.
#include "splinewave/mesh/tet_mesh.hpp"

namespace splinewave::mesh {

double signedVolume(const TetMesh& mesh, std::size_t t) {
  const auto& tet = mesh.tets[t];
  const auto& p0 = mesh.points[tet[0]];
  std::array<std::array<double, 3>, 3> e{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e[r][c] = mesh.points[tet[r + 1]][c] - p0[c];
  const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                     e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                     e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
  return det / 6.0;
}

double totalVolume(const TetMesh& mesh) {
  double sum = 0.0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) sum += signedVolume(mesh, t);
  return sum;
}

} // namespace splinewave::mesh
