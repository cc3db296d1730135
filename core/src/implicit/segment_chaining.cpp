// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.1: the segments of marching triangles chained into polylines.
#include "splinewave/implicit/segment_chaining.hpp"

#include <utility>

namespace splinewave::implicit {

namespace {

/// chainSegments over points of 2 (x, y; z = τ) or 3 coordinates.
template <std::size_t N>
void chain(std::span<const IsolineSegment> segments, std::span<const std::array<double, N>> points, double tau,
           std::vector<mesh::Polyline3>& out) {
  // The chains as point indices first (4 bytes a point), then the polylines, each at its exact
  // size, once the chaining's own arrays are gone: a large lattice's isolines never hold the
  // polylines, their growth slack and the chaining's arrays at once.
  std::vector<std::int32_t> ids; // every polyline's point indices, one after another
  std::vector<std::pair<std::size_t, bool>> ends; // each polyline's end in ids, and whether it is closed
  {
    const std::size_t n = points.size();
    std::vector<std::int32_t> firstOut(n, -1), nextOut(segments.size(), -1);
    std::vector<std::uint8_t> incoming(n, 0); // a segment ends there
    for (std::size_t s = segments.size(); s-- > 0;) {
      nextOut[s] = firstOut[std::size_t(segments[s].from)];
      firstOut[std::size_t(segments[s].from)] = std::int32_t(s);
      incoming[std::size_t(segments[s].to)] = 1;
    }
    std::vector<std::uint8_t> used(segments.size(), 0);
    auto takeOut = [&](std::int32_t vertex) -> std::int32_t {
      for (std::int32_t s = firstOut[std::size_t(vertex)]; s >= 0; s = nextOut[std::size_t(s)])
        if (!used[std::size_t(s)]) return used[std::size_t(s)] = 1, s;
      return -1;
    };
    auto walk = [&](std::int32_t start, bool mayClose) {
      bool closed = false;
      ids.push_back(start);
      std::int32_t at = start;
      for (std::int32_t s = takeOut(at); s >= 0; s = takeOut(at)) {
        at = segments[std::size_t(s)].to;
        if (at == start && mayClose) {
          closed = true;
          break;
        }
        ids.push_back(at);
      }
      ends.emplace_back(ids.size(), closed);
    };
    // Open polylines start where nothing comes in (the boundary); the rest are loops.
    for (std::size_t v = 0; v < n; ++v)
      while (!incoming[v] && firstOut[v] >= 0) {
        bool any = false;
        for (std::int32_t s = firstOut[v]; s >= 0; s = nextOut[std::size_t(s)]) any |= !used[std::size_t(s)];
        if (!any) break;
        walk(std::int32_t(v), false);
      }
    for (std::size_t s = 0; s < segments.size(); ++s)
      if (!used[s]) walk(segments[s].from, true);
  }
  out.reserve(out.size() + ends.size());
  std::size_t begin = 0;
  for (const auto& [end, closed] : ends) {
    mesh::Polyline3 line;
    line.value = tau;
    line.closed = closed;
    line.points.reserve(end - begin);
    for (std::size_t i = begin; i < end; ++i) {
      const auto& p = points[std::size_t(ids[i])];
      if constexpr (N == 3) line.points.push_back(p);
      else line.points.push_back({p[0], p[1], tau});
    }
    out.push_back(std::move(line));
    begin = end;
  }
}

} // namespace

void chainSegments(std::span<const IsolineSegment> segments, std::span<const std::array<double, 3>> points, double tau,
                   std::vector<mesh::Polyline3>& out) {
  chain<3>(segments, points, tau, out);
}

void chainSegments(std::span<const IsolineSegment> segments, std::span<const std::array<double, 2>> points, double tau,
                   std::vector<mesh::Polyline3>& out) {
  chain<2>(segments, points, tau, out);
}

} // namespace splinewave::implicit
