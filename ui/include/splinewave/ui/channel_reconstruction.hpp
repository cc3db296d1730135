// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The studio's recipes, run on worker threads: compress the dataset with the project's settings
/// and reconstruct what is shown from all channels, or reconstruct successive channel counts of a
/// stream (grid, adaptive terrain mesh or curve segments, and for the channel count shown its
/// isolines / isosurface / interior volume and the prepared viewport geometry). They chain the
/// application layer's calls (splinewave::app, via TerrainReconstructor and
/// reconstructImplicit); Computation (computation.hpp) runs them and applies their results.
#include "splinewave/compress/compressor.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/mesh/curve_insertion.hpp"
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/ui/draw_target.hpp"
#include "splinewave/ui/project.hpp"
#include "splinewave/ui/work_clock.hpp"

#include <QtGlobal>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace splinewave::app {
struct ParametricStreams;
}

namespace splinewave::ui {

class TerrainReconstructor;
class LatticeTerrain; // lattice_terrain.hpp
using app::ParametricStreams; // splinewave/app/parametric_streams.hpp

/// One reconstructed channel count: its grid, meshes and error against the dataset.
struct ChannelResult {
  int channels = 0;
  quint64 bytes = 0; ///< bytes of the stream up to the end of this channel
  std::shared_ptr<const grid::Grid> grid;
  std::shared_ptr<const mesh::TriMesh> mesh; ///< adaptive terrain mesh or isosurface, null if none
  /// A progressive terrain step drawn from its lattice triangles (then mesh is null: the
  /// LatticeTerrain builds it on demand).
  std::shared_ptr<const LatticeTerrain> terrain;
  std::shared_ptr<const PreparedSurface> prepared; ///< mesh's viewport geometry, built here
  std::shared_ptr<const mesh::CurveInsertion> curve; ///< curves: the adaptive segments of grid
  std::vector<mesh::Polyline3> isolines;
  std::shared_ptr<const mesh::TetMesh> interiorVolume; ///< 3-D with ImplicitOptions::interiorVolume
  std::optional<std::array<std::size_t, 3>> methodTriangles; ///< 3-D with ImplicitOptions::compareMethods
  double psnr = 0;
  bool implicitShown = false; ///< isolines, interior volume and method counts are this channel's
  /// What it cost on the worker: the terrain refinement and its OpenMesh mesh or LatticeTerrain
  /// snapshot (TerrainChannelCost; plus the mesh when the isolines need it), and the viewport
  /// geometry (DrawTarget::prepare); and
  /// the wall time of the whole channel on the worker (its grid and PSNR, isolines, … included).
  WorkTime refine, meshing, geometry;
  double workerMs = 0;
};

/// A finished compression: the stream the player plays (for a parametric surface the x stream,
/// with all three in \p parametric), its report and time, and the reconstruction from all channels.
struct CompressionResult {
  std::shared_ptr<const std::vector<std::uint8_t>> stream;
  compress::CompressReport report;
  double ms = 0;
  ChannelResult shown;
  std::shared_ptr<const ParametricStreams> parametric;
};

/// Compresses \p dataset with \p project's settings (a parametric surface as three coordinate
/// streams) and reconstructs it from all channels for \p target. Throws splinewave::Error.
CompressionResult compressDataset(const grid::Grid& dataset, const Project& project, const DrawTarget& target);

/// A progression's decoder, kept between its jobs (Computation keeps it with the progression's
/// TerrainReconstructor) and fed only the bytes that arrived since the last one: a channel costs
/// its own decoding, not the whole prefix's again. Not thread-safe: one job at a time uses it.
class ProgressionDecoder {
public:
  /// The decoder of \p stream fed to its first \p received bytes (a fresh one for another stream
  /// or fewer bytes than it has). Throws splinewave::Error naming the byte offset of a corrupt stream.
  const stream::StreamDecoder& feedTo(const std::vector<std::uint8_t>& stream, std::size_t received);

private:
  const std::vector<std::uint8_t>* m_stream = nullptr;
  std::size_t m_fed = 0;
  std::unique_ptr<stream::StreamDecoder> m_decoder;
};

/// Reconstructs channel counts from + 1 … to (clamped to what the prefix holds) from the first
/// \p received bytes of \p stream, with \p progression's decoder (null: a fresh one); \p terrain
/// (may be null) meshes them progressively. With \p parametric, channel c of all three coordinate
/// streams. Throws splinewave::Error naming the byte offset of a corrupt stream.
std::vector<ChannelResult> reconstructChannels(const std::vector<std::uint8_t>& stream, quint64 received, int from, int to,
                                               const grid::Grid& original, TerrainReconstructor* terrain,
                                               const ImplicitOptions& implicit, const DrawTarget& target,
                                               double curveEpsilon0, const ParametricStreams* parametric = nullptr,
                                               ProgressionDecoder* progression = nullptr);

/// The number of channels in the header of \p stream (parsed from its first bytes only); 0 if
/// the header is not complete or invalid.
int streamChannelCount(const std::vector<std::uint8_t>& stream);

} // namespace splinewave::ui
