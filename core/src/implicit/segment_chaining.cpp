// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.1: the segments of marching triangles chained into polylines.
#include "splinewave/implicit/segment_chaining.hpp"

namespace splinewave::implicit {

void chainSegments(std::span<const IsolineSegment> segments, std::span<const std::array<double, 3>> points, double tau,
                   std::vector<mesh::Polyline3>& out) {
  const std::size_t n = points.size();
  std::vector<std::int32_t> firstOut(n, -1), nextOut(segments.size(), -1);
  std::vector<std::uint32_t> inDegree(n, 0);
  for (std::size_t s = segments.size(); s-- > 0;) {
    nextOut[s] = firstOut[std::size_t(segments[s].from)];
    firstOut[std::size_t(segments[s].from)] = std::int32_t(s);
    ++inDegree[std::size_t(segments[s].to)];
  }
  std::vector<std::uint8_t> used(segments.size(), 0);
  auto takeOut = [&](std::int32_t vertex) -> std::int32_t {
    for (std::int32_t s = firstOut[std::size_t(vertex)]; s >= 0; s = nextOut[std::size_t(s)])
      if (!used[std::size_t(s)]) return used[std::size_t(s)] = 1, s;
    return -1;
  };
  auto walk = [&](std::int32_t start, bool mayClose) {
    mesh::Polyline3 line;
    line.value = tau;
    line.points.push_back(points[std::size_t(start)]);
    std::int32_t at = start;
    for (std::int32_t s = takeOut(at); s >= 0; s = takeOut(at)) {
      at = segments[std::size_t(s)].to;
      if (at == start && mayClose) {
        line.closed = true;
        break;
      }
      line.points.push_back(points[std::size_t(at)]);
    }
    out.push_back(std::move(line));
  };
  // Open polylines start where nothing comes in (the boundary); the rest are loops.
  for (std::size_t v = 0; v < n; ++v)
    while (inDegree[v] == 0 && firstOut[v] >= 0) {
      bool any = false;
      for (std::int32_t s = firstOut[v]; s >= 0; s = nextOut[std::size_t(s)]) any |= !used[std::size_t(s)];
      if (!any) break;
      walk(std::int32_t(v), false);
    }
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (!used[s]) walk(segments[s].from, true);
}

} // namespace splinewave::implicit
