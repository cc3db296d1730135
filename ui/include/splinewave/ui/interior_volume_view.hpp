// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The interior volume of a 3-D dataset for the studio (paper §5.2, Fig. 16b): the core's
/// adaptive tetrahedra (mesh::OctreeRefiner one-shot + mesh::octreeTetSplit, as the CLI's
/// `mesh` command) cut at the isovalue by implicit::splitVolume, and its display as shrunken
/// tetrahedra (each tetrahedron's 4 faces scaled about its centroid), optionally cut by an
/// axis-aligned clip plane. Worker thread.
#include "splinewave/implicit/method.hpp"
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <cstddef>
#include <vector>

namespace splinewave::ui {

/// The CLI's default ε of volume meshing, a fraction of the value range.
inline constexpr double kInteriorVolumeEpsilon = 0.1;

/// The part f > τ of the adaptive tetrahedral mesh of \p field (rank 3) on a grid of \p dims
/// samples with \p levels transform levels (TransformPlan::layout.levels): one-shot octree
/// insertion with ε = \p relativeEpsilon × value range, the conforming octree split, then
/// implicit::splitVolume at \p tau with \p method. Sample-index coordinates. Throws what the
/// core throws.
mesh::TetMesh interiorVolume(const wavelet::BSplineField& field, const std::vector<std::size_t>& dims, int levels,
                             double tau, implicit::Method method,
                             double relativeEpsilon = kInteriorVolumeEpsilon, double surfaceTolerance = 0.01);

/// An axis-aligned clip plane: tetrahedra whose centroid lies beyond \p position (a fraction
/// 0 … 1 of the grid's extent along \p axis, 0 = x) are dropped; position 1 keeps everything.
struct VolumeClip {
  int axis = 2;
  double position = 1.0;
};

/// True if the centroid \p c of a tetrahedron of a grid of \p dims samples survives \p clip.
bool keptByClip(const std::array<double, 3>& c, const std::vector<std::size_t>& dims, const VolumeClip& clip);

/// The tetrahedra of \p tets that survive \p clip as a triangle mesh of shrunken tetrahedra:
/// 4 fresh vertices per tetrahedron at centroid + \p scale × (vertex − centroid), 4 outward
/// faces; the value property carries the tetrahedron's vertex values.
mesh::TriMesh shrunkenTetrahedra(const mesh::TetMesh& tets, const std::vector<std::size_t>& dims,
                                 const VolumeClip& clip, double scale = 0.8);

} // namespace splinewave::ui
