// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A view of a stream whose cost follows the screen, not the data (issue 12): the continuous
/// B-spline of the first channels evaluated on a lattice no finer than what is shown, spanning
/// the grid's whole domain. The field can be evaluated anywhere (paper eqs. 10–12) — that is the
/// representation's point — so a 13.9 M-sample DEM is drawn from a lattice of the viewport's
/// size, and its first channel costs the same as a small grid's.
///
/// The lattice has L_a points on axis a, the first and last on the grid's first and last
/// samples; a step is s_a = (N_a − 1) / (L_a − 1) samples of the grid. Its grid carries the
/// source's metadata with the spacing (and the georeference / NIfTI axes) scaled by s_a, so it
/// sits exactly where the full grid does in the world.
#include "splinewave/grid/grid.hpp"
#include "splinewave/grid/sub_lattice.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace splinewave::app {

/// The lattice a view evaluates (grid/sub_lattice.hpp): points per axis of the original grid and
/// the grid samples per lattice step.
using ViewLattice = grid::SubLattice;

/// grid::subLattice(): no finer than \p maxPerAxis points on any axis and \p maxPoints in all
/// (0: no limit), the aspect ratio kept; a grid within both limits is its own lattice.
inline ViewLattice viewLattice(std::span<const std::size_t> dims, std::size_t maxPerAxis, std::size_t maxPoints = 0) {
  return grid::subLattice(dims, maxPerAxis, maxPoints);
}

/// The continuous function of the first \p channels channels of \p decoder (which must have
/// decoded them), in data units, addressed in \p lattice's index coordinates.
wavelet::BSplineField viewField(const stream::StreamDecoder& decoder, std::size_t channels, const ViewLattice& lattice);
/// \p gridField (decoder.field(), in the grid's sample coordinates; \p header its stream's)
/// addressed in \p lattice's index coordinates, as viewField gives it.
wavelet::BSplineField viewField(const stream::StreamHeader& header, wavelet::BSplineField gridField, const ViewLattice& lattice);

/// \p field (from viewField) on \p lattice (the whole domain, or a window of it: grid::windowLattice): a grid with the stream's metadata (spacing,
/// origin, georeference, NIfTI geometry scaled to the lattice; source type; no-data where the
/// nearest grid sample has none). For a full lattice the values are those of decoder.grid().
grid::Grid evaluateView(const stream::StreamDecoder& decoder, const wavelet::BSplineField& field,
                        const ViewLattice& lattice);

/// evaluateView for a field in the grid's own sample coordinates (decoder.field(channels), not
/// scaled to a lattice): the same grid, without a copy of the field per lattice — what a view that
/// evaluates several lattices from one channel's field (a zoomed-in patch) uses.
grid::Grid evaluateGridField(const stream::StreamDecoder& decoder, const wavelet::BSplineField& gridField,
                             const ViewLattice& lattice);

} // namespace splinewave::app
