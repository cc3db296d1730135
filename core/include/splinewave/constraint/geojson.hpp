// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Constraint polylines (paper §3.3) from GeoJSON (RFC 7946): the user draws roads, rivers and
/// field boundaries in the grid's world coordinates; the compressor wants sample-index
/// coordinates (see polyline.hpp).
#include "splinewave/constraint/polyline.hpp"
#include "splinewave/grid/grid.hpp"

#include <string>
#include <vector>

namespace splinewave::constraint {

/// Reads the polylines of a GeoJSON file for the grid \p g.
///
/// Input: a FeatureCollection (or a single Feature, or a bare geometry) whose geometries are
/// LineString, MultiLineString, Polygon or MultiPolygon (null geometries are skipped; other
/// geometry types are an error). Every line becomes one open Polyline; every polygon ring one
/// closed Polyline (the ring's repeated closing vertex is dropped). Positions are world
/// coordinates of the grid's active axes (dims > 1), D = 2 or 3 numbers, optionally followed by
/// one more number: the data value of the vertex. If no vertex of a line has a value, values are
/// NaN (the compressor fills them from the data); a line where only some vertices have one is an
/// error.
///
/// World → sample index: for a georeferenced grid (g.geo) the geotransform is inverted, with
/// sample (i, j) at the pixel centre X = gt[0] + (i + ½)gt[1] + (j + ½)gt[2],
/// Y = gt[3] + (i + ½)gt[4] + (j + ½)gt[5]; otherwise index = (world − origin) / spacing per
/// axis. The optional numeric feature property "width" (world units along x, default 1 sample)
/// becomes sample units: width / |(gt[1], gt[4])| or width / spacing[x].
///
/// Throws splinewave::FileError naming \p path (and the feature index for malformed features,
/// non-numeric or non-finite coordinates or width) when the file cannot be read, is not JSON,
/// or is not GeoJSON of the kinds above; also when the grid is not 2-D or 3-D or its
/// geotransform is singular.
std::vector<Polyline> readGeoJsonConstraints(const std::string& path, const grid::Grid& g);

/// The same from GeoJSON text \p text; \p name is used in error messages in place of a path.
std::vector<Polyline> parseGeoJsonConstraints(const std::string& text, const grid::Grid& g, const std::string& name);

} // namespace splinewave::constraint
