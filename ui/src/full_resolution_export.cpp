// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/ui/full_resolution_export.hpp"

#include "splinewave/app/implicit_extraction.hpp"
#include "splinewave/app/report.hpp"
#include "splinewave/app/source.hpp"
#include "splinewave/app/terrain_meshing.hpp"
#include "splinewave/error.hpp"
#include "splinewave/implicit/indexed_surface.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/ui/implicit_reconstruction.hpp"
#include "splinewave/ui/terrain_reconstruction.hpp"

#include <span>

namespace splinewave::ui {

app::GeometryCounts writeFullResolutionMesh(const std::vector<std::uint8_t>& stream, const std::string& name,
                                         const Project& project, const std::string& path,
                                         const std::atomic<bool>& cancelled) {
  auto decoder = std::make_shared<stream::StreamDecoder>();
  decoder->feed(stream);
  if (const codec::Status st = decoder->finish(); !st.ok)
    throw FileError(name, st.message + " (byte offset " + std::to_string(st.byteOffset) + ")");
  const app::Source source = app::streamSource(decoder, 0, name);
  app::ImplicitSettings implicit;
  implicit.isovalues = project.implicit.isovalues;
  implicit.method = implicitMethod(project.implicit.method);
  implicit.automatic = project.implicit.method == "auto";
  app::Report report;
  if (source.kind == app::DatasetKind::Terrain) {
    app::checkGeometryPath(path, false);
    const app::MeshSettings settings = meshSettingsOf(terrainMeshing(project, source.samples, decoder->constraints()));
    const mesh::TriMesh m = app::buildTerrainMesh(source, settings, "", report);
    if (cancelled) return {};
    std::vector<mesh::Polyline3> lines;
    if (!implicit.isovalues.empty()) lines = app::isolines(m, source.finalField(), implicit);
    if (cancelled) return {};
    return app::writeGeometry(path, source.samples, {.triangles = &m, .lines = lines});
  }
  if (source.kind == app::DatasetKind::Volume) {
    app::checkGeometryPath(path, false);
    if (implicit.isovalues.empty())
      throw InvalidArgument("no isovalue: add one in the Implicit panel to export the volume's isosurface");
    implicit.isovalues.resize(1);
    app::MeshSettings lattice;
    lattice.triangulation = app::Triangulation::Full; // the isosurface through every sample
    const std::vector<implicit::IndexedSurface> s = app::isosurfaces(source, lattice, "", implicit, report);
    if (cancelled || s.empty()) return {};
    const mesh::TriMesh m = implicit::toTriMesh(s.front(), implicit.isovalues.front());
    if (cancelled) return {};
    return app::writeGeometry(path, source.samples, {.triangles = &m});
  }
  throw InvalidArgument(name + ": a full-resolution mesh is made for terrain and volumes");
}

bool writeFullResolutionGrid(const std::vector<std::uint8_t>& stream, const std::string& name, const std::string& path,
                              const std::atomic<bool>& cancelled) {
  const grid::Grid g = stream::decodeGrid(stream, name, 0);
  if (cancelled) return false;
  io::writeGrid(g, path);
  return true;
}

} // namespace splinewave::ui
