// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Internal: exact orientation and in-circle predicates on lattice points (integer coordinates
// below 2^20), shared by greedy insertion and lattice vertex removal.
#include <cstdint>

namespace splinewave::mesh::detail {

/// Twice the signed area of (a, b, c): > 0 counter-clockwise, 0 collinear.
inline std::int64_t orient2(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, std::int64_t cx,
                            std::int64_t cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

/// True when d lies strictly inside the circumcircle of the counter-clockwise triangle a, b, c.
/// \p small: all coordinates below 2^15, so 64 bits are exact (else 128-bit arithmetic).
inline bool inCircle(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, std::int64_t cx,
                     std::int64_t cy, std::int64_t dx, std::int64_t dy, bool small) {
  ax -= dx, ay -= dy, bx -= dx, by -= dy, cx -= dx, cy -= dy;
  const std::int64_t a2 = ax * ax + ay * ay, b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  if (small) return ax * (by * c2 - b2 * cy) - ay * (bx * c2 - b2 * cx) + a2 * (bx * cy - by * cx) > 0;
  const __int128 det = ax * (__int128(by) * c2 - __int128(b2) * cy) - ay * (__int128(bx) * c2 - __int128(b2) * cx) +
                       __int128(a2) * (__int128(bx) * cy - __int128(by) * cx);
  return det > 0;
}

} // namespace splinewave::mesh::detail
