// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// What the viewport draws of a grid, built on the CPU (no OpenGL): a lit, colour-mapped height
/// field for 2-D data and a grey-scale slice image for 3-D data. Coordinates are local: sample
/// (0, 0[, 0]) sits at the origin and axis a advances by spacing[a] (signed, so a north-up
/// raster with negative y spacing keeps its orientation); heights are (value − min) ×
/// exaggeration. GridGeometry::worldOffset gives back the grid's own origin.
#include "splinewave/grid/grid.hpp"

#include <QImage>
#include <QVector3D>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace splinewave::ui {

/// One interleaved vertex as uploaded: position, unit normal, colour (RGB in [0, 1]).
struct SurfaceVertex {
  std::array<float, 3> position;
  std::array<float, 3> normal;
  std::array<float, 3> color;
};

/// An indexed triangle mesh in local coordinates.
struct SurfaceMesh {
  std::vector<SurfaceVertex> vertices;
  std::vector<std::uint32_t> indices; ///< three per triangle, into vertices
  std::vector<std::uint32_t> edges;   ///< two per distinct triangle edge (the wireframe)
  QVector3D boundsMin;                ///< of the vertices used by triangles
  QVector3D boundsMax;
  std::size_t stride = 1;             ///< sample step between vertices (> 1 when subsampled)

  /// True if there is no triangle to draw.
  bool empty() const { return indices.empty(); }
};

/// The distinct edges of the triangles \p indices (three per triangle) as index pairs, each
/// edge once (smaller index first): the wireframe drawn as GL_LINES, which Mesa's software
/// renderer draws several times faster than the triangles again in glPolygonMode(GL_LINE).
std::vector<std::uint32_t> uniqueEdges(const std::vector<std::uint32_t>& indices);

/// A grey-scale image of one orthogonal slice of a volume and the rectangle it covers. The
/// image's axes are the two other axes in increasing order (z slice: x, y; y slice: x, z;
/// x slice: y, z), called u and v here.
struct SliceImage {
  QImage image;          ///< Format_RGBA8888, width dims[u], height dims[v], scanline j = v index j;
                         ///< alpha 0 marks no-data
  QVector3D corner;      ///< local position of the slice's sample (0, 0)
  QVector3D edgeX;       ///< from sample (0, 0) to sample (N_u − 1, 0)
  QVector3D edgeY;       ///< from sample (0, 0) to sample (0, N_v − 1)
  std::size_t index = 0; ///< the index shown along axis
  int axis = 2;          ///< the axis the slice is orthogonal to (0 = x)
};

/// Number of axes once trailing axes of size 1 are dropped (a 400×300×1 grid is 2-D).
std::size_t displayRank(const grid::Grid& g);

/// True if the grid is georeferenced in a geographic (latitude/longitude) CRS.
bool isGeographic(const grid::Grid& g);

/// Signed world step of axis \p axis as drawn: Grid::spacing (1 where it is missing, zero or
/// non-finite), with the sign of the geotransform for georeferenced rasters (north stays up),
/// and, for geographic CRSs, degrees converted to metres at the central latitude so that
/// heights in metres keep their true proportion.
double displaySpacing(const grid::Grid& g, std::size_t axis);

/// A vertical exaggeration that makes relief readable: 1 when the value range is between 5 %
/// and 50 % of the larger horizontal extent (natural proportions already read well), otherwise
/// the 1-2-5 step nearest to making it 12 % (extents from displaySpacing()). 1 for flat or empty data. \p g must be 2-D
/// (displayRank 2).
double defaultExaggeration(const grid::Grid& g);
/// The same for values spanning \p range (a viewed stream's: its header's, not its first channel's).
double defaultExaggeration(const grid::Grid& g, std::pair<double, double> range);

/// Triangulates a 2-D grid (displayRank 2) as a height field: two triangles per cell whose four
/// corners are valid, one when exactly three are (no-data and non-finite samples are never
/// drawn). Normals by central differences in world units (one-sided at borders and next to
/// no-data), colours from \p colorMap by height. Grids with more than \p maxVertices
/// samples are subsampled by a uniform stride.
/// \p range, if given, replaces the grid's own value range for the height offset and colours
/// (so successive reconstructions of one dataset share heights and colours). \p colorMap names
/// the colours (ColorMap::named(), over that range).
SurfaceMesh buildHeightField(const grid::Grid& g, double exaggeration,
                             std::size_t maxVertices = 4'000'000,
                             std::optional<std::pair<double, double>> range = std::nullopt,
                             const QString& colorMap = "terrain");

/// Index of the middle slice along \p axis of a 3-D grid (dims[axis] / 2).
std::size_t middleSlice(const grid::Grid& g, int axis = 2);

/// Grey-scale image of slice \p index along \p axis (0 … 2) of a 3-D grid (displayRank 3),
/// values mapped linearly from the whole volume's valid range to black … white. \p index must
/// be < dims[axis].
SliceImage buildSlice(const grid::Grid& g, std::size_t index, int axis = 2);

} // namespace splinewave::ui
