// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Wavefront OBJ export: triangles (`f`) and polylines (isolines,
/// constraint paths) as `l` records. Points go out in world coordinates (world_transform.hpp) at
/// 15 significant digits (OpenMesh 9.0's own OBJ writer rounds points to float, too coarse for UTM);
/// when the transform mirrors (a north-up GeoTIFF), triangle winding is reversed so normals keep
/// pointing up. Written atomically (temporary file + rename), streamed through a small buffer.

#include "splinewave/mesh/mesh_content.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/mesh/triangle_set.hpp"
#include "splinewave/mesh/world_transform.hpp"
#include "splinewave/util/atomic_file.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace splinewave::mesh {

namespace detail {
class BufferedFile;
}

/// Writes \p triangles (may be null) and \p lines to \p path; returns what it wrote. Throws
/// FileError naming the path when it cannot be written, InvalidArgument when there is nothing
/// to write.
MeshCounts writeObj(const std::string& path, const TriMesh* triangles, std::span<const Polyline3> lines,
              const WorldTransform& transform, std::span<const TriangleSet> triangleSets = {});

/// An OBJ file of triangle sets written while they are produced, for surfaces too large to hold
/// (a full-resolution isosurface streamed by implicit::gridIsosurface): the same bytes as
/// writeObj(path, nullptr, {}, transform, sets) for the sets given in order. Points go to the
/// file as they come, faces to a temporary file beside it (`PATH.tmp-XXXXXX.faces`) appended
/// at commit(); memory is two buffers of about 1 MB. Nothing appears at \p path before commit();
/// destroying the writer without it removes both temporaries.
class ObjStreamWriter {
public:
  /// Creates the temporaries next to \p path. Throws FileError when they cannot be created.
  ObjStreamWriter(const std::string& path, const WorldTransform& transform);
  ~ObjStreamWriter();
  ObjStreamWriter(const ObjStreamWriter&) = delete;
  ObjStreamWriter& operator=(const ObjStreamWriter&) = delete;

  /// Starts the next triangle set: later triangles index the points given from here on.
  void beginSet();
  /// Appends points of the current set (sample-index coordinates, mapped through the transform).
  void points(std::span<const std::array<double, 3>> points);
  /// Appends triangles of the current set, indices counted from the set's first point.
  void triangles(std::span<const std::array<std::uint32_t, 3>> triangles);
  /// What has been given so far.
  const MeshCounts& counts() const { return m_counts; }
  /// Appends the faces after the points and renames the file into place; returns what it holds.
  /// Throws InvalidArgument when no triangle was given (nothing to export), FileError when a
  /// write fails.
  MeshCounts commit();

private:
  WorldTransform m_transform;
  bool m_flip;
  util::AtomicFile m_file, m_facesFile;
  std::unique_ptr<detail::BufferedFile> m_points, m_faces;
  std::size_t m_setBase = 0;
  MeshCounts m_counts;
};

} // namespace splinewave::mesh
