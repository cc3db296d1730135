// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A coarser lattice over a grid's domain (issue 12): what a view evaluates from the B-spline
/// (app/view_lattice.hpp) and what a preview reads from a file (io/grid_preview.hpp), so that
/// the first picture of a grid of any size costs what the screen shows.
///
/// The lattice has L_a points on axis a, the first and last on the grid's first and last
/// samples; a step is s_a = (N_a − 1) / (L_a − 1) samples of the grid, so lattice point l lies at
/// grid position l · s_a (its nearest sample: round(l · s_a)).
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
  /// True if the lattice is the grid's own samples.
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

/// What a reader asks once it knows a file's dims (x first): the lattice of the samples to read.
using LatticeChoice = std::function<SubLattice(const std::vector<std::size_t>& dims)>;

/// Rescales \p g's geometry (spacing, GDAL geotransform, NIfTI sform axes) for samples \p step
/// times farther apart, keeping sample 0 where it is (Grid::origin and the world position of
/// sample 0's centre unchanged).
void scaleSampleGeometry(Grid& g, const std::vector<double>& step);

} // namespace splinewave::grid
