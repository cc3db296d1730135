// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Isolines of a 2-D field on its full sample lattice (paper §5.1) without building a mesh: the
/// same polylines, in the same order, as extractIsolines() on mesh::uniformGridTriMesh(dims,
/// values) (every cell split by its (i, j)–(i + 1, j + 1) diagonal), in a row sweep whose memory
/// is the crossings plus a few rows — not the 300-odd bytes per sample of the triangle mesh.
#include "splinewave/implicit/method.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace splinewave::implicit {

/// The isolines f = τ for every τ in \p taus of the lattice \p values (dims {nx, ny}, x fastest,
/// sample (i, j) at (i, j)); crossings as extractIsolines() places them (Method::BSpline on
/// \p field, rank 2; Linear / MarchingCubes: linear in the sample values). Throws
/// InvalidArgument for dims that are not 2-D with ≥ 2 samples per axis, a values size that does
/// not match, bspline-mc, or BSpline without a rank-2 field.
std::vector<mesh::Polyline3> latticeIsolines(std::array<std::size_t, 2> dims, std::span<const double> values,
                                             const wavelet::BSplineField* field, std::span<const double> taus,
                                             Method method = Method::BSpline);

/// latticeIsolines() with Method::BSpline from the samples' interior flags alone
/// (\p inside[t][i] = isInterior(value i, taus[t]), one set per isovalue): the same polylines,
/// bit for bit, at 1 byte a sample instead of the float64 lattice. Throws InvalidArgument for
/// flags that do not match the dims or the isovalues, or a field that is not 2-D. The flags are
/// taken (move them in): each set is freed once its isovalue's lattice is swept.
std::vector<mesh::Polyline3> latticeIsolines(std::array<std::size_t, 2> dims, std::vector<std::vector<std::uint8_t>> inside,
                                             const wavelet::BSplineField& field, std::span<const double> taus);

} // namespace splinewave::implicit
