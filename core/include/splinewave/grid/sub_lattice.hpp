// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A coarser lattice over a grid's domain (issue 12): what a view evaluates from the B-spline
/// (app/view_lattice.hpp) and what a preview reads from a file (io/grid_preview.hpp), so that
/// the first picture of a grid of any size costs what the screen shows.
///
/// The lattice has L_a points on axis a, the first and last on the grid's first and last
/// samples; a step is s_a = (N_a − 1) / (L_a − 1) samples of the grid, so lattice point l lies at
/// grid position l · s_a (its nearest sample: round(l · s_a)). A window lattice (windowLattice)
/// spans part of the domain instead: its point l lies at grid position f_a + l · s_a, f_a its
/// first sample — what a view zoomed in on part of the grid evaluates.
#include "splinewave/grid/grid.hpp"

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace splinewave::grid {

/// Points per axis of the original grid (its rank; axes of one sample stay one) and the grid
/// samples per lattice step (1 on an axis taken at every sample).
struct SubLattice {
  std::vector<std::size_t> dims;
  std::vector<double> step;
  /// Grid position of lattice point 0 on each axis (a window's first sample); empty: 0 on every
  /// axis (a lattice over the whole domain).
  std::vector<double> first;
  /// Grid position of lattice point 0 on \p axis.
  double firstPosition(std::size_t axis) const { return axis < first.size() ? first[axis] : 0.0; }
  /// Grid position \p x on \p axis in this lattice's index coordinates ((x − f_a) / s_a).
  double latticePosition(std::size_t axis, double x) const { return (x - firstPosition(axis)) / step[axis]; }
  /// True if the lattice is the grid's own samples (every step 1, from sample 0).
  bool full() const;
  std::size_t size() const;
  /// The grid sample nearest lattice point \p l on axis \p axis of a grid with \p n samples there.
  std::size_t nearestSample(std::size_t axis, std::size_t l, std::size_t n) const;
  bool operator==(const SubLattice&) const = default;
};

/// The lattice of a grid of \p dims no finer than \p maxPerAxis points on any axis and
/// \p maxPoints points in all (0: no limit), scaled by the same factor on every axis with more
/// than one sample (the aspect ratio kept); a grid within both limits is its own lattice.
/// Throws InvalidArgument if \p maxPerAxis < 2.
SubLattice subLattice(std::span<const std::size_t> dims, std::size_t maxPerAxis, std::size_t maxPoints = 0);

/// The lattice over the window [lo_a, hi_a] (grid positions, clamped to the grid and widened to
/// whole samples, at least one sample wide on every axis with more than one) of a grid of
/// \p dims, no finer than \p maxPerAxis points on any axis and never finer than the samples,
/// the aspect ratio kept: the lattice a view zoomed in on the window evaluates. \p lo and \p hi
/// have the grid's rank (axes of one sample are ignored). Throws InvalidArgument naming the axis
/// if lo > hi, a bound is not finite, the ranks differ or \p maxPerAxis < 2.
SubLattice windowLattice(std::span<const std::size_t> dims, std::span<const double> lo, std::span<const double> hi,
                         std::size_t maxPerAxis);

/// What a reader asks once it knows a file's dims (x first): the lattice of the samples to read.
using LatticeChoice = std::function<SubLattice(const std::vector<std::size_t>& dims)>;

/// Rescales \p g's geometry (spacing, GDAL geotransform, NIfTI sform axes) for samples \p step
/// times farther apart, keeping sample 0 where it is (Grid::origin and the world position of
/// sample 0's centre unchanged).
void scaleSampleGeometry(Grid& g, const std::vector<double>& step);

/// Places \p g's geometry on \p lattice: moves sample 0 to the lattice's first point (Grid::origin,
/// the GDAL geotransform and the NIfTI sform / qform offsets, so the world position of every
/// lattice point is the grid's at that position), then scaleSampleGeometry(g, lattice.step).
void placeOnSubLattice(Grid& g, const SubLattice& lattice);

} // namespace splinewave::grid
