// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §4.2 (Fig. 13): the distance of a cell's new vertices to the bilinear interpolant of its
// corners, and the exact sample errors of the triangles a cell is cut into (the guarantee).
#include "lattice_error.hpp"

#include <algorithm>
#include <cmath>

namespace splinewave::mesh::detail {

double nextLevelError(const Quadtree& tree, std::int32_t c, const ErrorModel& model) {
  const QuadCell& q = tree.cell(c);
  const LatticeValues& v = *model.values;
  const double w = double(q.x1 - q.x0), h = double(q.y1 - q.y0);
  double worst = 0.0;
  for (std::size_t k = 0; k < v.components; ++k) {
    const double f00 = v.at(k, q.x0, q.y0), f10 = v.at(k, q.x1, q.y0);
    const double f01 = v.at(k, q.x0, q.y1), f11 = v.at(k, q.x1, q.y1);
    auto bilinear = [&](std::int32_t x, std::int32_t y) {
      const double u = (x - q.x0) / w, t = (y - q.y0) / h;
      return (1 - t) * ((1 - u) * f00 + u * f10) + t * ((1 - u) * f01 + u * f11);
    };
    double dev = 0.0;
    tree.forEachSplitVertex(c, [&](std::int32_t x, std::int32_t y) {
      dev = std::max(dev, std::abs(v.at(k, x, y) - bilinear(x, y)));
    });
    worst = std::max(worst, dev * model.weight[k]);
  }
  return worst;
}

double cellSampleError(const Quadtree& tree, std::int32_t c, const ErrorModel& model, bool* mainDiagonal) {
  const QuadCell& q = tree.cell(c);
  const LatticeValues& v = *model.values;
  const double iw = 1.0 / double(q.x1 - q.x0), ih = 1.0 / double(q.y1 - q.y0);
  double worstMain = 0.0, worstAnti = 0.0;
  for (std::size_t k = 0; k < v.components; ++k) {
    const double f00 = v.at(k, q.x0, q.y0), f10 = v.at(k, q.x1, q.y0);
    const double f01 = v.at(k, q.x0, q.y1), f11 = v.at(k, q.x1, q.y1);
    double dMain = 0.0, dAnti = 0.0;
    forAvailable(q.y0, q.y1, model.stride, [&](std::int32_t y) {
      const double t = (y - q.y0) * ih;
      const double* row = &v.values[v.n0 * (std::size_t(y) + v.n1 * k)];
      forAvailable(q.x0, q.x1, model.stride, [&](std::int32_t x) {
        const double u = (x - q.x0) * iw, f = row[x];
        // main diagonal (x0,y0)–(x1,y1): triangles (00,10,11) below, (00,11,01) above
        const double gm = u >= t ? f00 + u * (f10 - f00) + t * (f11 - f10) : f00 + t * (f01 - f00) + u * (f11 - f01);
        // anti diagonal (x1,y0)–(x0,y1): triangles (00,10,01) and (10,11,01)
        const double ga = u + t <= 1 ? f00 + u * (f10 - f00) + t * (f01 - f00)
                                     : f11 + (1 - u) * (f01 - f11) + (1 - t) * (f10 - f11);
        dMain = std::max(dMain, std::abs(f - gm));
        dAnti = std::max(dAnti, std::abs(f - ga));
      });
    });
    worstMain = std::max(worstMain, dMain * model.weight[k]);
    worstAnti = std::max(worstAnti, dAnti * model.weight[k]);
  }
  if (mainDiagonal) *mainDiagonal = worstMain <= worstAnti;
  return std::min(worstMain, worstAnti);
}

double triangleError(const std::int32_t vtx[3], const ErrorModel& model) {
  const LatticeValues& v = *model.values;
  double worst = 0.0;
  for (std::size_t k = 0; k < v.components; ++k) {
    const double f0 = v.atIndex(k, std::size_t(vtx[0])), f1 = v.atIndex(k, std::size_t(vtx[1]));
    const double f2 = v.atIndex(k, std::size_t(vtx[2]));
    double dev = 0.0;
    forEachSampleInTriangle(vtx, v.n0, model.stride, [&](std::int32_t x, std::int32_t y, double e0, double e1, double e2, double area) {
      dev = std::max(dev, std::abs(v.at(k, std::size_t(x), std::size_t(y)) - (e0 * f0 + e1 * f1 + e2 * f2) / area));
    });
    worst = std::max(worst, dev * model.weight[k]);
  }
  return worst;
}

} // namespace splinewave::mesh::detail
