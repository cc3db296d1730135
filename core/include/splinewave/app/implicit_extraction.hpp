// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Implicit reconstructions (paper §5) for every front end: isolines of 2-D data on a triangle
/// mesh, isosurfaces of volumes on the lattice or on adaptive tetrahedra, interior / exterior
/// regions and volumes — crossings found on the continuous B-spline (or the linear / marching
/// cubes baselines) — and how far the result lies from the spline's level set.
#include "splinewave/app/geometry_output.hpp"
#include "splinewave/app/report.hpp"
#include "splinewave/app/settings.hpp"
#include "splinewave/app/source.hpp"
#include "splinewave/implicit/indexed_surface.hpp"
#include "splinewave/implicit/interior_volume.hpp"
#include "splinewave/implicit/regions.hpp"
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/mesh/tri_mesh.hpp"

#include <string>
#include <vector>

namespace splinewave::app {

/// Isolines f = τ for every isovalue of \p implicit on \p mesh (a terrain mesh in sample-index
/// coordinates) of the function \p field.
std::vector<mesh::Polyline3> isolines(const mesh::TriMesh& mesh, const wavelet::BSplineField& field,
                                      const ImplicitSettings& implicit);

/// Isolines for every isovalue of \p implicit of a terrain source's final function: on its
/// adaptive mesh (buildTerrainMesh, constraints from \p geojsonPath) when \p mesh says adaptive,
/// else on the full lattice of samples without building a mesh (implicit::latticeIsolines: the
/// same lines as on the every-sample triangulation, at a fraction of its memory). Reports
/// `mesh_vertices` / `mesh_triangles` of the triangulation used and the timings. From a source
/// opened without its samples, the crossings are on the function and the samples give only the
/// interior flags, read with finalField() by Source::readSamplesOnce (which releases the decoded
/// channels of a source that owns its decoder) — the same in isosurfaces() and
/// writeIsosurfaces().
std::vector<mesh::Polyline3> terrainIsolines(const Source& source, const MeshSettings& mesh, const std::string& geojsonPath,
                                             const ImplicitSettings& implicit, Report& report);

/// One isosurface per isovalue of a volume source: on the full lattice (every sample) unless
/// \p mesh says adaptive, then by marching tetrahedra on buildVolumeMesh's tetrahedra (whose
/// report keys go into \p report). Throws InvalidSetting("method") for marching cubes on an
/// adaptive mesh.
std::vector<implicit::IndexedSurface> isosurfaces(const Source& source, const MeshSettings& mesh,
                                                  const std::string& geojsonPath, const ImplicitSettings& implicit,
                                                  Report& report);

/// What writeIsosurfaces() wrote.
struct IsosurfaceFile {
  GeometryCounts counts;       ///< counts.triangles == 0: nothing found, nothing written
  double levelSetDistance = 0; ///< the largest levelSetDistance() over the surfaces
};
/// isosurfaces() written to \p path (a geometry format, geometry_output.hpp; one triangle set per
/// isovalue) with their largest level-set distance. Into an OBJ file the full-lattice surfaces of
/// a source opened without its samples (B-spline crossings from the interior flags) stream from
/// the extraction to the file chunk by chunk (mesh::ObjStreamWriter): the surfaces are never held,
/// nor their world copy or text; otherwise they are collected, then written by writeGeometry.
/// The final field is dropped before the collected surfaces are written. Nothing is written when
/// no isovalue gives a triangle. Reports the timings; throws as isosurfaces() and writeGeometry().
IsosurfaceFile writeIsosurfaces(const std::string& path, const Source& source, const MeshSettings& mesh,
                                const std::string& geojsonPath, const ImplicitSettings& implicit, Report& report);
/// The isosurface of one τ on the full lattice: \p lattice holds the values at every sample (the
/// samples, or implicit::latticeValues of \p field), crossings on \p field.
implicit::IndexedSurface latticeIsosurface(const wavelet::BSplineField& field, const grid::NdArray& lattice, double tau,
                                           implicit::Method method);

/// Largest distance estimate |f(v) − τ| / |∇f(v)| (sample units) over the vertices of \p surface
/// on the B-spline \p field; 0 for an empty surface.
double levelSetDistance(const implicit::IndexedSurface& surface, const wavelet::BSplineField& field, double tau);
/// The same over the crossing points of polylines.
double levelSetDistance(const std::vector<mesh::Polyline3>& lines, const wavelet::BSplineField& field, double tau);

/// Interior (f > τ) and exterior triangles of \p mesh cut along the isoline (Fig. 16a).
implicit::Regions regions(const mesh::TriMesh& mesh, const wavelet::BSplineField& field, double tau,
                          implicit::Method method);
/// Interior and exterior tetrahedra of \p tets cut along the isosurface (Table 3, Fig. 16b).
/// With \p tolerance > 0 and the B-spline method the tetrahedra τ crosses are bisected until the
/// cut is within the tolerance (samples) of the level set, and the reported side volumes are the
/// spline's (implicit::splitVolume).
implicit::Volumes volumes(const mesh::TetMesh& tets, const wavelet::BSplineField& field, double tau,
                          implicit::Method method, double tolerance = implicit::kDefaultSurfaceTolerance);

} // namespace splinewave::app
