// SPDX-License-Identifier: AGPL-3.0-or-later
// Magnitude oracle (paper §2.2, first paragraph): the L2-optimal rule of orthogonal settings —
// reject coefficients in ascending order of |d_i|·‖ψ_i‖ (weighted: w_i d_i² ‖ψ_i‖²). In the
// semiorthogonal setting it is only a baseline; its exact error follows from eq. (7).
#include "splinewave/oracle/coefficient_bands.hpp"
#include "splinewave/oracle/greedy_oracle.hpp"
#include "splinewave/wavelet/channel_layout.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

namespace splinewave::oracle {

RejectionOrder magnitudeOrder(const wavelet::Pyramid& pyramid, const Weights* local) {
  const CoefficientBands bands(pyramid.layout);
  const std::vector<double> d = wavelet::ChannelLayout(pyramid.layout).flatten(pyramid);
  const std::size_t begin = bands.detailBegin(), total = d.size();
  assert(!local || local->size() == total);
  const std::vector<double> diag = bands.gramDiagonal();
  std::vector<std::pair<double, std::size_t>> keyed;
  keyed.reserve(total - begin);
  for (std::size_t i = begin; i < total; ++i)
    keyed.emplace_back(d[i] * d[i] * diag[i] * (local ? (*local)[i] : 1.0), i);
  std::sort(keyed.begin(), keyed.end());
  RejectionOrder out;
  out.flat.reserve(keyed.size());
  for (const auto& k : keyed) out.flat.push_back(k.second);
  out.cumulativeError = cumulativeErrorOf(pyramid, out.flat);
  return out;
}

} // namespace splinewave::oracle
