// SPDX-License-Identifier: AGPL-3.0-or-later
// Global greedy L2 oracle for semiorthogonal wavelets (paper §2.2, eqs. 5–7 and the pseudocode),
// in O(N log N + N·B) instead of O(N²): the conditional increment of eq. (7),
//   ΔE_i = d_i² G_ii + 2 d_i (G d_R)_i,
// is kept up to date through h = G d_R, which changes only at the band neighbours of each newly
// rejected coefficient (the Gram is block diagonal over bands/levels, Kronecker within a band).
// Ranking uses a lazy priority queue (see greedy_oracle.hpp); error bookkeeping is exact.
#include "splinewave/oracle/greedy_oracle.hpp"

#include "splinewave/oracle/coefficient_bands.hpp"
#include "splinewave/wavelet/channel_layout.hpp"

#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace splinewave::oracle {

namespace {

/// Order-preserving 32-bit key of a double: the top 32 bits of its IEEE pattern mapped so that
/// unsigned comparison follows numeric order (sign, 11 exponent bits, 20 mantissa bits).
inline std::uint64_t scoreKey(double score) {
  std::uint64_t bits;
  std::memcpy(&bits, &score, sizeof bits);
  bits = (bits >> 63) ? ~bits : bits | (std::uint64_t(1) << 63);
  return bits >> 32;
}

/// 4-ary min-heap of packed (key << 32 | index) entries.
class QuadHeap {
public:
  explicit QuadHeap(std::vector<std::uint64_t> entries) : m_h(std::move(entries)) {
    if (m_h.size() > 1)
      for (std::size_t i = (m_h.size() - 2) / 4 + 1; i-- > 0;) siftDown(i);
  }
  bool empty() const { return m_h.empty(); }
  std::size_t size() const { return m_h.size(); }
  std::uint64_t top() const { return m_h[0]; }
  /// Replaces the top entry and restores the heap; returns the new top.
  std::uint64_t replaceTop(std::uint64_t e) {
    m_h[0] = e;
    siftDown(0);
    return m_h[0];
  }
  void pop() {
    m_h[0] = m_h.back();
    m_h.pop_back();
    if (!m_h.empty()) siftDown(0);
  }

private:
  void siftDown(std::size_t i) {
    const std::size_t n = m_h.size();
    const std::uint64_t e = m_h[i];
    while (true) {
      const std::size_t c0 = 4 * i + 1;
      if (c0 >= n) break;
      std::size_t best = c0;
      const std::size_t cEnd = std::min(c0 + 4, n);
      for (std::size_t c = c0 + 1; c < cEnd; ++c)
        if (m_h[c] < m_h[best]) best = c;
      if (m_h[best] >= e) break;
      m_h[i] = m_h[best];
      i = best;
    }
    m_h[i] = e;
  }
  std::vector<std::uint64_t> m_h;
};

/// Neumaier-compensated sum.
struct ExactSum {
  double sum = 0.0, comp = 0.0;
  void add(double x) {
    const double t = sum + x;
    comp += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  double value() const { return sum + comp; }
};

} // namespace

RejectionOrder greedyOrder(const wavelet::Pyramid& pyramid, const Weights* local) {
  const CoefficientBands bands(pyramid.layout);
  const std::vector<double> d = wavelet::ChannelLayout(pyramid.layout).flatten(pyramid);
  const std::size_t begin = bands.detailBegin(), total = d.size();
  assert(!local || local->size() == total);
  assert(total - begin < (std::size_t(1) << 32));
  const std::vector<double> diag = bands.gramDiagonal();
  std::vector<double> h(total, 0.0);

  RejectionOrder out;
  out.flat.reserve(total - begin);
  out.cumulativeError.reserve(total - begin);
  // Exact zeros first: their increment is 0 whatever has been rejected.
  std::vector<std::uint64_t> entries;
  entries.reserve(total - begin);
  for (std::size_t i = begin; i < total; ++i) {
    if (d[i] == 0.0) {
      out.flat.push_back(i);
      out.cumulativeError.push_back(0.0);
    } else {
      const double score = d[i] * d[i] * diag[i] * (local ? (*local)[i] : 1.0);
      entries.push_back(scoreKey(score) << 32 | std::uint64_t(i - begin));
    }
  }
  QuadHeap heap(std::move(entries));
  ExactSum error;
  while (!heap.empty()) {
    const std::uint64_t top = heap.top();
    const std::size_t i = begin + std::size_t(top & 0xffffffffu);
    const double di = d[i];
    const double inc = di * (di * diag[i] + 2.0 * h[i]);
    const std::uint64_t fresh = scoreKey(inc * (local ? (*local)[i] : 1.0)) << 32 | (top & 0xffffffffu);
    // Still the minimum (stored key of every other entry ≥ its value at the top)? Reject.
    if (fresh > top && heap.replaceTop(fresh) != fresh) continue;
    heap.pop();
    error.add(inc);
    out.flat.push_back(i);
    out.cumulativeError.push_back(error.value());
    // The next candidate is already known (updates do not move heap entries): fetch its
    // neighbourhood of h while updating this one.
    if (!heap.empty()) bands.prefetchGramColumn(begin + std::size_t(heap.top() & 0xffffffffu), h.data());
    bands.addGramColumn(i, di, h.data());
  }
  return out;
}

RejectionOrder noneOrder(const wavelet::Pyramid&, const Weights*) { return {}; }

} // namespace splinewave::oracle
