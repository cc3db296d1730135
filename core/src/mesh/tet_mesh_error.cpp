// SPDX-License-Identifier: AGPL-3.0-or-later
// True piecewise-linear error of a tetrahedral mesh against every sample (issue 4's
// "max_error / rms_error against every sample" for tetrahedra): per tetrahedron, the samples of
// its bounding box are tested by barycentric coordinates.
#include "splinewave/mesh/tet_mesh_error.hpp"

#include "splinewave/error.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace splinewave::mesh {

VolumeError volumeError(const TetMesh& mesh, std::span<const double> samples, const std::vector<std::size_t>& dims,
                        std::span<const std::uint8_t> skip) {
  if (dims.size() != 3) throw InvalidArgument("volumeError: dims must have 3 axes");
  const std::size_t nx = dims[0], ny = dims[1], nz = dims[2];
  if (samples.size() != nx * ny * nz)
    throw InvalidArgument("volumeError: " + std::to_string(samples.size()) + " samples for dims " +
                          std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz));
  if (!skip.empty() && skip.size() != samples.size()) throw InvalidArgument("volumeError: skip mask size mismatch");
  if (mesh.values.size() != mesh.points.size()) throw InvalidArgument("volumeError: TetMesh values/points mismatch");

  std::vector<double> worst(samples.size(), -1.0); // −1: not covered yet
  constexpr double kInside = -1e-9;                // barycentric tolerance (points on faces count)
  for (const auto& tet : mesh.tets) {
    Eigen::Matrix3d e;
    const auto& p0 = mesh.points[tet[0]];
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) e(r, c) = mesh.points[tet[c + 1]][r] - p0[r];
    const double det = e.determinant();
    if (!(std::fabs(det) > 0.0)) continue; // a flat tetrahedron covers no volume
    const Eigen::Matrix3d inv = e.inverse();
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = hi[a] = p0[a];
      for (int v = 1; v < 4; ++v) {
        lo[a] = std::min(lo[a], mesh.points[tet[v]][a]);
        hi[a] = std::max(hi[a], mesh.points[tet[v]][a]);
      }
    }
    const auto clampRange = [](double l, double h, std::size_t n, std::size_t& a, std::size_t& b) {
      a = std::size_t(std::max(0.0, std::ceil(l - 1e-9)));
      b = std::size_t(std::min(double(n - 1), std::floor(h + 1e-9)));
    };
    std::size_t x0, x1, y0, y1, z0, z1;
    clampRange(lo[0], hi[0], nx, x0, x1);
    clampRange(lo[1], hi[1], ny, y0, y1);
    clampRange(lo[2], hi[2], nz, z0, z1);
    const double f0 = mesh.values[tet[0]];
    const Eigen::Vector3d df(mesh.values[tet[1]] - f0, mesh.values[tet[2]] - f0, mesh.values[tet[3]] - f0);
    for (std::size_t z = z0; z <= z1; ++z)
      for (std::size_t y = y0; y <= y1; ++y)
        for (std::size_t x = x0; x <= x1; ++x) {
          const Eigen::Vector3d lambda = inv * Eigen::Vector3d(double(x) - p0[0], double(y) - p0[1], double(z) - p0[2]);
          if (lambda.minCoeff() < kInside || lambda.sum() > 1.0 - kInside) continue;
          const std::size_t i = x + nx * (y + ny * z);
          if (!skip.empty() && skip[i]) continue;
          const double err = std::fabs(f0 + df.dot(lambda) - samples[i]);
          worst[i] = std::max(worst[i], err);
        }
  }
  VolumeError r;
  double sumSq = 0.0;
  for (std::size_t i = 0; i < worst.size(); ++i) {
    if (!skip.empty() && skip[i]) continue;
    if (worst[i] < 0.0) {
      ++r.uncovered;
      continue;
    }
    ++r.covered;
    sumSq += worst[i] * worst[i];
    if (worst[i] > r.maxError) {
      r.maxError = worst[i];
      r.worstSample = i;
    }
  }
  r.rmsError = r.covered > 0 ? std::sqrt(sumSq / double(r.covered)) : 0.0;
  return r;
}

} // namespace splinewave::mesh
