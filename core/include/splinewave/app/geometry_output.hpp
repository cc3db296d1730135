// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Writing reconstructed geometry in world coordinates (the grid's geotransform, NIfTI spacing
/// and offset, or origin + index × spacing; mesh/world_transform.hpp), the format chosen by the
/// path's extension, and counting exactly what a file holds.
#include "splinewave/app/source.hpp"
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/mesh/triangle_set.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace splinewave::app {

/// What goes into one geometry file; any part may be absent.
struct Geometry {
  const mesh::TriMesh* triangles = nullptr;
  const mesh::TetMesh* tetrahedra = nullptr;
  std::span<const mesh::Polyline3> lines;
  std::span<const mesh::TriangleSet> triangleSets;
};

/// The elements of a Geometry, as written.
struct GeometryCounts {
  std::size_t vertices = 0, triangles = 0, tetrahedra = 0, polylines = 0, segments = 0;
  std::string format; ///< "obj", "vtu", "vtp", "ply", "stl" (set by writeGeometry)
};
GeometryCounts countGeometry(const Geometry& g);

/// Throws InvalidSetting("output") unless \p path's extension is a geometry format (.obj, .vtu,
/// .vtp, .ply, .stl; mesh/mesh_format.hpp) that can hold tetrahedra when \p volume and polylines
/// when \p lines (checked before any work).
void checkGeometryPath(const std::string& path, bool volume, bool lines = false);

/// Writes \p geometry to \p path in the format of its extension, atomically, in the world
/// coordinates of \p samples. Returns what the file holds (the writer's counts). Throws
/// InvalidSetting("output") for an unknown extension or content the format cannot hold,
/// FileError when writing fails.
GeometryCounts writeGeometry(const std::string& path, const grid::Grid& samples, const Geometry& geometry);

/// The stream's constraints plus those of the GeoJSON file \p geojsonPath (if not empty), with
/// NaN vertex values (a line without elevations) taken from \p field.
std::vector<constraint::Polyline> gatherConstraints(const Source& source, const std::string& geojsonPath,
                                                    const wavelet::BSplineField& field);

/// Removes the faces flagged in \p faceFlags (same size as the faces) and unused vertices.
void removeFaces(mesh::TriMesh& mesh, const std::vector<std::uint8_t>& faceFlags);

} // namespace splinewave::app
