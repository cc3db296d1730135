// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The per-level operators of the semiorthogonal B-spline wavelet transform (paper §2.1, eqs. 1–4,
/// Fig. 3; DESIGN.md "Mathematical contract").
///
/// Level convention (used everywhere in Splinewave): j = 0 is the coarsest level, j = M the
/// finest; level j has n_j = n_0 · 2^j uniform intervals. The paper counts m = M − j.
/// V_j is spanned by the clamped B-splines φ_{j,i} of order k (dimension n_j + k − 1),
/// W_j = V_{j+1} ⊖ V_j by the wavelets ψ_{j,i} (dimension n_j).
///
/// LevelOperators(k, n_j) holds, as banded matrices:
///  - P  ((n_{j+1}+k−1) × (n_j+k−1)): φ_j in the basis of φ_{j+1}, by knot insertion;
///  - Q  ((n_{j+1}+k−1) × n_j): ψ_j in the basis of φ_{j+1}; its columns span the null space of
///    Pᵀ Φ_{j+1} with minimal support. Interior columns are translates of the Chui–Wang wavelet
///    with 3k − 1 nonzeros; the k − 1 boundary wavelets at each end (Quak–Weyrich) have supports
///    [0, (k+i)/n_j], i = 0 … k − 2, and their mirror images. Each column is scaled so that
///    ‖ψ_{j,i}‖²_{L2} = 1 / n_{j+1} and its largest entry is positive.
///    For n_j < 2k − 1 (no interior wavelet fits) Q is an orthonormal basis of that null space.
///  - Φ_j, Φ_{j+1}, Ψ_j = Qᵀ Φ_{j+1} Q: Gram matrices, exact (Gauss–Legendre, k nodes per
///    interval), with banded Cholesky factors of Φ_j and Ψ_j;
///  - PtPhi = Pᵀ Φ_{j+1} and QtPhi = Qᵀ Φ_{j+1}, so that one level of decomposition is
///    c_j = Φ_j⁻¹ PtPhi c_{j+1}, d_j = Ψ_j⁻¹ QtPhi c_{j+1}, and reconstruction c_{j+1} = P c_j + Q d_j.
#include "splinewave/wavelet/banded.hpp"

#include <memory>

namespace splinewave::wavelet {

/// Gram matrix ⟨φ_i, φ_l⟩ of the clamped order-k basis with n intervals (exact).
BandedRows gramMatrix(int order, std::size_t intervals);

/// Two-scale (refinement) matrix of the order-k basis from n to 2n intervals, by knot insertion.
BandedRows refinementMatrix(int order, std::size_t intervals);

/// Gauss–Legendre nodes on [−1, 1] and weights for \p points nodes (exact for degree 2·points−1).
void gaussLegendre(int points, std::vector<double>& nodes, std::vector<double>& weights);

struct LevelOperators {
  int order = 0;
  std::size_t coarseIntervals = 0; ///< n_j
  BandedRows p, q, phiCoarse, phiFine, psi, ptPhi, qtPhi;
  BandedCholesky phiCoarseFactor, psiFactor;

  std::size_t coarseSize() const { return coarseIntervals + std::size_t(order) - 1; }
  std::size_t detailSize() const { return coarseIntervals; }
  std::size_t fineSize() const { return 2 * coarseIntervals + std::size_t(order) - 1; }
};

/// The part of LevelOperators that reconstruction (c_{j+1} = P c_j + Q d_j) needs, with the
/// two matrices the construction of Q rests on. Its members equal LevelOperators' bit for bit
/// (LevelOperators is built from it), so a decoder need not build Φ_j, Ψ_j, QtPhi or the
/// Cholesky factors.
struct SynthesisOperators {
  int order = 0;
  std::size_t coarseIntervals = 0; ///< n_j
  BandedRows p, q, phiFine, ptPhi;

  std::size_t coarseSize() const { return coarseIntervals + std::size_t(order) - 1; }
  std::size_t detailSize() const { return coarseIntervals; }
  std::size_t fineSize() const { return 2 * coarseIntervals + std::size_t(order) - 1; }
};

/// Builds P, Φ_{j+1}, PtPhi and Q for order \p order and n_j = \p coarseIntervals. The result
/// is not cached (the Gram matrix it starts from is taken from cachedGram()).
SynthesisOperators buildSynthesisOperators(int order, std::size_t coarseIntervals);

/// Builds the operators for order \p order and n_j = \p coarseIntervals. The result is not
/// cached (the Gram matrices are taken from cachedGram()).
LevelOperators buildLevelOperators(int order, std::size_t coarseIntervals);

/// The synthesis operators for (order, n_j), built once per process and cached (thread-safe);
/// levelOperators() builds on the same cache entry.
std::shared_ptr<const SynthesisOperators> synthesisOperators(int order, std::size_t coarseIntervals);

/// The operators for (order, n_j), built once per process and cached (thread-safe).
std::shared_ptr<const LevelOperators> levelOperators(int order, std::size_t coarseIntervals);

/// Gram matrix Φ of the level with n intervals, cached like levelOperators.
std::shared_ptr<const BandedRows> cachedGram(int order, std::size_t intervals);

} // namespace splinewave::wavelet
