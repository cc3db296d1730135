// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The studio's bridge to the core's adaptive terrain meshing (paper §4.2): for a decoded 2-D
/// stream, the mesh after each arriving channel — progressive (mesh::ProgressiveRefiner, eq. 9,
/// the tree never shrinks) or one shot (mesh::meshTerrain on the current function) — with the
/// project's ε0 and constraint polylines. Runs on a worker thread; not thread-safe itself.
#include "splinewave/grid/grid.hpp"
#include "splinewave/app/terrain_meshing.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/ui/project.hpp"

#include <memory>

namespace splinewave::ui {

/// What the Reconstruction panel asks for, resolved against a dataset.
struct TerrainMeshing {
  bool enabled = false;     ///< a 2-D dataset and the "adaptive" triangulation
  bool progressive = true;
  double epsilon0 = 0.01;   ///< fraction of the value range
  std::vector<constraint::Polyline> constraints; ///< rank 2, values filled in
  /// The rest of the project's reconstruction settings (simplify, split test, budget, …);
  /// epsilon0 and progressive above take precedence.
  app::MeshSettings mesh = app::meshSettings(app::defaults(app::kReconstruction));
};

/// The meshing of \p project for \p dataset (constraint values from the decoder's lossless
/// polylines when \p decoded has them in the same order, else bilinear from \p dataset).
TerrainMeshing terrainMeshing(const Project& project, const grid::Grid& dataset,
                              const std::vector<constraint::Polyline>& decoded = {});

/// The application layer's meshing settings for \p meshing (the schema's defaults otherwise: the
/// studio meshes as `splinewave mesh --epsilon-rel ε0 [--progressive]` does).
app::MeshSettings meshSettingsOf(const TerrainMeshing& meshing);

/// Meshes successive channel counts of one stream.
class TerrainReconstructor {
public:
  explicit TerrainReconstructor(TerrainMeshing meshing);
  ~TerrainReconstructor();

  /// The mesh of the first \p channels channels of \p decoder (which must have decoded them);
  /// null if meshing is disabled. Progressive: refines up to step channels − 1 (steps already
  /// done are not redone; asking for fewer channels than before restarts the tree).
  std::shared_ptr<const mesh::TriMesh> meshAt(const stream::StreamDecoder& decoder, int channels);
  /// The meshing it was made with.
  const TerrainMeshing& meshing() const { return m_meshing; }

private:
  TerrainMeshing m_meshing;
  std::unique_ptr<app::TerrainMesher> m_mesher;
};

} // namespace splinewave::ui
