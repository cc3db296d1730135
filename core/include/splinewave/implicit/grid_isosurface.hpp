// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Full-resolution isosurfaces of a 3-D grid (paper §5.2 and its baselines, Figs. 19, 20),
/// streamed cube by cube without building a tetrahedral mesh: marching tetrahedra on the Kuhn
/// tetrahedralization of the lattice (mesh::uniformGridTetMesh gives the same tetrahedra), with
/// B-spline or linear crossings, and marching cubes with linear crossings.
#include "splinewave/grid/nd_array.hpp"
#include "splinewave/implicit/indexed_surface.hpp"
#include "splinewave/implicit/method.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace splinewave::implicit {

/// The isosurface f = τ of the lattice values \p values (rank 3, dims {nx, ny, nz} ≥ 2, x fastest;
/// point (i, j, k) at sample-index coordinates (i, j, k)). Vertices are classified interior when
/// value > τ. One vertex per crossed lattice edge, shared by all its triangles; normals (right-
/// hand rule) point toward decreasing f.
/// - Method::BSpline: marching tetrahedra, 6 Kuhn tetrahedra per cube (19 edges), crossings on
///   \p field (rank 3; must be the function the values sample: interpolatingField(values), or
///   the finest level of the wavelet transform, equals the samples at the lattice points; for a
///   coarser level pass latticeValues(field, dims) as \p values) by the edge-polynomial search
///   of LatticeEdgeSpline.
/// - Method::Linear: the same marching tetrahedra with linear interpolation (\p field unused).
/// - Method::MarchingCubes: marching cubes (12 axis edges, marchingCubesTable()), linear.
/// - Method::BSplineCubes: the same marching cubes with the BSpline crossings.
/// Memory: the output, allocated once at its exact size (a first pass counts every chunk's
/// vertices and triangles, flying-edges fashion), plus per chunk being extracted two planes of
/// edge→vertex ids (3 · nx · ny for marching cubes, 7 · nx · ny for the tetrahedra, 4 bytes
/// each) and 2 · ny row trims. At a τ that is not a sample value, marching cubes gives exactly
/// VTK's vtkMarchingCubes / vtkFlyingEdges3D triangle and vertex counts (measured on the MRI at
/// τ = 39.5); at a sample value VTK counts f = τ as inside, this namespace as outside.
/// \p threads (0: one per hardware thread) extract chunks of cube layers in parallel; the
/// output is the same for every thread count: one vertex per crossed lattice edge, numbered in a
/// sweep over the planes (plane 0's in-plane edges, then per cube layer k the edges rising from
/// plane k and the in-plane edges of plane k + 1; each plane row by row, direction by direction,
/// x increasing), triangles cube layer by layer, row by row.
/// Throws InvalidArgument for a wrong rank or dims, or BSpline without a rank-3 field.
IndexedSurface gridIsosurface(const grid::NdArray& values, const wavelet::BSplineField* field, double tau,
                              Method method = Method::BSpline, unsigned threads = 0);
/// The same on values held elsewhere (axis 0 fastest, dims[0] · dims[1] · dims[2] of them): a
/// grid's samples without an NdArray copy of them.
IndexedSurface gridIsosurface(std::span<const double> values, const std::array<std::size_t, 3>& dims,
                              const wavelet::BSplineField* field, double tau, Method method = Method::BSpline,
                              unsigned threads = 0);

/// gridIsosurface() with a B-spline method (BSpline or BSplineCubes: the crossings come from
/// \p field) from the lattice's inside flags alone, inside[i] = (value i > tau) with the values
/// as the other overloads take them: the same surface, bit for bit, at 1 byte a lattice point
/// instead of the float64 lattice (the values can be produced slab by slab and dropped). Throws
/// InvalidArgument for another method, flags that do not match \p dims, or a flag other than 0 / 1.
IndexedSurface gridIsosurface(const std::vector<std::uint8_t>& inside, const std::array<std::size_t, 3>& dims,
                              const wavelet::BSplineField& field, double tau, Method method, unsigned threads = 0);

/// Receives a surface piece by piece: \p points continue the points given before (their ids
/// count on), \p triangles index any point given so far, this piece's included.
using SurfaceSink = std::function<void(std::span<const std::array<double, 3>> points,
                                       std::span<const std::array<std::uint32_t, 3>> triangles)>;

/// The flags overload streamed: the same points and triangles, in the same order, handed to
/// \p sink chunk of cube layers by chunk (in order, from one thread at a time) instead of
/// returned. Memory: the chunks being extracted or waiting for one below them, not the surface.
/// Throws as that overload, and whatever \p sink throws (the extraction then stops).
void gridIsosurface(const std::vector<std::uint8_t>& inside, const std::array<std::size_t, 3>& dims,
                    const wavelet::BSplineField& field, double tau, Method method, const SurfaceSink& sink,
                    unsigned threads = 0);

/// \p field's values at the lattice points (i, j, k), 0 ≤ i < dims[0] …: the vertex values a
/// coarser-level field gives the lattice (separable evaluation).
grid::NdArray latticeValues(const wavelet::BSplineField& field, const std::vector<std::size_t>& dims);

} // namespace splinewave::implicit
