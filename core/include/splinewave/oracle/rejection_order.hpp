// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The output of every oracle (paper §2.2): the order in which detail coefficients are rejected
/// (set to zero), with the exact squared L2 error after each rejection. A caller picks a prefix
/// afterwards — by kept count, by error bound or by PSNR — without rerunning the oracle; for the
/// greedy oracle a prefix of the sequence is the greedy result for that count.
#include "splinewave/wavelet/pyramid.hpp"

#include <cstddef>
#include <vector>

namespace splinewave::oracle {

struct RejectionOrder {
  /// Fig. 7 flat indices (channel_layout.hpp) of rejected coefficients, in rejection order. Only
  /// detail coefficients (channel ≥ 1) ever appear; scaling coefficients are always kept.
  std::vector<std::size_t> flat;
  /// cumulativeError[t] = ‖f − f_t‖²_{L2([0,1]^D)} after rejecting flat[0 … t] (same length as
  /// flat). Exact up to rounding (eq. 6), not an estimate. Not necessarily monotone: a
  /// rejection can lower the error when it cancels a correlated earlier one.
  std::vector<double> cumulativeError;

  std::size_t size() const { return flat.size(); }
};

/// Number of rejections (a prefix length of \p order) that leaves \p keepCount of
/// \p totalCoefficients coefficients (scaling + details) nonzero-eligible: totalCoefficients −
/// keepCount, clamped to [0, order.size()]. A keepCount below the number of never-rejected
/// coefficients gives order.size().
std::size_t rejectionsForCount(const RejectionOrder& order, std::size_t keepCount, std::size_t totalCoefficients);

/// The largest prefix length t whose squared L2 error is ≤ \p maxSquaredL2 (t = 0 means reject
/// nothing, always allowed). Later prefixes can only be chosen if their own error is within the
/// bound, so the result is the most compressive prefix meeting the bound.
std::size_t rejectionsForError(const RejectionOrder& order, double maxSquaredL2);

/// The largest prefix whose PSNR = 10 log10(peak² / E) is ≥ \p psnrDb, with E the squared L2
/// error over the unit (padded) domain [0,1]^D, i.e. the mean squared error of the continuous
/// function, which approximates the per-sample MSE. \p peak is 1 for data normalised to [0,1].
std::size_t rejectionsForPsnr(const RejectionOrder& order, double psnrDb, double peak = 1.0);

/// Sets the first \p count coefficients of \p order to zero in \p pyramid
/// (count ≤ order.size()).
void applyRejections(wavelet::Pyramid& pyramid, const RejectionOrder& order, std::size_t count);

/// Exact squared L2 error after each prefix of an arbitrary rejection sequence \p flat (distinct
/// detail flat indices) of \p pyramid, by eq. (7) with band-local Gram updates: O(Σ neighbours).
std::vector<double> cumulativeErrorOf(const wavelet::Pyramid& pyramid, const std::vector<std::size_t>& flat);

} // namespace splinewave::oracle
