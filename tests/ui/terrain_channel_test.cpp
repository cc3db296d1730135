// SPDX-License-Identifier: AGPL-3.0-or-later
// The studio's progressive terrain channels (issue 14 item 2): each arriving channel costs its
// refinement plus one OpenMesh mesh written straight from the refiner's lattice triangles — the
// mesh drawn is exactly those triangles and heights, the command line's mesh of the same step,
// and one mesh per channel is built (none by the refiner, none copied). The channels the studio
// shows build no mesh at all: every channel of a batch is drawn from its lattice triangles on the
// worker, one over the triangle budget with the step before's triangles at its heights (no
// one-shot display insertion), and the mesh an export asks for is built on demand, exactly.
// Costs are printed, not asserted.
#include "splinewave/app/settings.hpp"
#include "splinewave/compress/compressor.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/ui/channel_reconstruction.hpp"
#include "splinewave/ui/draw_target.hpp"
#include "splinewave/ui/lattice_terrain.hpp"
#include "splinewave/ui/terrain_reconstruction.hpp"
#include "test_support.hpp"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace splinewave;

namespace {

struct DemStream {
  grid::Grid dem;
  std::vector<std::uint8_t> bytes;
  stream::StreamDecoder decoder;
};

/// The sample DEM compressed with the schema's defaults and decoded whole.
const DemStream& demStream() {
  static DemStream* s = [] {
    auto* d = new DemStream;
    d->dem = io::readGrid(std::string(SPLINEWAVE_SAMPLE_DATA_DIR) + "/terrain/jacksboro_fault_dem.tif");
    d->bytes = compress::compressGrid(d->dem, app::compressionSettings(app::defaults(app::kCompression)));
    d->decoder.feed(d->bytes);
    return d;
  }();
  return *s;
}

/// ε0 = 2 m, progressive: the setting.
ui::TerrainMeshing twoMetres() {
  ui::TerrainMeshing m;
  m.enabled = true;
  m.progressive = true;
  m.mesh.epsilon = 2.0;
  return m;
}

/// A viewport's target for \p decoded at exaggeration 1 (the default triangle budget).
ui::DrawTarget drawing(const grid::Grid& decoded) {
  ui::DrawTarget target;
  target.frame = ui::SampleFrame::of(decoded, 1.0, decoded.valueRange().first);
  target.range = decoded.valueRange();
  return target;
}

void expectSameMeshes(const mesh::TriMesh& a, const mesh::TriMesh& b) {
  QCOMPARE(a.n_vertices(), b.n_vertices());
  QCOMPARE(a.n_faces(), b.n_faces());
  for (const auto v : a.vertices()) QCOMPARE(a.point(v), b.point(mesh::TriMesh::VertexHandle(v.idx())));
  for (const auto f : a.faces()) {
    std::vector<int> x, y;
    for (const auto v : a.fv_range(f)) x.push_back(v.idx());
    for (const auto v : b.fv_range(mesh::TriMesh::FaceHandle(f.idx()))) y.push_back(v.idx());
    QCOMPARE(x, y);
  }
}

} // namespace

class TerrainChannelTest : public QObject {
  Q_OBJECT

private slots:
  void everyChannelDrawsTheRefinersTrianglesFromOneMesh() {
    const DemStream& s = demStream();
    QVERIFY(s.decoder.complete());
    const int channels = int(s.decoder.header().channels.size());
    QVERIFY(channels >= 4);
    ui::TerrainReconstructor studio(twoMetres());
    // The same refinement the command line runs (`mesh --progressive --epsilon 2`).
    const auto& h = s.decoder.header();
    const auto dims = h.activeDims();
    app::TerrainMesher cli(ui::meshSettingsOf(twoMetres()), dims[0], dims[1], s.decoder.plan(), h.valueMax - h.valueMin, {},
                           s.decoder.noDataMask());
    for (int c = 1; c <= channels; ++c) {
      const std::shared_ptr<const mesh::TriMesh> m = studio.meshAt(s.decoder, c);
      QCOMPARE(studio.meshesBuilt(), std::size_t(c)); // one mesh per channel
      const std::vector<mesh::LatticeTriangle>& tris = cli.refineLattice(s.decoder.field(std::size_t(c)), c - 1);
      QCOMPARE(std::size_t(m->n_faces()), tris.size()); // the DEM has no no-data: every triangle drawn
      QCOMPARE(studio.lastCost().triangles, tris.size());
      // Face i is lattice triangle i, its vertices at the samples' (x, y) with the lattice heights.
      const mesh::LatticeValues& values = cli.refiner()->values();
      for (const auto f : m->faces()) {
        const mesh::LatticeTriangle& t = tris[std::size_t(f.idx())];
        std::vector<std::size_t> ids;
        for (const auto v : m->fv_range(f)) {
          const auto& p = m->point(v);
          ids.push_back(std::size_t(p[0]) + dims[0] * std::size_t(p[1]));
          QCOMPARE(p[2], values.atIndex(0, ids.back()));
        }
        QCOMPARE(ids.size(), std::size_t(3));
        // the same cycle (OpenMesh starts a face's loop at any of its half-edges)
        const auto at = std::find(ids.begin(), ids.end(), std::size_t(t.v[0]));
        QVERIFY(at != ids.end());
        std::rotate(ids.begin(), at, ids.end());
        QCOMPARE(ids, (std::vector<std::size_t>{std::size_t(t.v[0]), std::size_t(t.v[1]), std::size_t(t.v[2])}));
      }
      // and the mesh the command line writes, as the studio made it before (the refiner's mesh, copied)
      ui::WorkClock before;
      const auto copied = std::make_shared<const mesh::TriMesh>(app::dropNoData(cli.finalMesh(), cli.settings()));
      const ui::WorkTime old = before.lap();
      expectSameMeshes(*m, *copied);
      const ui::TerrainChannelCost& k = studio.lastCost();
      ui::test::recordMeasurement(QString("DEM ε0 = 2 m channel %1: %2 triangles, refine %3 ms (CPU %4), mesh %5 ms (CPU %6); "
                                          "the refiner's mesh copied %7 ms (CPU %8)")
                                      .arg(c).arg(m->n_faces()).arg(k.refine.wallMs, 0, 'f', 1).arg(k.refine.cpuMs, 0, 'f', 1)
                                      .arg(k.mesh.wallMs, 0, 'f', 1).arg(k.mesh.cpuMs, 0, 'f', 1)
                                      .arg(old.wallMs, 0, 'f', 1).arg(old.cpuMs, 0, 'f', 1));
    }
  }

