// SPDX-License-Identifier: AGPL-3.0-or-later
// Rejection orders (paper §2.2): prefix selection by count, L2 bound (eq. 6) or PSNR, applying a
// prefix, and the exact cumulative error of any order by the conditional increments of eq. (7).
#include "splinewave/oracle/rejection_order.hpp"

#include "splinewave/oracle/coefficient_bands.hpp"
#include "splinewave/wavelet/channel_layout.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace splinewave::oracle {

std::size_t rejectionsForCount(const RejectionOrder& order, std::size_t keepCount, std::size_t totalCoefficients) {
  if (keepCount >= totalCoefficients) return 0;
  return std::min(order.size(), totalCoefficients - keepCount);
}

std::size_t rejectionsForError(const RejectionOrder& order, double maxSquaredL2) {
  for (std::size_t t = order.size(); t > 0; --t)
    if (order.cumulativeError[t - 1] <= maxSquaredL2) return t;
  return 0;
}

std::size_t rejectionsForPsnr(const RejectionOrder& order, double psnrDb, double peak) {
  return rejectionsForError(order, peak * peak * std::pow(10.0, -psnrDb / 10.0));
}

void applyRejections(wavelet::Pyramid& pyramid, const RejectionOrder& order, std::size_t count) {
  assert(count <= order.size());
  const CoefficientBands bands(pyramid.layout);
  std::vector<std::size_t> index(bands.rank());
  for (std::size_t t = 0; t < count; ++t) {
    const std::size_t flat = order.flat[t];
    const auto& band = bands.bands()[bands.locate(flat, index.data())];
    pyramid.details[std::size_t(band.level)][band.band - 1].data[flat - band.begin] = 0.0;
  }
}

std::vector<double> cumulativeErrorOf(const wavelet::Pyramid& pyramid, const std::vector<std::size_t>& flat) {
  const CoefficientBands bands(pyramid.layout);
  const std::vector<double> d = wavelet::ChannelLayout(pyramid.layout).flatten(pyramid);
  std::vector<double> h(d.size(), 0.0);
  std::vector<double> out;
  out.reserve(flat.size());
  // Neumaier-compensated running sum of the exact increments d_i (d_i G_ii + 2 h_i).
  double sum = 0.0, comp = 0.0;
  constexpr std::size_t kAhead = 2; // prefetch distance, in updates
  for (std::size_t t = 0; t < flat.size(); ++t) {
    const std::size_t i = flat[t];
    assert(i >= bands.detailBegin() && i < d.size());
    if (t + kAhead < flat.size()) bands.prefetchGramColumn(flat[t + kAhead], h.data());
    const double di = d[i];
    if (di != 0.0) {
      const double hi = h[i];
      const double gii = bands.addGramColumn(i, di, h.data());
      const double inc = di * (di * gii + 2.0 * hi);
      const double t = sum + inc;
      comp += std::abs(sum) >= std::abs(inc) ? (sum - t) + inc : (inc - t) + sum;
      sum = t;
    }
    out.push_back(sum + comp);
  }
  return out;
}

} // namespace splinewave::oracle
