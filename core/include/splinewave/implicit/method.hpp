// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// How the implicit reconstructions (paper §5) place a crossing on an edge, and which surface
/// extractor runs on a grid.
#include <string>
#include <string_view>

namespace splinewave::implicit {

/// - BSpline: the crossing of f = τ on the continuous B-spline along the edge, by a bracketed
///   (safeguarded Newton / bisection) search — the paper's method (§5.1, §5.2).
/// - Linear: linear interpolation of the two vertex values (the classic baseline).
/// - MarchingCubes: on a grid, Lorensen–Cline marching cubes with linear interpolation; on an
///   existing triangle or tetrahedral mesh it means the same as Linear.
/// - BSplineCubes: on a grid, marching cubes with the BSpline crossings on its 12 axis edges —
///   vertices on the B-spline's level set like BSpline, a third of the vertices and triangles of
///   its Kuhn tetrahedra (grids only: the mesh crossings reject it).
enum class Method { BSpline, Linear, MarchingCubes, BSplineCubes };

/// "bspline", "linear", "mc", "bspline-mc" → Method; throws InvalidArgument naming \p name
/// otherwise.
Method parseMethod(std::string_view name);
/// The name parseMethod accepts for \p method.
std::string methodName(Method method);

/// Largest error of a B-spline crossing's edge parameter t ∈ [0, 1] (the search stops when the
/// bracket is narrower): 1e-13 of the edge length.
inline constexpr double kCrossingTolerance = 1e-13;

} // namespace splinewave::implicit