  void aBatchOfChannelsIsDrawnFromTheLatticeWithoutAMesh() {
    const DemStream& s = demStream();
    const int channels = int(s.decoder.header().channels.size());
    ui::TerrainReconstructor studio(twoMetres());
    const grid::Grid decoded = s.decoder.grid(std::size_t(channels));
    const ui::DrawTarget target = drawing(decoded);
    const std::size_t budget = target.detail.triangleBudget;
    const std::vector<ui::ChannelResult> results =
        ui::reconstructChannels(s.bytes, s.bytes.size(), 0, channels, s.dem, &studio, {}, target, 0.01);
    QCOMPARE(int(results.size()), channels);
    QCOMPARE(studio.meshesBuilt(), std::size_t(0)); // no OpenMesh mesh on the channel path
    int overBudget = 0;
    for (const ui::ChannelResult& r : results) {
      const QString at = QString("channel %1").arg(r.channels);
      QVERIFY2(r.terrain && !r.mesh, qPrintable(at));
      QVERIFY2(!r.terrain->meshBuilt(), qPrintable(at));
      QVERIFY2(r.prepared && r.prepared->source == r.terrain.get(), qPrintable(at));
      const std::size_t drawn = r.prepared->surface.indices.size() / 3;
      if (r.terrain->faceCount() > budget) { // drawn with an earlier step's triangles: no one-shot insertion
        ++overBudget;
        QCOMPARE(r.prepared->drawn, ui::PreparedSurface::Drawn::EarlierStep);
        QCOMPARE(drawn, results[std::size_t(r.channels - 2)].terrain->faceCount()); // the step before, within the budget
        QVERIFY(r.prepared->simplified && r.prepared->maxError > 0);
        // at this channel's heights
        for (const ui::SurfaceVertex& v : r.prepared->surface.vertices) {
          const auto p = target.frame.toSample(QVector3D(v.position[0], v.position[1], v.position[2]));
          const std::size_t i = std::size_t(std::lround(p[0])) + decoded.dims[0] * std::size_t(std::lround(p[1]));
          QVERIFY(std::abs(p[2] - r.terrain->values().atIndex(0, i)) < 1e-3);
        }
      } else {
        QCOMPARE(r.prepared->drawn, ui::PreparedSurface::Drawn::Source);
        QCOMPARE(drawn, r.terrain->faceCount());
      }
      QVERIFY(r.refine.wallMs > 0 && r.geometry.wallMs > 0);
      ui::test::recordMeasurement(QString("DEM ε0 = 2 m batch channel %1: %2 triangles, CPU refine %3 + snapshot %4 + "
                                          "geometry %5 ms%6")
                                      .arg(r.channels).arg(r.terrain->faceCount()).arg(r.refine.cpuMs, 0, 'f', 1)
                                      .arg(r.meshing.cpuMs, 0, 'f', 1).arg(r.geometry.cpuMs, 0, 'f', 1)
                                      .arg(r.prepared->simplified ? " (an earlier step's triangles)" : ""));
    }
    QVERIFY(overBudget >= 1); // the DEM's last channel at 2 m has more triangles than the budget
    { // the parts of the last channel's geometry, again (printed, not asserted)
      const ui::LatticeTerrain& before = *results[results.size() - 2].terrain;
      const ui::LatticeTerrain& now = *results.back().terrain;
      ui::WorkClock clock;
      const ui::SurfaceMesh drawn = ui::buildLatticeSurface(before.topology(), now.values(), target.frame,
                                                            target.range.first, target.range.second,
                                                            ui::ColorMap::named("terrain", 0, 1));
      const ui::WorkTime surface = clock.lap();
      const double error = ui::latticeDisplayError(before.triangles(), now.values(), decoded);
      const ui::WorkTime measured = clock.lap();
      QVERIFY(!drawn.empty() && error > 0);
      ui::test::recordMeasurement(QString("DEM ε0 = 2 m channel %1 drawn with channel %2's %3 triangles: surface "
                                          "CPU %4 ms, its error (%5 m) CPU %6 ms")
                                      .arg(channels).arg(channels - 1).arg(before.faceCount())
                                      .arg(surface.cpuMs, 0, 'f', 1).arg(error, 0, 'f', 2).arg(measured.cpuMs, 0, 'f', 1));
    }

    // On demand (an export), the exact mesh: the one TerrainReconstructor::meshAt builds for the
    // same channels one by one, once.
    const ui::ChannelResult& last = results.back();
    ui::TerrainReconstructor oneByOne(twoMetres());
    std::shared_ptr<const mesh::TriMesh> built;
    for (int c = 1; c <= channels; ++c) built = oneByOne.meshAt(s.decoder, c);
    expectSameMeshes(*last.terrain->mesh(), *built);
    QVERIFY(last.terrain->meshBuilt());
    QCOMPARE(last.terrain->mesh().get(), last.terrain->mesh().get());
    // and the lattice's geometry is that mesh's (vertex for vertex, face for face)
    const ui::SurfaceMesh fromMesh =
        ui::buildDisplaySurface(*built, target.frame, target.range.first, target.range.second);
    const ui::SurfaceMesh fromLattice =
        ui::buildLatticeSurface(last.terrain->topology(), last.terrain->values(), target.frame, target.range.first,
                                target.range.second, ui::ColorMap::named(target.frame.colorMap, target.range.first,
                                                                         target.range.second));
    QCOMPARE(fromLattice.vertices.size(), fromMesh.vertices.size());
    for (std::size_t i = 0; i < fromMesh.vertices.size(); ++i) {
      QCOMPARE(fromLattice.vertices[i].position, fromMesh.vertices[i].position);
      QCOMPARE(fromLattice.vertices[i].color, fromMesh.vertices[i].color);
      for (std::size_t k = 0; k < 3; ++k)
        QVERIFY(std::abs(fromLattice.vertices[i].normal[k] - fromMesh.vertices[i].normal[k]) < 1e-5f);
    }
    QCOMPARE(fromLattice.edges, fromMesh.edges);
    QCOMPARE(fromLattice.boundsMin, fromMesh.boundsMin);
    QCOMPARE(fromLattice.boundsMax, fromMesh.boundsMax);
  }

