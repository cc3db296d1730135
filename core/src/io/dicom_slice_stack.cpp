// SPDX-License-Identifier: AGPL-3.0-or-later
// Slice ordering and spacing checks of a DICOM series (see dicom_slice_stack.hpp).
#include "splinewave/io/dicom_slice_stack.hpp"

#include "splinewave/error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace splinewave::io {

namespace {

std::string slice(const DicomSlice& s) {
  std::ostringstream o;
  o << s.file;
  if (s.frame > 0) o << " frame " << s.frame + 1;
  return o.str();
}

std::string mm(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v << " mm";
  return o.str();
}

} // namespace

SliceStack stackSlices(const std::string& where, const std::vector<DicomSlice>& slices,
                       const std::array<double, 3>& r, const std::array<double, 3>& c, double singleSliceSpacing) {
  SliceStack stack;
  if (slices.empty()) throw FileError(where, "no slices");
  std::array<double, 3> n{r[1] * c[2] - r[2] * c[1], r[2] * c[0] - r[0] * c[2], r[0] * c[1] - r[1] * c[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0.5)) throw FileError(where, "ImageOrientationPatient (0020,0037): row and column directions are parallel");
  for (double& x : n) x /= len;
  stack.normal = n;
  std::vector<double> d(slices.size());
  for (std::size_t i = 0; i < slices.size(); ++i)
    d[i] = slices[i].position[0] * n[0] + slices[i].position[1] * n[1] + slices[i].position[2] * n[2];
  stack.order.resize(slices.size());
  std::iota(stack.order.begin(), stack.order.end(), std::size_t(0));
  std::stable_sort(stack.order.begin(), stack.order.end(), [&](std::size_t a, std::size_t b) { return d[a] < d[b]; });
  if (slices.size() == 1) {
    stack.spacing = singleSliceSpacing > 0 ? singleSliceSpacing : 1.0;
    return stack;
  }
  std::vector<double> gaps(slices.size() - 1);
  for (std::size_t k = 0; k + 1 < slices.size(); ++k) gaps[k] = d[stack.order[k + 1]] - d[stack.order[k]];
  const double largest = *std::max_element(gaps.begin(), gaps.end());
  for (std::size_t k = 0; k < gaps.size(); ++k)
    if (gaps[k] <= 1e-4 * std::max(largest, 1.0))
      throw FileError(where, "two slices at the same position " + mm(d[stack.order[k]]) + " along the normal: " +
                                 slice(slices[stack.order[k]]) + " and " + slice(slices[stack.order[k + 1]]));
  std::vector<double> sorted = gaps; // the usual spacing: the median gap
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
  const double usual = sorted[sorted.size() / 2];
  const double tolerance = 0.01 * usual;
  for (std::size_t k = 0; k < gaps.size(); ++k) {
    if (std::fabs(gaps[k] - usual) <= tolerance) continue;
    const DicomSlice& a = slices[stack.order[k]];
    const DicomSlice& b = slices[stack.order[k + 1]];
    const double ratio = gaps[k] / usual;
    const double whole = std::round(ratio);
    if (whole >= 2 && std::fabs(ratio - whole) * usual <= tolerance) {
      const auto missing = static_cast<long long>(whole) - 1;
      throw FileError(where, "missing slice" + std::string(missing > 1 ? "s" : "") + ": a gap of " + mm(gaps[k]) +
                                 " between " + slice(a) + " (at " + mm(d[stack.order[k]]) + ") and " + slice(b) +
                                 " (at " + mm(d[stack.order[k + 1]]) + ") where the other slices are " +
                                 mm(usual) + " apart (" + std::to_string(missing) + " slice" +
                                 (missing > 1 ? "s" : "") + " missing)");
    }
    throw FileError(where, "unequal slice spacing: " + mm(gaps[k]) + " between " + slice(a) + " and " + slice(b) +
                               ", but " + mm(usual) + " elsewhere; the slices do not form a uniform grid");
  }
  stack.spacing = std::accumulate(gaps.begin(), gaps.end(), 0.0) / double(gaps.size());
  // Every slice on the line first + t·n: otherwise the stack is tilted or sheared.
  const DicomSlice& first = slices[stack.order[0]];
  for (std::size_t k = 1; k < slices.size(); ++k) {
    const DicomSlice& s = slices[stack.order[k]];
    std::array<double, 3> off{};
    const double t = d[stack.order[k]] - d[stack.order[0]];
    for (int i = 0; i < 3; ++i) off[i] = s.position[i] - first.position[i] - t * n[i];
    const double dist = std::sqrt(off[0] * off[0] + off[1] * off[1] + off[2] * off[2]);
    if (dist > 0.01 * stack.spacing)
      throw FileError(where, "slices not stacked along their normal: " + slice(s) + " is " + mm(dist) +
                                 " off the line through " + slice(first) + " (a tilted gantry or sheared series)");
  }
  return stack;
}

} // namespace splinewave::io
