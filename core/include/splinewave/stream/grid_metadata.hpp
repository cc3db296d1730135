// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The grid metadata a stream carries so that decompression writes the input's georeference,
/// NIfTI geometry, no-data value and component names back: a small JSON object.
#include "splinewave/grid/grid.hpp"

#include <string>

namespace splinewave::stream {

/// {"geo": {"geotransform": [6], "wkt": "..."}, "medical": {...}, "no_data": v, "components": [...]}
std::string metadataToJson(const grid::Grid& g);
/// Applies metadataToJson() output to \p g. Returns false (g unchanged) if \p json is malformed.
bool applyMetadataJson(const std::string& json, grid::Grid& g);

} // namespace splinewave::stream