  void aChannelOverTheBudgetWithoutAnEarlierStepIsDrawnOneShot() {
    // Straight to the last channel (a fresh reconstructor, as showChannels does): no earlier
    // step to draw, so the one-shot display mesh — still without the mesh itself.
    const DemStream& s = demStream();
    const int channels = int(s.decoder.header().channels.size());
    ui::TerrainReconstructor studio(twoMetres());
    const grid::Grid decoded = s.decoder.grid(std::size_t(channels));
    const ui::DrawTarget target = drawing(decoded);
    const auto results = ui::reconstructChannels(s.bytes, s.bytes.size(), channels - 1, channels, s.dem, &studio, {},
                                                 target, 0.01);
    QCOMPARE(results.size(), std::size_t(1));
    const ui::ChannelResult& r = results.front();
    QVERIFY(r.terrain && r.terrain->faceCount() > target.detail.triangleBudget);
    QCOMPARE(r.prepared->drawn, ui::PreparedSurface::Drawn::Simplified);
    QVERIFY(r.prepared->surface.indices.size() / 3 <= target.detail.triangleBudget);
    QVERIFY(!r.terrain->meshBuilt());
    QCOMPARE(studio.meshesBuilt(), std::size_t(0));
    ui::test::recordMeasurement(QString("DEM ε0 = 2 m channel %1 alone: one-shot display mesh of %2 triangles, "
                                        "error %3 m, geometry CPU %4 ms")
                                    .arg(channels).arg(r.prepared->surface.indices.size() / 3)
                                    .arg(r.prepared->maxError, 0, 'f', 2).arg(r.geometry.cpuMs, 0, 'f', 1));
  }
};

QTEST_MAIN(TerrainChannelTest)
#include "terrain_channel_test.moc"
