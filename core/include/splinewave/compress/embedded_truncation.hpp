// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Rate control of bit-plane streams by truncation (coder 2, codec/bitplane_coder.hpp): the
/// passes of all channels in one global embedded order — bit-plane n from the top down; within a
/// plane the sorting passes of the channels coarse → fine, then their refinement passes — so
/// that a cut at any byte budget keeps the passes that lower the error most per byte first
/// (eq. (8)'s band weights make an integer step cost the same L2 error in every band, so equal
/// planes are worth the same everywhere, as in SPECK's whole-image bit-plane order). A cut inside
/// a pass keeps its first bytes (a true prefix of the channel's segment). Every channel stays an
/// independent segment.
#include "splinewave/codec/bitplane_coder.hpp"
#include "splinewave/codec/channel_coding.hpp"
#include "splinewave/wavelet/pyramid.hpp"

#include <cstdint>
#include <vector>

namespace splinewave::compress {

/// The channels of one quantisation, coded lazily in the global pass order.
class EmbeddedChannels {
public:
  /// \p channels: the quantised channels (Fig. 7 order) of \p layout.
  EmbeddedChannels(const std::vector<std::vector<std::int32_t>>& channels, const wavelet::PyramidLayout& layout);

  /// Codes passes in the global order until more than \p maxBytes are coded or the estimated
  /// remaining distortion (Σ (v − reconstruction)², integer units²) is at most \p minDistortion,
  /// finishing the plane it is in; or until every pass is coded.
  void codeUntil(std::uint64_t maxBytes, double minDistortion);
  /// Bytes of all passes coded so far (the largest useful budget).
  std::uint64_t codedBytes() const;
  /// Estimated distortion (integer units²) of the cut at \p budget bytes (linear inside a pass).
  double distortionAt(std::uint64_t budget) const;
  /// Smallest budget whose estimated distortion is at most \p distortion (codedBytes() if none).
  std::uint64_t budgetFor(double distortion) const;
  /// The segments and pass index of the cut at \p budget bytes (at most codedBytes()): each
  /// channel keeps its passes in the global order up to the budget, the pass the budget ends in
  /// keeps its first bytes. More passes may be coded afterwards.
  codec::EncodedChannels cut(std::uint64_t budget) const;

private:
  struct Step {
    std::size_t channel;
    std::uint64_t bytes;   ///< the pass's bytes
    double drop;           ///< its distortion decrease
  };
  std::vector<codec::BitplaneEncoder> m_encoders;
  std::vector<std::pair<std::size_t, std::size_t>> m_order; ///< (channel, pass), global order
  std::size_t m_next = 0;                                  ///< next entry of m_order to code
  std::vector<Step> m_steps;                               ///< coded entries
  std::vector<std::uint64_t> m_lastEnd;                    ///< per channel, end of its last coded pass
  double m_energy = 0;
  std::vector<int> m_top;
};

} // namespace splinewave::compress
