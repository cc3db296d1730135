// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Point insertion for parametric surfaces (paper §4.3, Figs. 15 and 17): a grid with dims
/// {nu, nv, 3} whose last axis stacks the x, y and z coordinate grids (the goblet). The three
/// coordinate functions are treated separately — each gets its own quadtree insertion and so its
/// own label field (kept vertices) — the three label fields are combined by Boolean OR (a cell is
/// split when any coordinate asks for it), the union is triangulated crack-free in parameter
/// space (u, v) = (i, j) and mapped to 3-D. With the guarantee every sample point s(u, v) lies
/// within ε of the mesh's linear interpolant in every coordinate (so within √3 ε in 3-D).
#include "splinewave/grid/grid.hpp"
#include "splinewave/mesh/quadtree_insertion.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <array>
#include <span>
#include <vector>

namespace splinewave::parametric {

struct SurfaceInsertionSettings {
  double epsilon0 = 0.01;          ///< threshold per coordinate
  bool relativeToDiagonal = true;  ///< ε = epsilon0 · bounding-box diagonal of the sample points; else absolute
  mesh::SplitTest splitTest = mesh::SplitTest::AllSamples;
  bool guarantee = true;
  int levels = -1;                 ///< as mesh::InsertionSettings::levels
};

struct SurfaceMesh {
  mesh::TriMesh mesh;                             ///< points (x, y, z); value property z
  std::array<std::vector<std::uint8_t>, 3> labels;///< each coordinate's kept vertices (nu · nv)
  mesh::Quadtree tree;                            ///< the OR-combined tree; tree.kept() = OR of labels (+ repair)
  std::vector<std::int32_t> vertexSample;         ///< per mesh vertex: linear (u, v) index
  double epsilon = 0.0;                           ///< per-coordinate threshold used
  double diagonal = 0.0;                          ///< bounding-box diagonal of the samples
  double maxError = 0.0;   ///< max over samples of the 3-D distance to the mesh's interpolant at its (u, v)
  std::size_t fullGridTriangles = 0;              ///< 2 (nu − 1)(nv − 1)
};

/// One-shot on the samples of \p grid (dims {nu, nv, 3}, nu, nv ≥ 2). Throws InvalidArgument
/// for other dims or epsilon0 < 0.
SurfaceMesh insertSurfacePoints(const grid::Grid& grid, const SurfaceInsertionSettings& settings);

/// One-shot on three reconstructed coordinate functions (x, y, z fields in (u, v) sample
/// coordinates, e.g. each component's StreamDecoder::field or GridFunction), evaluated at every
/// sample of an \p nu × \p nv parameter grid.
SurfaceMesh insertSurfacePoints(std::span<const wavelet::BSplineField> xyz, std::size_t nu, std::size_t nv,
                                const SurfaceInsertionSettings& settings);

/// One-shot on lattice values with 3 components. The core of both overloads above.
SurfaceMesh insertSurfacePoints(const mesh::LatticeValues& xyz, const SurfaceInsertionSettings& settings);

} // namespace splinewave::parametric
