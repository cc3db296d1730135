// SPDX-License-Identifier: AGPL-3.0-or-later
// Sample-index → world coordinates for export (geotransform, NIfTI spacing + offset, raw).
#include "splinewave/mesh/world_transform.hpp"

namespace splinewave::mesh {

WorldTransform WorldTransform::forGrid(const grid::Grid& grid) {
  WorldTransform t;
  const bool parametric = !grid.components.empty();
  if (parametric) return t;
  if (grid.geo && grid.rank() == 2) {
    const auto& gt = grid.geo->geoTransform;
    t.linear[0] = {gt[1], gt[2], 0.0};
    t.linear[1] = {gt[4], gt[5], 0.0};
    t.offset = {gt[0] + 0.5 * gt[1] + 0.5 * gt[2], gt[3] + 0.5 * gt[4] + 0.5 * gt[5], 0.0};
    return t;
  }
  // Spatial axes: all of them for a volume or curve, the first two for a height field (the third
  // coordinate is the value and passes through).
  const std::size_t spatial = grid.rank() >= 3 ? 3 : grid.rank();
  for (std::size_t a = 0; a < spatial; ++a) {
    t.linear[a][a] = a < grid.spacing.size() ? grid.spacing[a] : 1.0;
    t.offset[a] = a < grid.origin.size() ? grid.origin[a] : 0.0;
  }
  return t;
}

std::array<double, 3> WorldTransform::apply(const std::array<double, 3>& p) const {
  std::array<double, 3> q{};
  for (int r = 0; r < 3; ++r) q[r] = linear[r][0] * p[0] + linear[r][1] * p[1] + linear[r][2] * p[2] + offset[r];
  return q;
}

bool WorldTransform::mirrors() const {
  const auto& a = linear;
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                     a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  return det < 0.0;
}

} // namespace splinewave::mesh
