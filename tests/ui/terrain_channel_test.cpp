// SPDX-License-Identifier: AGPL-3.0-or-later
// The studio's progressive terrain channels (issue 14 item 2): each arriving channel costs its
// refinement plus one OpenMesh mesh written straight from the refiner's lattice triangles — the
// mesh drawn is exactly those triangles and heights, the command line's mesh of the same step,
// and one mesh per channel is built (none by the refiner, none copied); every channel of a batch
// gets its viewport geometry on the worker. Costs are printed, not asserted.
#include "splinewave/app/settings.hpp"
#include "splinewave/compress/compressor.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/ui/channel_reconstruction.hpp"
#include "splinewave/ui/draw_target.hpp"
#include "splinewave/ui/terrain_reconstruction.hpp"
#include "test_support.hpp"

#include <QTest>

#include <algorithm>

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

  void aBatchOfChannelsIsPreparedOnTheWorker() {
    const DemStream& s = demStream();
    const int channels = int(s.decoder.header().channels.size());
    ui::TerrainReconstructor studio(twoMetres());
    const grid::Grid decoded = s.decoder.grid(std::size_t(channels));
    ui::DrawTarget target;
    target.frame = ui::SampleFrame::of(decoded, 1.0, decoded.valueRange().first);
    target.range = decoded.valueRange();
    const std::vector<ui::ChannelResult> results =
        ui::reconstructChannels(s.bytes, s.bytes.size(), 0, channels, s.dem, &studio, {}, target, 0.01);
    QCOMPARE(int(results.size()), channels);
    QCOMPARE(studio.meshesBuilt(), std::size_t(channels));
    for (const ui::ChannelResult& r : results) {
      QVERIFY(r.mesh);
      QVERIFY2(r.prepared && r.prepared->source == r.mesh.get(), qPrintable(QString("channel %1").arg(r.channels)));
      QVERIFY(r.refine.wallMs > 0 && r.meshing.wallMs > 0 && r.geometry.wallMs > 0);
      ui::test::recordMeasurement(QString("DEM ε0 = 2 m batch channel %1: %2 triangles, CPU refine %3 + mesh %4 + geometry %5 ms%6")
                                      .arg(r.channels).arg(r.mesh->n_faces()).arg(r.refine.cpuMs, 0, 'f', 1)
                                      .arg(r.meshing.cpuMs, 0, 'f', 1).arg(r.geometry.cpuMs, 0, 'f', 1)
                                      .arg(r.prepared->simplified ? " (display mesh)" : ""));
    }
  }
};

QTEST_MAIN(TerrainChannelTest)
#include "terrain_channel_test.moc"
