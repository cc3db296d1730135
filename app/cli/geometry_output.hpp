// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Shared pieces of the geometry commands (mesh, iso, region): constraint polylines from the
// stream and a GeoJSON file, output by extension (mesh_format.hpp: .obj / .vtu / .vtp / .ply /
// .stl) in world coordinates, and the true-error report.
#include "field_source.hpp"

#include "splinewave/mesh/mesh_content.hpp"
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/mesh/triangle_set.hpp"

#include <nlohmann/json.hpp>

#include <span>
#include <string>
#include <vector>

namespace splinewave::cli {

/// The stream's constraints plus those of \p geojsonPath (if not empty), with NaN vertex values
/// (a GeoJSON line without elevations) taken from \p field.
std::vector<constraint::Polyline> gatherConstraints(const FieldSource& source, const std::string& geojsonPath,
                                                    const wavelet::BSplineField& field);

/// Writes triangles / tetrahedra / polylines to \p path in the format of its extension
/// (mesh::writeMesh); returns what the writer wrote. Throws InvalidArgument naming the option for
/// an unknown extension or content the format cannot hold.
mesh::MeshCounts writeGeometry(const std::string& path, const FieldSource& source, const mesh::TriMesh* triangles,
                               const mesh::TetMesh* tetrahedra, std::span<const mesh::Polyline3> lines,
                               std::span<const mesh::TriangleSet> triangleSets = {});

/// Throws InvalidArgument unless \p path's mesh format can hold tetrahedra (\p needsVtu) /
/// polylines (\p needsLines) (checked before any work).
void checkGeometryExtension(const std::string& path, bool needsVtu, bool needsLines = false);

/// The report of what a file holds: {"format", "points", "triangles", "tetrahedra", "polylines"}.
nlohmann::json writtenReport(const std::string& path, const mesh::MeshCounts& counts);

/// The report keys every geometry command starts with: input, output, dims, channels used/total.
nlohmann::json geometryReport(const std::string& input, const std::string& output, const FieldSource& source);

/// Removes the faces flagged in \p faceFlags (same size as mesh faces) and unused vertices.
void removeFaces(mesh::TriMesh& mesh, const std::vector<std::uint8_t>& faceFlags);

} // namespace splinewave::cli
