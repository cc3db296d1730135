// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Local oracles (paper §2.3, "electronic magnifying glass"): per-coefficient weights that make
/// the global oracle keep coefficients whose basis functions matter inside regions of interest.
///
/// A region is a solid ellipse / ellipsoid in sample-index coordinates. A coefficient's weight is
///   w = 1 + (strength − 1) · exp(−dist² / (2 falloff²)),
/// where dist is the Euclidean distance, in sample units, between the coefficient's basis
/// function support box and the solid region (support-aware: a support box that reaches into the
/// region gives dist = 0, hence w = strength, even if the function's centre is outside). With
/// several regions the largest weight wins. falloff = 0 is a hard edge (w = 1 outside).
/// The greedy oracle multiplies its ranking scores (not its error bookkeeping) by w.
#include "splinewave/wavelet/pyramid.hpp"

#include <cstddef>
#include <vector>

namespace splinewave::oracle {

struct Region {
  std::vector<double> center;   ///< sample-index coordinates, size D
  std::vector<double> semiAxes; ///< > 0, sample units, size D (along the rotated axes)
  /// Orientation: empty = axis-aligned; 2-D: one angle in radians (counter-clockwise from
  /// axis 0 towards axis 1); 3-D: Euler angles z-y-x (R = Rz(r[0])·Ry(r[1])·Rx(r[2])).
  /// Semi-axis i lies along column i of R.
  std::vector<double> rotation;
  double falloff = 0.0;    ///< Gaussian σ in sample units beyond the boundary (0: hard edge)
  double strength = 1e6;   ///< weight inside (≥ 1)
};

/// Support boxes of the basis functions of every coefficient, in sample-index coordinates
/// (x = u · n_M; the padded domain is [0, n_M] per axis). Scaling function i of level j: knots
/// [t_i, t_{i+k}], t_i = clamp((i − k + 1)/n_j, 0, 1). Wavelet m of level j: the union of the
/// supports of the level-(j+1) scaling functions in the nonzero range of column m of Q_j.
class SupportBoxes {
public:
  SupportBoxes(const wavelet::PyramidLayout& layout, const std::vector<std::size_t>& finestIntervals);
  /// Box [lo[a], hi[a]] (arrays of size D) of the coefficient at Fig. 7 flat index \p flat.
  void box(std::size_t flat, double* lo, double* hi) const;

  /// Per axis interval of scaling function i (wavelet = false) or wavelet i (true) of level j;
  /// level −1 is not used: the coarse channel uses level 0 scaling functions.
  struct Interval {
    double lo, hi;
  };
  const std::vector<Interval>& axisIntervals(std::size_t axis, int level, bool wavelet) const;

private:
  wavelet::PyramidLayout m_layout;
  std::vector<std::size_t> m_bandBegins;  ///< flat start of each (level, band), Fig. 7 order
  std::vector<std::vector<std::vector<Interval>>> m_scaling, m_wavelet; ///< [axis][level][i]
  std::size_t m_coarseCount = 0;
};

/// Euclidean distance (sample units) between the box [lo, hi] and the solid region; 0 if they
/// intersect. Exact intersection test (box-constrained least squares in the region's normalised
/// frame); the distance itself by alternating projections, to ~1e-6 sample units.
double distanceToRegion(const Region& region, const double* lo, const double* hi);

/// Per-coefficient weights of a local oracle, indexed by Fig. 7 flat index (coarse entries are 1
/// and unused: scaling coefficients are always kept).
class Weights {
public:
  Weights() = default;
  /// Weights of every coefficient of \p layout for \p regions (each with center/semiAxes of size
  /// D, rotation of size 0, or 1 for D = 2, or 3 for D = 3). \p finestIntervals is
  /// plan.finestIntervals(). Throws splinewave::InvalidArgument for malformed regions.
  Weights(const wavelet::PyramidLayout& layout, const std::vector<std::size_t>& finestIntervals,
          const std::vector<Region>& regions);

  std::size_t size() const { return m_values.size(); }
  double operator[](std::size_t flat) const { return m_values[flat]; }
  const std::vector<double>& values() const { return m_values; }

private:
  std::vector<double> m_values;
};

} // namespace splinewave::oracle
