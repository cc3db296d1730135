// SPDX-License-Identifier: AGPL-3.0-or-later
// Rate control of embedded bit-plane streams by truncation in one global pass order (the
// whole-image bit-plane order of SPECK, Pearlman et al. 2004, and of EBCOT's post-compression
// truncation, Taubman 2000, here with one independent segment per channel). See the header.
#include "splinewave/compress/embedded_truncation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace splinewave::compress {

EmbeddedChannels::EmbeddedChannels(const std::vector<std::vector<std::int32_t>>& channels,
                                   const wavelet::PyramidLayout& layout) {
  int maxTop = -1;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    m_encoders.emplace_back(channels[c], codec::channelBands(layout, c));
    m_top.push_back(m_encoders.back().topPlane());
    maxTop = std::max(maxTop, m_top.back());
    m_energy += m_encoders.back().energy();
  }
  m_lastEnd.assign(channels.size(), 0);
  // Global order: plane p from the top; sorting passes coarse → fine, then refinement passes.
  for (int p = maxTop; p >= 0; --p)
    for (int refinement = 0; refinement < 2; ++refinement)
      for (std::size_t c = 0; c < channels.size(); ++c) {
        const int t = m_top[c];
        if (t < p) continue;
        if (!refinement) m_order.emplace_back(c, p == t ? 0 : std::size_t(2 * (t - p) - 1));
        else if (p < t) m_order.emplace_back(c, std::size_t(2 * (t - p)));
      }
}

void EmbeddedChannels::codeUntil(std::uint64_t maxBytes, double minDistortion) {
  std::uint64_t bytes = codedBytes();
  double distortion = distortionAt(bytes);
  int stopPlane = -2; // once a limit is reached: finish this plane
  while (m_next < m_order.size()) {
    const auto [c, pass] = m_order[m_next];
    const int plane = codec::bitplanePassPlane(m_top[c], pass);
    if (stopPlane == -2 && (bytes > maxBytes || distortion <= minDistortion)) stopPlane = plane;
    if (stopPlane != -2 && plane < stopPlane) break;
    assert(m_encoders[c].passesCoded() == pass);
    const codec::BitplanePassInfo info = m_encoders[c].encodePass();
    m_steps.push_back({c, info.end - m_lastEnd[c], info.distortionDrop});
    m_lastEnd[c] = info.end;
    bytes += m_steps.back().bytes;
    distortion -= info.distortionDrop;
    ++m_next;
  }
}

std::uint64_t EmbeddedChannels::codedBytes() const {
  std::uint64_t n = 0;
  for (const auto& s : m_steps) n += s.bytes;
  return n;
}

double EmbeddedChannels::distortionAt(std::uint64_t budget) const {
  double d = m_energy;
  std::uint64_t used = 0;
  for (const auto& s : m_steps) {
    if (used + s.bytes > budget) {
      if (s.bytes > 0) d -= s.drop * double(budget - used) / double(s.bytes);
      break;
    }
    used += s.bytes;
    d -= s.drop;
  }
  return std::max(d, 0.0);
}

std::uint64_t EmbeddedChannels::budgetFor(double distortion) const {
  double d = m_energy;
  std::uint64_t used = 0;
  if (d <= distortion) return 0;
  for (const auto& s : m_steps) {
    if (d - s.drop <= distortion) {
      const double f = s.drop > 0 ? (d - distortion) / s.drop : 1.0;
      return used + std::uint64_t(std::ceil(f * double(s.bytes)));
    }
    used += s.bytes;
    d -= s.drop;
  }
  return used;
}

codec::EncodedChannels EmbeddedChannels::cut(std::uint64_t budget) const {
  std::vector<std::vector<std::uint8_t>> segments;
  for (const auto& e : m_encoders) segments.push_back(e.flushedCopy());
  codec::EncodedChannels out;
  const std::size_t n = m_encoders.size();
  out.segments.assign(n, {});
  out.passes.assign(n, {});
  std::vector<std::uint64_t> length(n, 0);
  for (std::size_t c = 0; c < n; ++c) out.passes[c].topPlane = m_top[c];
  std::uint64_t used = 0;
  for (const auto& s : m_steps) {
    if (used + s.bytes > budget) {
      length[s.channel] += budget - used; // a prefix of the pass
      break;
    }
    used += s.bytes;
    length[s.channel] += s.bytes;
    out.passes[s.channel].ends.push_back(length[s.channel]);
  }
  for (std::size_t c = 0; c < n; ++c) {
    const auto& seg = segments[c];
    out.segments[c].assign(seg.begin(), seg.begin() + std::ptrdiff_t(std::min<std::uint64_t>(length[c], seg.size())));
  }
  // The header's table field is unused by this coder: a valid table (EOB only).
  out.huffmanTable = codec::unusedHuffmanTable();
  return out;
}

} // namespace splinewave::compress
