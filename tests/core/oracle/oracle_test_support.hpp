// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Test data and measurements shared by the oracle tests.
#include "splinewave/oracle/rejection_order.hpp"
#include "splinewave/wavelet/channel_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace splinewave::oracle::testing {

/// Deterministic uniform numbers in [−1, 1) (same on every platform).
class Lcg {
public:
  explicit Lcg(std::uint64_t seed) : m_state(seed * 6364136223846793005ULL + 1442695040888963407ULL) {}
  double next() {
    m_state = m_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(m_state >> 11) / double(1ULL << 52) - 1.0;
  }

private:
  std::uint64_t m_state;
};

/// Smooth field plus uniform noise of amplitude \p noise, in [0, 1]-ish, dims axis 0 fastest.
inline grid::NdArray smoothNoisyField(const std::vector<std::size_t>& dims, double noise, std::uint64_t seed = 7) {
  grid::NdArray a(dims);
  Lcg rng(seed);
  std::vector<std::size_t> idx(dims.size(), 0);
  for (std::size_t t = 0; t < a.size(); ++t) {
    double v = 0.5;
    for (std::size_t ax = 0; ax < dims.size(); ++ax) {
      const double u = double(idx[ax]) / double(dims[ax] - 1);
      v += 0.2 * std::sin(3.0 * u + 1.3 * double(ax)) * std::cos(5.0 * u * u);
    }
    a.data[t] = v + noise * rng.next();
    for (std::size_t ax = 0; ax < dims.size(); ++ax) {
      if (++idx[ax] < dims[ax]) break;
      idx[ax] = 0;
    }
  }
  return a;
}

/// ‖original − kept‖²_{L2} after rejecting the first \p count entries of \p order, measured with
/// channelEnergies (eq. 5) of the difference pyramid (only the rejected coefficients).
inline double measuredError(const wavelet::Pyramid& pyramid, const RejectionOrder& order, std::size_t count) {
  const wavelet::ChannelLayout layout(pyramid.layout);
  const std::vector<double> flat = layout.flatten(pyramid);
  std::vector<double> diff(flat.size(), 0.0);
  for (std::size_t t = 0; t < count; ++t) diff[order.flat[t]] = flat[order.flat[t]];
  const auto energies = wavelet::channelEnergies(layout.unflatten(diff));
  return std::accumulate(energies.begin(), energies.end(), 0.0);
}

/// Samples scaled linearly to [0, 1].
inline void normaliseToUnit(std::vector<double>& v) {
  double lo = v[0], hi = v[0];
  for (double x : v) lo = std::min(lo, x), hi = std::max(hi, x);
  const double scale = hi > lo ? 1.0 / (hi - lo) : 1.0;
  for (double& x : v) x = (x - lo) * scale;
}

} // namespace splinewave::oracle::testing
