// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/ui/channel_reconstruction.hpp"

#include "splinewave/error.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/ui/curve_view.hpp"
#include "splinewave/ui/implicit_reconstruction.hpp"
#include "splinewave/ui/lattice_terrain.hpp"
#include "splinewave/ui/parametric_stream.hpp"
#include "splinewave/ui/terrain_reconstruction.hpp"

#include <QElapsedTimer>

#include <algorithm>
#include <span>

namespace splinewave::ui {

namespace {

/// The stream's three coordinate grids compressed and the surface reconstructed from all channels.
CompressionResult compressParametric(const grid::Grid& dataset, const Project& project) {
  const compress::CompressSettings settings = compressSettings(project);
  QElapsedTimer clock;
  clock.start();
  app::CompressedSurface c = app::compressSurfaceReported(dataset, settings);
  auto streams = std::make_shared<const ParametricStreams>(std::move(c.streams));
  CompressionResult out;
  out.ms = double(clock.nsecsElapsed()) / 1e6;
  out.shown.channels = c.decoded.channels;
  out.shown.bytes = c.decoded.bytes;
  out.shown.grid = std::make_shared<const grid::Grid>(std::move(c.decoded.surface));
  out.shown.mesh = surfaceMesh(*out.shown.grid, project.reconstruction.epsilon0);
  out.shown.implicitShown = true;
  out.report = c.report;
  out.shown.psnr = out.report.psnrDb;
  out.stream = streams->coordinates[0];
  out.parametric = std::move(streams);
  return out;
}

} // namespace

CompressionResult compressDataset(const grid::Grid& dataset, const Project& project, const DrawTarget& target) {
  if (isParametricSurface(dataset)) return compressParametric(dataset, project);
  const compress::CompressSettings settings = compressSettings(project);
  CompressionResult out;
  QElapsedTimer clock;
  clock.start();
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(compress::compressGrid(dataset, settings, &out.report));
  out.ms = double(clock.nsecsElapsed()) / 1e6;
  stream::StreamDecoder decoder;
  if (!decoder.feed(*bytes) || !decoder.complete())
    throw Error("the compressed stream does not decode: " + decoder.finish().message);
  const int all = int(decoder.channelsDecoded());
  auto decoded = std::make_shared<const grid::Grid>(decoder.grid(std::size_t(all)));
  TerrainReconstructor terrain(terrainMeshing(project, dataset, decoder.constraints()));
  std::shared_ptr<const mesh::TriMesh> mesh = terrain.meshAt(decoder, all);
  ImplicitResult implicit = reconstructImplicit(project.implicit, *decoded, decoder.field(std::size_t(all)), mesh.get(),
                                                decoder.plan().layout.levels);
  if (implicit.isosurface) mesh = implicit.isosurface;
  ChannelResult& r = out.shown;
  r.channels = all;
  r.bytes = bytes->size();
  r.grid = decoded;
  if (isCurve(*decoded))
    r.curve = std::make_shared<const mesh::CurveInsertion>(adaptiveCurve(*decoded, project.reconstruction.epsilon0));
  r.mesh = mesh;
  r.isolines = std::move(implicit.isolines);
  r.interiorVolume = implicit.interiorVolume;
  r.methodTriangles = implicit.methodTriangles;
  r.psnr = out.report.psnrDb;
  r.implicitShown = true;
  r.prepared = target.prepare(mesh, *decoded, terrain.meshing().constraints, project.implicit,
                              decoder.field(std::size_t(all)));
  out.stream = std::move(bytes);
  return out;
}

const stream::StreamDecoder& ProgressionDecoder::feedTo(const std::vector<std::uint8_t>& stream, std::size_t received) {
  received = std::min(received, stream.size());
  if (!m_decoder || m_stream != &stream || received < m_fed) {
    m_decoder = std::make_unique<stream::StreamDecoder>();
    m_stream = &stream;
    m_fed = 0;
  }
  if (received > m_fed) {
    const bool ok = m_decoder->feed(std::span(stream).subspan(m_fed, received - m_fed));
    m_fed = received;
    if (!ok) {
      const codec::Status st = m_decoder->status();
      m_decoder.reset(); // the next call starts again
      throw Error("stream: " + st.message + " at byte " + std::to_string(st.byteOffset));
    }
  }
  return *m_decoder;
}

std::vector<ChannelResult> reconstructChannels(const std::vector<std::uint8_t>& stream, quint64 received, int from, int to,
                                               const grid::Grid& original, TerrainReconstructor* terrain,
                                               const ImplicitOptions& implicit, const DrawTarget& target,
                                               double curveEpsilon0, const ParametricStreams* parametric,
                                               ProgressionDecoder* progression) {
  ProgressionDecoder fresh;
  const stream::StreamDecoder& decoder = (progression ? *progression : fresh).feedTo(stream, std::size_t(received));
  std::vector<ChannelResult> out;
  to = std::min<int>(to, int(decoder.channelsDecoded()));
  for (int c = std::max(1, from + 1); c <= to; ++c) {
    ChannelResult r;
    r.channels = c;
    if (parametric) { // the player paces the x stream; channel c of all three coordinates
      DecodedSurface d = decodeSurface(*parametric, c);
      r.bytes = d.bytes;
      auto g = std::make_shared<const grid::Grid>(std::move(d.surface));
      r.psnr = compress::compareGrids(original, *g).psnrDb;
      r.mesh = surfaceMesh(*g, curveEpsilon0);
      r.grid = std::move(g);
      r.implicitShown = true;
      out.push_back(std::move(r));
      continue;
    }
    WorkClock whole;
    const stream::Section& s = decoder.header().channels[std::size_t(c - 1)];
    r.bytes = s.offset + s.length;
    auto g = std::make_shared<grid::Grid>(decoder.grid(std::size_t(c)));
    r.psnr = compress::compareWritten(original, *g).psnrDb; // as the compression report measures it
    r.grid = std::move(g);
    if (isCurve(*r.grid)) r.curve = std::make_shared<const mesh::CurveInsertion>(adaptiveCurve(*r.grid, curveEpsilon0));
    const std::vector<constraint::Polyline> noConstraints;
    const auto& constraints = terrain ? terrain->meshing().constraints : noConstraints;
    WorkClock fieldClock;
    const wavelet::BSplineField field = decoder.field(std::size_t(c)); // made once: refine takes it
    const WorkTime fieldTime = fieldClock.lap();
    std::shared_ptr<const LatticeTriangles> earlier; // drawn over the budget
    if (terrain) {
      terrain->refine(decoder, c, &field);
      r.refine = fieldTime + terrain->lastCost().refine; // the channel's function and its refinement
      // A progressive step is drawn from its lattice triangles: its OpenMesh mesh only on demand.
      r.terrain = terrain->latticeTerrain();
      if (r.terrain) earlier = terrain->earlierTriangles(std::max<std::size_t>(2, target.detail.triangleBudget));
      else r.mesh = terrain->buildMesh();
      r.meshing = terrain->lastCost().mesh;
    }
    const auto prepare = [&] {
      WorkClock clock;
      r.prepared = r.terrain ? target.prepare(r.terrain, *r.grid, constraints, implicit, field, earlier.get())
                             : target.prepare(r.mesh, *r.grid, constraints, implicit, field);
      r.geometry = r.geometry + clock.lap();
    };
    // A channel shown on the way: its geometry here too, not on the GUI thread.
    if (c < to && (r.mesh || r.terrain)) prepare();
    if (c == to) { // isolines / isosurface of the channel count shown
      const mesh::TriMesh* m = r.mesh.get();
      if (r.terrain && !implicit.isovalues.empty()) { // the isolines are traced on the mesh
        WorkClock clock;
        m = r.terrain->mesh().get();
        r.meshing = r.meshing + clock.lap();
      }
      ImplicitResult im = reconstructImplicit(implicit, *r.grid, field, m, decoder.plan().layout.levels);
      r.isolines = std::move(im.isolines);
      r.interiorVolume = std::move(im.interiorVolume);
      r.methodTriangles = im.methodTriangles;
      r.implicitShown = true;
      if (im.isosurface) {
        r.mesh = im.isosurface;
        r.terrain.reset();
      }
      prepare();
    }
    r.workerMs = whole.lap().wallMs;
    out.push_back(std::move(r));
  }
  return out;
}

int streamChannelCount(const std::vector<std::uint8_t>& stream) {
  // Feed only until the header is parsed instead of decoding the whole stream.
  stream::StreamDecoder probe;
  constexpr std::size_t kChunk = 4096;
  for (std::size_t at = 0; at < stream.size() && !probe.headerReady() && probe.status().ok; at += kChunk)
    probe.feed(std::span<const std::uint8_t>(stream).subspan(at, std::min(kChunk, stream.size() - at)));
  return probe.headerReady() ? int(probe.header().channels.size()) : 0;
}

} // namespace splinewave::ui
