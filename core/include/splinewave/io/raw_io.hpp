// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Raw binary samples with a JSON sidecar: NAME.raw holds product(dims) samples, x fastest, and
/// NAME.json describes them:
///
///     {"dims": [nx, ny, nz], "type": "int16", "spacing": [1, 1, 1], "origin": [0, 0, 0],
///      "byte_order": "little", "no_data": -32768, "components": ["x", "y", "z"]}
///
/// `dims` (any number ≥ 1 of positive integers) and `type` (uint8, int8, uint16, int16, uint32,
/// int32, float32, float64) are required; `spacing` (default 1), `origin` (default 0),
/// `byte_order` ("little" default, or "big"), `no_data` (a number; null means NaN) and
/// `components` (names of what the last axis stacks) are optional; unknown fields are ignored.
#include "splinewave/grid/grid.hpp"
#include "splinewave/io/grid_writer.hpp"

#include <string>

namespace splinewave::io {

/// The pair of files of a raw grid: either name may be given.
struct RawPaths {
  std::string raw;  ///< NAME.raw
  std::string json; ///< NAME.json
};

/// NAME.raw / NAME.json for \p path ending in `.raw` or `.json` (any other name gets both
/// extensions appended).
RawPaths rawPaths(const std::string& path);

/// Reads a raw grid given NAME.raw or NAME.json. Samples equal to `no_data` and NaNs are flagged
/// in Grid::noData. Throws FileError for a missing file or sidecar, malformed JSON (with the
/// parser's byte position), missing/invalid fields, an unsupported type (named), dims that are
/// 0 or exceed kMaxSamples (checked before allocating), or a .raw whose size is not
/// product(dims) × type size (both numbers stated).
grid::Grid readRaw(const std::string& path);

/// Writes \p g as NAME.raw (g.sourceType, little-endian, rounded/clamped) then NAME.json, each
/// atomically; no-data cells are stored as the sidecar's `no_data` (g.noDataValue, or NaN for
/// float types / the type's minimum). Throws FileError.
void writeRaw(const grid::Grid& g, const std::string& path);
/// writeRaw() of \p shape's values arriving in pieces (grid_writer.hpp).
std::unique_ptr<GridWriter> openRawWriter(grid::Grid shape, const std::string& path);

} // namespace splinewave::io
