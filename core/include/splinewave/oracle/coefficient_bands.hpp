// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The detail sub-bands of a pyramid as seen by the oracles (paper §2.2, eqs. 5–7): where each
/// band sits in the Fig. 7 flat vector (channel_layout.hpp), its dims, and its Gram matrix
/// G_band = ⊗_a G_a with G_a = Ψ_j on wavelet axes and Φ_j on scaling axes (operators.hpp).
/// Different bands and levels are L2-orthogonal, so the Gram of all detail coefficients is block
/// diagonal with these Kronecker blocks, and column i of it has nonzeros only at i's "band
/// neighbours" (per axis the band of the banded G_a). This class gives the diagonal and adds
/// scaled Gram columns in O(Π_a bandwidth_a), which is all the greedy oracle needs.
#include "splinewave/wavelet/operators.hpp"
#include "splinewave/wavelet/pyramid.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace splinewave::oracle {

class CoefficientBands {
public:
  /// One detail sub-band: level j, band bitmask b (1 … 2^D − 1), flat range [begin, begin + size).
  struct Band {
    int level = 0;
    std::size_t band = 0;
    std::size_t begin = 0, size = 0;
    std::vector<std::size_t> dims;              ///< n_j on wavelet axes, n_j + k − 1 on scaling axes
    std::vector<const wavelet::BandedRows*> gram; ///< per axis Ψ_j or Φ_j (owned by the operators)
  };

  /// Bands of \p layout in Fig. 7 order (levels coarse → fine, bands in increasing bitmask order).
  explicit CoefficientBands(const wavelet::PyramidLayout& layout);

  const wavelet::PyramidLayout& layout() const { return m_layout; }
  std::size_t rank() const { return m_layout.rank(); }
  /// First flat index of the detail channels (= number of coarse scaling coefficients).
  std::size_t detailBegin() const { return m_detailBegin; }
  /// Total number of coefficients (flat vector length).
  std::size_t size() const { return m_size; }
  const std::vector<Band>& bands() const { return m_bands; }

  /// Index into bands() of the band holding detail coefficient \p flat (≥ detailBegin()), and
  /// its multi-index within the band (size rank()) written to \p index.
  std::size_t locate(std::size_t flat, std::size_t* index) const;

  /// G_ii = ‖basis function of coefficient i‖²_{L2}, for every flat index (0 for the coarse
  /// channel entries, which the oracles never reject).
  std::vector<double> gramDiagonal() const;

  /// h[l] += scale · G_{l,i} for every band neighbour l of detail coefficient \p flat
  /// (including l = i); \p h is indexed by flat index. Returns G_ii.
  double addGramColumn(std::size_t flat, double scale, double* h) const;

  /// Issues cache prefetches for the entries of \p h that addGramColumn(flat, ·, h) will touch
  /// (a hint only; lets the caller overlap the memory traffic of the next update with this one).
  void prefetchGramColumn(std::size_t flat, const double* h) const;

private:
  wavelet::PyramidLayout m_layout;
  std::vector<std::shared_ptr<const wavelet::LevelOperators>> m_ops; ///< keeps the Gram matrices alive
  std::vector<Band> m_bands;
  std::vector<std::size_t> m_bandBegins;
  std::size_t m_detailBegin = 0, m_size = 0;
};

} // namespace splinewave::oracle
