// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// CPU geometry for the viewport beyond height fields: any mesh::TriMesh (adaptive terrain
/// meshes, isosurfaces, parametric surfaces) as a lit, colour-mapped SurfaceMesh, and coloured
/// line segments for polylines (isolines, constraints, the ellipse and its handles).
/// Meshes and polylines come in sample-index coordinates; SampleFrame maps them to the
/// viewport's local coordinates (the same as buildHeightField's).
#include "splinewave/grid/grid.hpp"
#include "splinewave/mesh/lattice_values.hpp"
#include "splinewave/mesh/quadtree_triangulation.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/ui/color_map.hpp"
#include "splinewave/ui/grid_geometry.hpp"

#include <QVector3D>

#include <array>
#include <vector>

namespace splinewave::ui {

/// Sample-index coordinates → viewport local coordinates.
struct SampleFrame {
  std::array<double, 3> spacing{1, 1, 1}; ///< displaySpacing() per axis
  double low = 0.0;                       ///< value at height 0 (height fields)
  double exaggeration = 1.0;              ///< height per data unit (height fields)
  bool heightField = true;                ///< z is a data value (else a sample index)
  QString colorMap = "terrain";           ///< height fields: ColorMap::named() of the values

  /// The frame of \p g as the viewport draws it (height field if displayRank 2).
  static SampleFrame of(const grid::Grid& g, double exaggeration, double low);
  /// Local position of sample-index point (x, y, z); for height fields z is the value.
  QVector3D toLocal(double x, double y, double z) const;
  /// Inverse of toLocal.
  std::array<double, 3> toSample(const QVector3D& local) const;
  bool operator==(const SampleFrame&) const = default;
};

/// One line vertex as uploaded: position, colour (RGB in [0, 1]).
struct LineVertex {
  std::array<float, 3> position;
  std::array<float, 3> color;
};

/// Line segments (GL_LINES: vertices pairwise).
struct LineSet {
  std::vector<LineVertex> vertices;
  /// Adds the segments of a polyline through \p points (local coordinates).
  void addPolyline(const std::vector<QVector3D>& points, bool closed, const QVector3D& color);
  /// Adds a small cross of half-size \p size at \p p, in the x-y plane and along z.
  void addMarker(const QVector3D& p, float size, const QVector3D& color);
  bool empty() const { return vertices.empty(); }
};

/// \p mesh (sample-index coordinates) as a SurfaceMesh in \p frame: area-weighted vertex
/// normals, colours from \p colors by the value property (by z for height fields without one)
/// mapped from [low, high]. Degenerate faces are kept (normals ignore them).
/// With \p noDataOf (the 2-D grid whose sample-index coordinates a terrain mesh uses), no-data
/// is never drawn: a face is dropped when its three vertices lie on no-data samples (as the
/// command line's mesh drops them), when the sample nearest its centroid is no-data (a large
/// triangle spanning a no-data region between valid corners), or, for a face with a no-data
/// corner, when the sample halfway or three quarters of the way from the centroid to a corner is
/// (spikes along the coast).
SurfaceMesh buildTriMeshSurface(const mesh::TriMesh& mesh, const SampleFrame& frame, double low,
                                double high, const ColorMap& colors, const grid::Grid* noDataOf = nullptr);

/// How a SurfaceMesh draws lattice triangles (vertex ids x + n0 · y), positions aside: its
/// vertices (the samples used, in sample order, as latticeMesh numbers them), its triangles (face
/// i triangle i) and their distinct edges — the same for every channel drawn with them.
struct LatticeSurfaceTopology {
  std::vector<std::int32_t> sampleOf; ///< per vertex, its sample x + n0 · y
  std::vector<std::uint32_t> indices; ///< three per triangle, into sampleOf
  std::vector<std::uint32_t> edges;   ///< uniqueEdges(indices)
};

/// The topology of \p triangles on a lattice of \p latticeSize samples. Throws InvalidArgument
/// for a vertex outside the lattice.
LatticeSurfaceTopology latticeSurfaceTopology(const std::vector<mesh::LatticeTriangle>& triangles,
                                              std::size_t latticeSize);

/// Lattice triangles of \p topology at \p heights (one component) as a SurfaceMesh in \p frame,
/// coloured by height: the geometry buildTriMeshSurface makes of their latticeMesh without
/// building that mesh. For a progressive terrain step (lattice_terrain.hpp), or an earlier
/// step's triangles at the current heights. Throws InvalidArgument if a vertex is not on the
/// lattice of \p heights.
SurfaceMesh buildLatticeSurface(const LatticeSurfaceTopology& topology, const mesh::LatticeValues& heights,
                                const SampleFrame& frame, double low, double high, const ColorMap& colors);

/// A mesh's SurfaceMesh built ahead (on a worker thread) for a frame and value range; the
/// viewport uses it instead of building its own when all three still match.
struct PreparedSurface {
  /// What the triangles drawn are (terrain meshes over the triangle budget, display_lod.hpp).
  enum class Drawn {
    Source,      ///< the source's own triangles
    EarlierStep, ///< an earlier progressive step's lattice triangles at the source's heights
    Simplified,  ///< a display mesh made from the samples (one-shot insertion) or a screen-sized isosurface
  };
  /// What it was built from, kept alive by the owner: the mesh::TriMesh or the LatticeTerrain
  /// (lattice_terrain.hpp) the viewport shows.
  const void* source = nullptr;
  Drawn drawn = Drawn::Source;
  SampleFrame frame;
  double low = 0, high = 1;
  SurfaceMesh surface;
  /// surface is a display mesh with fewer triangles than source (display_lod.hpp), built for
  /// pixelsPerDataUnit device pixels per data unit of height; its vertical error against the
  /// samples is maxError (data units).
  bool simplified = false;
  double pixelsPerDataUnit = 0;
  double maxError = 0;
};

/// \p surface (a height field's geometry, drawn with exaggeration \p from) as drawn with
/// exaggeration \p to: heights and bounds scaled by to / from, normals transformed exactly (the
/// inverse transpose of the scaling), colours kept — so tints survive.
void rescaleHeights(SurfaceMesh& surface, double from, double to);

/// buildTriMeshSurface with the viewport's colours: frame.colorMap for height fields (no-data
/// of \p noDataOf dropped as there), one bone-white colour otherwise (isosurfaces, parametric
/// surfaces).
SurfaceMesh buildDisplaySurface(const mesh::TriMesh& mesh, const SampleFrame& frame, double low, double high,
                                const grid::Grid* noDataOf = nullptr);

/// The isolines \p lines (sample-index (x, y, τ) or (x, y, z)) as segments in \p frame.
LineSet buildPolylines(const std::vector<mesh::Polyline3>& lines, const SampleFrame& frame,
                       const QVector3D& color);

/// Bilinear interpolation of a 2-D grid at sample-index (x, y); NaN outside the grid or next to
/// no-data samples.
double bilinearValue(const grid::Grid& g, double x, double y);

} // namespace splinewave::ui
