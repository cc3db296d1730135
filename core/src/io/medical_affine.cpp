// SPDX-License-Identifier: AGPL-3.0-or-later
// Index → RAS affines and NIfTI qform/sform (NIfTI-1 header docs, "Method 2" and "Method 3";
// quaternion ↔ rotation matrix as there).
#include "splinewave/io/medical_affine.hpp"

#include <cmath>

namespace splinewave::io {

namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;

double det(const Mat3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/// Columns of \p m made orthonormal (Gram–Schmidt in axis order; a zero column gets the
/// missing direction).
Mat3 orthonormalColumns(const Mat3& m) {
  std::array<std::array<double, 3>, 3> col{};
  for (int a = 0; a < 3; ++a) col[a] = {m[0][a], m[1][a], m[2][a]};
  const auto normalize = [](std::array<double, 3>& v) {
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (n > 0)
      for (double& x : v) x /= n;
    return n > 0;
  };
  const auto cross = [](const std::array<double, 3>& u, const std::array<double, 3>& v) {
    return std::array<double, 3>{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  };
  if (!normalize(col[0])) col[0] = {1, 0, 0};
  for (int a = 1; a < 3; ++a) {
    for (int b = 0; b < a; ++b) {
      const double p = col[a][0] * col[b][0] + col[a][1] * col[b][1] + col[a][2] * col[b][2];
      for (int r = 0; r < 3; ++r) col[a][r] -= p * col[b][r];
    }
    if (!normalize(col[a])) {
      col[a] = a == 1 ? cross(col[0], {0, 0, 1}) : cross(col[0], col[1]);
      if (!normalize(col[a])) col[a] = cross(col[0], {0, 1, 0}), normalize(col[a]);
    }
  }
  Mat3 r{};
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < 3; ++i) r[i][a] = col[a][i];
  return r;
}

} // namespace

IndexToWorld IndexToWorld::flippedXY() const {
  IndexToWorld f = *this;
  for (int r = 0; r < 2; ++r) {
    for (double& x : f.linear[r]) x = -x;
    f.offset[r] = -f.offset[r];
  }
  return f;
}

IndexToWorld indexToWorld(const grid::Grid& g) {
  IndexToWorld a;
  const auto spacing = [&](std::size_t i) { return i < g.spacing.size() ? g.spacing[i] : 1.0; };
  if (g.medical && g.medical->sformCode > 0) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) a.linear[r][c] = g.medical->srow[r][c];
      a.offset[r] = g.medical->srow[r][3];
    }
    return a;
  }
  if (g.medical && g.medical->qformCode > 0) {
    const grid::MedicalGeometry& m = *g.medical;
    const Mat3 rot = m.qformRotation();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) a.linear[r][c] = rot[r][c] * spacing(c) * (c == 2 && m.qfac < 0 ? -1.0 : 1.0);
    a.offset = {m.qoffsetX, m.qoffsetY, m.qoffsetZ};
    return a;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    a.linear[i][i] = spacing(i);
    a.offset[i] = i < g.origin.size() ? g.origin[i] : 0.0;
  }
  return a;
}

void setIndexToWorld(grid::Grid& g, const IndexToWorld& a, int code) {
  g.spacing.resize(g.rank(), 1.0);
  g.origin.resize(g.rank(), 0.0);
  for (int c = 0; c < 3 && std::size_t(c) < g.rank(); ++c) {
    const auto v = a.column(c);
    g.spacing[std::size_t(c)] = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    g.origin[std::size_t(c)] = a.offset[std::size_t(c)];
  }
  grid::MedicalGeometry m = g.medical.value_or(grid::MedicalGeometry{});
  m.sformCode = code;
  m.qformCode = code;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m.srow[r][c] = a.linear[r][c];
    m.srow[r][3] = a.offset[r];
  }
  Mat3 rot = orthonormalColumns(a.linear);
  m.qfac = det(rot) < 0 ? -1.0 : 1.0;
  if (m.qfac < 0)
    for (int r = 0; r < 3; ++r) rot[r][2] = -rot[r][2];
  // Rotation → unit quaternion (a, b, c, d) with a ≥ 0, largest-component branch for accuracy.
  const double trace = rot[0][0] + rot[1][1] + rot[2][2];
  double qa, qb, qc, qd;
  if (trace > 0) {
    const double s = 2 * std::sqrt(1 + trace);
    qa = 0.25 * s, qb = (rot[2][1] - rot[1][2]) / s, qc = (rot[0][2] - rot[2][0]) / s, qd = (rot[1][0] - rot[0][1]) / s;
  } else if (rot[0][0] > rot[1][1] && rot[0][0] > rot[2][2]) {
    const double s = 2 * std::sqrt(1 + rot[0][0] - rot[1][1] - rot[2][2]);
    qa = (rot[2][1] - rot[1][2]) / s, qb = 0.25 * s, qc = (rot[0][1] + rot[1][0]) / s, qd = (rot[0][2] + rot[2][0]) / s;
  } else if (rot[1][1] > rot[2][2]) {
    const double s = 2 * std::sqrt(1 + rot[1][1] - rot[0][0] - rot[2][2]);
    qa = (rot[0][2] - rot[2][0]) / s, qb = (rot[0][1] + rot[1][0]) / s, qc = 0.25 * s, qd = (rot[1][2] + rot[2][1]) / s;
  } else {
    const double s = 2 * std::sqrt(1 + rot[2][2] - rot[0][0] - rot[1][1]);
    qa = (rot[1][0] - rot[0][1]) / s, qb = (rot[0][2] + rot[2][0]) / s, qc = (rot[1][2] + rot[2][1]) / s, qd = 0.25 * s;
  }
  if (qa < 0) qb = -qb, qc = -qc, qd = -qd;
  m.quaternB = qb, m.quaternC = qc, m.quaternD = qd;
  m.qoffsetX = a.offset[0], m.qoffsetY = a.offset[1], m.qoffsetZ = a.offset[2];
  m.xyztUnits = 2; // NIFTI_UNITS_MM
  g.medical = m;
}

} // namespace splinewave::io
