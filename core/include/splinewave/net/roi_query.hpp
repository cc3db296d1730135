// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The query of `GET /roi/NAME?cx=..&cy=..[&cz=..]&rx=..&ry=..[&rz=..][&angle=..][&falloff=..]
/// [&psnr=..|&bpp=..]`: a region of interest for the local oracle (paper §2.3) in sample-index
/// coordinates, and the rate or quality target of the stream compressed for it. Parsed from
/// untrusted text (fuzzed by tests/fuzz/http_request_fuzz.cpp).
#include "splinewave/oracle/local_oracle.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace splinewave::net {

struct RoiQuery {
  std::vector<double> center, radii; ///< 2 or 3 entries each, radii > 0
  double angleDegrees = 0;           ///< 2-D: counter-clockwise from x to y; 3-D: about z
  double falloff = 0;                ///< Gaussian σ in samples beyond the boundary (≥ 0)
  std::optional<double> psnr, bpp;   ///< at most one; neither = the server's default rate
};

/// Parses the query arguments \p args (name, value pairs, already percent-decoded). Throws
/// InvalidArgument naming the parameter: unknown or repeated names, non-finite numbers, cz
/// without rz (or the reverse), radii ≤ 0, falloff < 0, psnr outside (0, 200], bpp outside
/// (0, 64], both psnr and bpp.
RoiQuery parseRoiQuery(const std::vector<std::pair<std::string, std::string>>& args);

/// The canonical text of \p q (fixed order, shortest exact number form): equal queries give
/// equal text, so it keys the content-addressed result.
std::string canonicalRoiQuery(const RoiQuery& q);

/// The local-oracle region of \p q for a grid of active rank \p rank (2 or 3). Throws
/// InvalidArgument if the query's dimension differs from the grid's.
oracle::Region roiRegion(const RoiQuery& q, std::size_t rank);

} // namespace splinewave::net
