// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Constraint polylines (paper §3.3, Figs. 10–11, Table 2): vertices (x, y[, z], value) with a
/// width, compressed losslessly into the stream. Coordinates are sample-index coordinates of the
/// grid (x = 0 … N_0 − 1, …); width is in sample units (the reconstruction keeps every lattice
/// vertex within width of the path).
#include "splinewave/codec/status.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace splinewave::constraint {

struct Polyline {
  std::size_t rank = 2;        ///< coordinates per vertex: 2 (terrain) or 3 (volume)
  std::vector<double> coords;  ///< rank × vertex count, vertex-major
  std::vector<double> values;  ///< data value of each vertex (lossless)
  double width = 1.0;          ///< sample units, ≥ 0
  bool closed = false;         ///< polygon (Table 2 "info" bit 0)

  std::size_t vertexCount() const { return values.size(); }
};

/// Checks a polyline: rank 2 or 3, coords.size() == rank · values.size(), at least one vertex,
/// every coordinate finite (NaN / infinity rejected with the vertex number), width finite ≥ 0.
/// Throws splinewave::InvalidArgument naming polyline \p index and the vertex.
void validatePolyline(const Polyline& p, std::size_t index);

/// Encodes polylines as the §3.3 section: per polyline the Table 2 general and arithmetic
/// headers followed by the x-, y- (z-) and data streams (delta + adaptive arithmetic coding of
/// the IEEE-754 bit patterns, bit-exact). \p fieldDims is Table 2 "field_dims" (the grid dims).
/// Validates every polyline first.
std::vector<std::uint8_t> encodeConstraints(const std::vector<Polyline>& polylines,
                                            const std::vector<std::uint64_t>& fieldDims);

/// Decodes a section written by encodeConstraints(); hostile-input safe.
codec::Status decodeConstraints(std::span<const std::uint8_t> bytes, std::vector<Polyline>& out);

} // namespace splinewave::constraint
