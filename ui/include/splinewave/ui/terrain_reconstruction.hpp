// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The studio's bridge to the core's adaptive terrain meshing (paper §4.2): for a decoded 2-D
/// stream, the mesh after each arriving channel — progressive (mesh::ProgressiveRefiner, eq. 9,
/// the tree never shrinks) or one shot (mesh::meshTerrain on the current function) — with the
/// project's ε0 and constraint polylines. Runs on a worker thread; not thread-safe itself.
///
/// Progressive channels cost what the refinement costs plus one OpenMesh mesh written straight
/// from the refiner's lattice triangles: no second mesh inside the refiner, no copy (OpenMesh
/// meshes have no move constructor, so every hand-over by value was a full copy), and the
/// connectivity from the half-edge twins (mesh::latticeTwins) instead of a search per face.
/// With constraint polylines (off-lattice vertices) the refiner's own mesh is used.
///
/// The channels the studio shows need no OpenMesh mesh at all (issue 14 item 2): refine, then
/// latticeTerrain() takes the step's triangles and heights (LatticeTerrain, whose mesh is built
/// only when an export or a panel asks), and earlierTriangles() hands out the last earlier
/// step's triangles within a triangle budget, which draw a channel over the budget at its
/// heights instead of a one-shot display mesh.
#include "splinewave/grid/grid.hpp"
#include "splinewave/app/terrain_meshing.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/ui/lattice_terrain.hpp"
#include "splinewave/ui/project.hpp"
#include "splinewave/ui/work_clock.hpp"

#include <memory>
#include <utility>
#include <vector>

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

/// What the last meshAt cost on the calling worker thread.
struct TerrainChannelCost {
  int channels = 0;
  std::size_t triangles = 0;
  WorkTime refine; ///< the channel's function, its refinement (progressive: the tree and its lattice triangles) or one-shot meshing
  WorkTime mesh;   ///< the OpenMesh mesh of those triangles (no-data faces dropped), or their LatticeTerrain snapshot
};

/// Meshes successive channel counts of one stream.
class TerrainReconstructor {
public:
  explicit TerrainReconstructor(TerrainMeshing meshing);
  ~TerrainReconstructor();

  /// The mesh of the first \p channels channels of \p decoder (which must have decoded them);
  /// null if meshing is disabled. Progressive: refines up to step channels − 1 (steps already
  /// done are not redone; asking for fewer channels than before restarts the tree).
  std::shared_ptr<const mesh::TriMesh> meshAt(const stream::StreamDecoder& decoder, int channels);
  /// meshAt in two halves: refine returns the number of triangles the mesh will have when that
  /// is known before it is built (progressive without constraints or no-data to drop; 0
  /// otherwise), buildMesh then builds it (may run on another thread; one call per refine).
  /// \p channelField: decoder.field(channels) when the caller has made it already (else made here).
  std::size_t refine(const stream::StreamDecoder& decoder, int channels,
                     const wavelet::BSplineField* channelField = nullptr);
  std::shared_ptr<const mesh::TriMesh> buildMesh();
  /// After refine, instead of buildMesh: the step's lattice triangles and heights, a snapshot
  /// whose mesh is built on demand (lastCost().mesh is the snapshot's cost). Null unless the step
  /// is drawn from the lattice as it is (progressive, no constraint polylines, no no-data).
  std::shared_ptr<const LatticeTerrain> latticeTerrain();
  /// The triangles of the last step before the one refined that latticeTerrain() took and that
  /// has at most \p budget of them (≤ kMaxDisplayTriangles are kept); null if none.
  std::shared_ptr<const LatticeTriangles> earlierTriangles(std::size_t budget) const;
  /// The meshing it was made with.
  const TerrainMeshing& meshing() const { return m_meshing; }
  /// The cost of the last meshAt.
  const TerrainChannelCost& lastCost() const { return m_cost; }
  /// OpenMesh meshes built so far (one per meshAt; tests check that none is built twice or copied).
  std::size_t meshesBuilt() const { return m_meshesBuilt; }

private:
  TerrainMeshing m_meshing;
  std::unique_ptr<app::TerrainMesher> m_mesher;
  TerrainChannelCost m_cost;
  std::size_t m_meshesBuilt = 0;
  const mesh::TerrainMesh* m_refinerMesh = nullptr; ///< refine's result when it built the mesh itself
  std::vector<std::uint8_t> m_noData;               ///< the stream's no-data mask (buildMesh)
  bool m_lattice = false; ///< the last refine can be drawn from its lattice triangles
  /// Steps latticeTerrain() took with at most kMaxDisplayTriangles triangles: (channels, triangles).
  std::vector<std::pair<int, std::shared_ptr<const LatticeTriangles>>> m_earlier;
};

} // namespace splinewave::ui
