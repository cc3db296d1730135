// SPDX-License-Identifier: AGPL-3.0-or-later
// Fig. 7 (paper §3.2): the multidimensional coefficient array as one channel-ordered vector.
#include "splinewave/wavelet/channel_layout.hpp"

#include <algorithm>
#include <cassert>

namespace splinewave::wavelet {

ChannelLayout::ChannelLayout(const PyramidLayout& layout) : m_layout(layout) {
  std::size_t pos = 0;
  m_channelStart.push_back(0);
  pos += grid::NdArray::count(layout.scalingDims(0));
  m_channelStart.push_back(pos);
  m_bandStart.resize(std::size_t(layout.levels));
  for (int j = 0; j < layout.levels; ++j) {
    for (std::size_t b = 1; b <= layout.bandCount(); ++b) {
      m_bandStart[std::size_t(j)].push_back(pos);
      pos += grid::NdArray::count(layout.bandDims(j, b));
    }
    m_channelStart.push_back(pos);
  }
}

ChannelLayout::Location ChannelLayout::locate(std::size_t flat) const {
  assert(flat < size());
  Location loc;
  std::vector<std::size_t> dims;
  std::size_t offset;
  if (flat < m_channelStart[1]) {
    dims = m_layout.scalingDims(0);
    offset = flat;
  } else {
    const auto it = std::upper_bound(m_channelStart.begin(), m_channelStart.end(), flat);
    loc.channel = std::size_t(it - m_channelStart.begin()) - 1;
    loc.level = int(loc.channel) - 1;
    const auto& starts = m_bandStart[std::size_t(loc.level)];
    const auto bt = std::upper_bound(starts.begin(), starts.end(), flat);
    loc.band = std::size_t(bt - starts.begin());
    dims = m_layout.bandDims(loc.level, loc.band);
    offset = flat - starts[loc.band - 1];
  }
  loc.index.resize(dims.size());
  for (std::size_t a = 0; a < dims.size(); ++a) {
    loc.index[a] = offset % dims[a];
    offset /= dims[a];
  }
  return loc;
}

std::vector<double> ChannelLayout::flatten(const Pyramid& pyr) const {
  std::vector<double> flat;
  flat.reserve(size());
  flat.insert(flat.end(), pyr.coarse.data.begin(), pyr.coarse.data.end());
  for (const auto& level : pyr.details)
    for (const auto& band : level) flat.insert(flat.end(), band.data.begin(), band.data.end());
  assert(flat.size() == size());
  return flat;
}

Pyramid ChannelLayout::unflatten(const std::vector<double>& flat) const { return unflatten(flat, flat.size()); }

Pyramid ChannelLayout::unflatten(std::span<const double> flat, std::size_t used) const {
  assert(flat.size() == size() && used <= flat.size());
  std::size_t at = 0;
  // Copies the next a.size() entries (those below used; NdArray starts zero).
  auto fill = [&](grid::NdArray& a) {
    const std::size_t n = at < used ? std::min(a.size(), used - at) : 0;
    std::copy_n(flat.begin() + std::ptrdiff_t(at), n, a.data.begin());
    at += a.size();
  };
  Pyramid pyr;
  pyr.layout = m_layout;
  pyr.coarse = grid::NdArray(m_layout.scalingDims(0));
  fill(pyr.coarse);
  pyr.details.resize(std::size_t(m_layout.levels));
  for (int j = 0; j < m_layout.levels; ++j)
    for (std::size_t b = 1; b <= m_layout.bandCount(); ++b) {
      grid::NdArray band(m_layout.bandDims(j, b));
      fill(band);
      pyr.details[std::size_t(j)].push_back(std::move(band));
    }
  return pyr;
}

} // namespace splinewave::wavelet
