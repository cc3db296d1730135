// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The 1-D coefficient vector of Fig. 7 (paper §3.2): channel 0 holds the coarsest scaling
/// coefficients, channel j + 1 (j = 0 … M − 1) the 2^D − 1 detail sub-bands of level j, bands in
/// increasing bitmask order (pyramid.hpp), each band in its array order (axis 0 fastest).
/// A coefficient's flat index is its position in that vector.
#include "splinewave/wavelet/pyramid.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace splinewave::wavelet {

/// Where each channel and band starts in the flat vector.
class ChannelLayout {
public:
  explicit ChannelLayout(const PyramidLayout& layout);

  const PyramidLayout& pyramid() const { return m_layout; }
  /// Number of channels, M + 1.
  std::size_t channelCount() const { return m_channelStart.size() - 1; }
  /// Flat index range [channelBegin(c), channelEnd(c)) of channel c.
  std::size_t channelBegin(std::size_t c) const { return m_channelStart[c]; }
  std::size_t channelEnd(std::size_t c) const { return m_channelStart[c + 1]; }
  /// Total number of coefficients.
  std::size_t size() const { return m_channelStart.back(); }
  /// Flat index of element 0 of band b (1-based bitmask) of level j.
  std::size_t bandBegin(int level, std::size_t band) const {
    return m_bandStart[std::size_t(level)][band - 1];
  }

  /// Identifies a flat index: channel, level (−1 for channel 0), band (0 for channel 0), and the
  /// multi-index within the band or coarse array.
  struct Location {
    std::size_t channel = 0;
    int level = -1;
    std::size_t band = 0;
    std::vector<std::size_t> index;
  };
  Location locate(std::size_t flat) const;

  /// Flattens a pyramid into the Fig. 7 vector.
  std::vector<double> flatten(const Pyramid& pyramid) const;
  /// The inverse of flatten.
  Pyramid unflatten(const std::vector<double>& flat) const;
  /// The pyramid of the first \p used entries of \p flat (the rest zero): a channel prefix
  /// without a copy of the vector.
  Pyramid unflatten(std::span<const double> flat, std::size_t used) const;

private:
  PyramidLayout m_layout;
  std::vector<std::size_t> m_channelStart;
  std::vector<std::vector<std::size_t>> m_bandStart;
};

} // namespace splinewave::wavelet
