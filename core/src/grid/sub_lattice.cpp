// SPDX-License-Identifier: AGPL-3.0-or-later
// A coarser lattice over a grid's domain (see sub_lattice.hpp).
#include "splinewave/grid/sub_lattice.hpp"

#include "splinewave/error.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <string>

namespace splinewave::grid {

namespace {

/// Axis \p a of \p v spans \p n samples of the grid at \p factor of their density (at least 2
/// points, never more than the samples); its step follows.
void setAxis(SubLattice& v, std::size_t a, std::size_t n, double factor) {
  const std::size_t l = std::clamp<std::size_t>(std::size_t(std::floor(double(n) * factor)), 2, n);
  v.dims[a] = l;
  v.step[a] = double(n - 1) / double(l - 1);
}

} // namespace

bool SubLattice::full() const {
  return std::all_of(step.begin(), step.end(), [](double s) { return s == 1.0; }) &&
         std::all_of(first.begin(), first.end(), [](double f) { return f == 0.0; });
}

std::size_t SubLattice::size() const {
  return std::accumulate(dims.begin(), dims.end(), std::size_t(1), std::multiplies<>());
}

std::size_t SubLattice::nearestSample(std::size_t axis, std::size_t l, std::size_t n) const {
  return std::min(n - 1, std::size_t(std::lround(firstPosition(axis) + double(l) * step[axis])));
}

SubLattice subLattice(std::span<const std::size_t> dims, std::size_t maxPerAxis, std::size_t maxPoints) {
  if (maxPerAxis < 2) throw InvalidArgument("maxPerAxis: a lattice needs at least 2 points per axis");
  SubLattice v;
  v.dims.assign(dims.begin(), dims.end());
  v.step.assign(dims.size(), 1.0);
  std::size_t longest = 1, total = 1;
  for (std::size_t n : dims) longest = std::max(longest, n), total *= std::max<std::size_t>(n, 1);
  // One factor for every axis: the lattice keeps the data's aspect ratio.
  double factor = std::min(1.0, double(maxPerAxis) / double(longest));
  const std::size_t rank = std::size_t(std::count_if(dims.begin(), dims.end(), [](std::size_t n) { return n > 1; }));
  if (maxPoints > 0 && total > maxPoints && rank > 0)
    factor = std::min(factor, std::pow(double(maxPoints) / double(total), 1.0 / double(rank)));
  if (factor >= 1.0) return v;
  for (std::size_t a = 0; a < dims.size(); ++a)
    if (dims[a] > 1) setAxis(v, a, dims[a], factor);
  return v;
}

SubLattice windowLattice(std::span<const std::size_t> dims, std::span<const double> lo, std::span<const double> hi,
                         std::size_t maxPerAxis) {
  if (maxPerAxis < 2) throw InvalidArgument("maxPerAxis: a lattice needs at least 2 points per axis");
  if (lo.size() != dims.size() || hi.size() != dims.size())
    throw InvalidArgument("window: " + std::to_string(lo.size()) + " and " + std::to_string(hi.size()) +
                          " bounds for a grid of rank " + std::to_string(dims.size()));
  SubLattice v;
  v.dims.assign(dims.begin(), dims.end());
  v.step.assign(dims.size(), 1.0);
  v.first.assign(dims.size(), 0.0);
  std::vector<std::size_t> begin(dims.size(), 0), samples(dims.size(), 1);
  std::size_t longest = 1;
  for (std::size_t a = 0; a < dims.size(); ++a) {
    const std::string axis = "window: axis " + std::to_string(a);
    if (!std::isfinite(lo[a]) || !std::isfinite(hi[a])) throw InvalidArgument(axis + ": the bounds must be finite");
    if (lo[a] > hi[a]) throw InvalidArgument(axis + ": the first bound is above the second");
    if (dims[a] < 2) continue;
    const double last = double(dims[a] - 1);
    auto b = std::size_t(std::floor(std::clamp(lo[a], 0.0, last)));
    auto e = std::size_t(std::ceil(std::clamp(hi[a], 0.0, last)));
    if (e == b) { // at least one sample wide
      if (e + 1 < dims[a]) ++e;
      else --b;
    }
    begin[a] = b;
    samples[a] = e - b + 1;
    longest = std::max(longest, samples[a]);
  }
  const double factor = std::min(1.0, double(maxPerAxis) / double(longest)); // one factor: the aspect ratio kept
  for (std::size_t a = 0; a < dims.size(); ++a) {
    if (dims[a] < 2) continue;
    setAxis(v, a, samples[a], factor);
    v.first[a] = double(begin[a]);
  }
  return v;
}

void scaleSampleGeometry(Grid& g, const std::vector<double>& step) {
  for (std::size_t a = 0; a < g.spacing.size() && a < step.size(); ++a) g.spacing[a] *= step[a];
  if (g.geo && step.size() >= 2) {
    // Pixel (i, j)'s centre is gt0 + (i + ½)·gt1 + (j + ½)·gt2: keep pixel 0's centre in place.
    auto& gt = g.geo->geoTransform;
    const double cx = gt[0] + 0.5 * (gt[1] + gt[2]), cy = gt[3] + 0.5 * (gt[4] + gt[5]);
    gt[1] *= step[0], gt[4] *= step[0];
    gt[2] *= step[1], gt[5] *= step[1];
    gt[0] = cx - 0.5 * (gt[1] + gt[2]);
    gt[3] = cy - 0.5 * (gt[4] + gt[5]);
  }
  if (g.medical)
    for (auto& row : g.medical->srow)
      for (std::size_t c = 0; c < 3 && c < step.size(); ++c) row[c] *= step[c];
}

void placeOnSubLattice(Grid& g, const SubLattice& lattice) {
  const std::vector<double>& f = lattice.first;
  if (std::any_of(f.begin(), f.end(), [](double x) { return x != 0.0; })) {
    auto at = [&](std::size_t a) { return a < f.size() ? f[a] : 0.0; };
    for (std::size_t a = 0; a < g.origin.size(); ++a)
      g.origin[a] += at(a) * (a < g.spacing.size() ? g.spacing[a] : 1.0);
    if (g.geo) {
      auto& gt = g.geo->geoTransform;
      gt[0] += at(0) * gt[1] + at(1) * gt[2];
      gt[3] += at(0) * gt[4] + at(1) * gt[5];
    }
    if (g.medical) {
      MedicalGeometry& m = g.medical.value();
      for (auto& row : m.srow) row[3] += row[0] * at(0) + row[1] * at(1) + row[2] * at(2);
      const auto R = m.qformRotation(); // world = R · (pixdim · index, k times qfac) + qoffset
      const auto spacing = [&](std::size_t k) { return k < g.spacing.size() ? g.spacing[k] : 1.0; };
      const double p[3] = {at(0) * spacing(0), at(1) * spacing(1), (m.qfac < 0 ? -1.0 : 1.0) * at(2) * spacing(2)};
      double* offset[3] = {&m.qoffsetX, &m.qoffsetY, &m.qoffsetZ};
      for (int r = 0; r < 3; ++r) *offset[r] += R[r][0] * p[0] + R[r][1] * p[1] + R[r][2] * p[2];
    }
  }
  scaleSampleGeometry(g, lattice.step);
}

} // namespace splinewave::grid
