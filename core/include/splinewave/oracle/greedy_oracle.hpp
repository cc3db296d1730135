// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Global oracles (paper §2.2, eqs. 5–7): rank the detail coefficients of a pyramid for
/// rejection. All return a RejectionOrder over every detail coefficient (rejection_order.hpp);
/// callers choose how many to reject afterwards.
#include "splinewave/oracle/local_oracle.hpp"
#include "splinewave/oracle/rejection_order.hpp"
#include "splinewave/wavelet/pyramid.hpp"

namespace splinewave::oracle {

/// The semiorthogonal greedy L2 oracle, "lazy greedy" variant, in O(N log N + N·B) time
/// (B = band neighbours per coefficient, ≤ (4k − 3)^D) rather than the paper's O(N²).
///
/// With R the set rejected so far and h = G d_R (G the block-diagonal Kronecker Gram of the
/// details), rejecting i adds exactly ΔE_i = d_i² G_ii + 2 d_i h_i to the squared L2 error
/// (eq. 7). The oracle repeatedly rejects the coefficient with the smallest ranking score
/// w_i·ΔE_i (w_i from \p local, else 1) and then updates h at i's band neighbours only.
/// Exact zeros (ΔE = 0 whatever R is) come first, in flat order.
///
/// Lazy greedy: the scores sit in a priority queue and are not refreshed when h changes. The
/// popped entry's score is recomputed exactly; if it is still ≤ the smallest remaining stored
/// score it is rejected, otherwise it is pushed back with its new score. Scores that *decreased*
/// since they were stored (possible: ΔE can fall when a correlated neighbour was rejected) are
/// noticed only when they reach the top, so the order can differ from the exact greedy order.
/// The error bookkeeping is unaffected: cumulativeError is always the exact error of the prefix
/// (sum of exact increments). Ranking keys keep ~20 significant bits (ties → lower flat index).
///
/// \param pyramid any rank ≥ 1, any order; \param local optional weights (same layout).
RejectionOrder greedyOrder(const wavelet::Pyramid& pyramid, const Weights* local = nullptr);

/// The orthogonal-setting rule: all detail coefficients sorted ascending by
/// w_i · d_i² ‖ψ_i‖² (‖ψ_i‖² = G_ii; with w ≡ 1 the same order as |d_i|·‖ψ_i‖), ties by flat index,
/// with the exact cumulative error of that order.
RejectionOrder magnitudeOrder(const wavelet::Pyramid& pyramid, const Weights* local = nullptr);

/// Rejects nothing (empty order): lossless up to quantisation.
RejectionOrder noneOrder(const wavelet::Pyramid& pyramid, const Weights* local = nullptr);

} // namespace splinewave::oracle
