// SPDX-License-Identifier: AGPL-3.0-or-later
// The command line and the studio assemble the pipeline through the same application layer, so
// identical settings give identical files: the DEM stream meshed one shot and progressively, the
// goblet and a parametric curve — byte for byte against `splinewave mesh`.
#include "splinewave/app/curve_meshing.hpp"
#include "splinewave/app/geometry_output.hpp"
#include "splinewave/app/settings.hpp"
#include "splinewave/compress/compressor.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/ui/curve_view.hpp"
#include "splinewave/ui/parametric_stream.hpp"
#include "splinewave/ui/terrain_reconstruction.hpp"
#include "splinewave/util/file_bytes.hpp"

#include <QProcess>
#include <QTest>

using namespace splinewave;

namespace {

QString out(const QString& name) { return QString(SPLINEWAVE_TEST_OUTPUT_DIR) + "/parity_" + name; }
std::string data(const char* relative) { return std::string(SPLINEWAVE_SAMPLE_DATA_DIR) + "/" + relative; }

/// Runs `splinewave mesh INPUT -o OUTPUT ARGS...`.
void cliMesh(const std::string& input, const QString& output, const QStringList& args) {
  QProcess p;
  p.start(SPLINEWAVE_CLI_BINARY, QStringList{"mesh", QString::fromStdString(input), "-o", output} + args);
  QVERIFY(p.waitForFinished(120000));
  QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
}

void sameBytes(const QString& a, const QString& b) {
  const auto x = util::readFileBytes(a.toStdString()), y = util::readFileBytes(b.toStdString());
  QVERIFY(!x.empty());
  QVERIFY2(x == y, qPrintable(a + " differs from " + b));
}

} // namespace

class AppParityTest : public QObject {
  Q_OBJECT

private slots:
  void demStreamMeshesAsTheCommandLine() {
    // The stream the studio's Compression panel makes with the schema's defaults.
    const grid::Grid dem = io::readGrid(data("terrain/jacksboro_fault_dem.tif"));
    const auto bytes = compress::compressGrid(dem, app::compressionSettings(app::defaults(app::kCompression)));
    const std::string swv = out("dem.swv").toStdString();
    util::writeFileAtomic(swv, bytes);
    stream::StreamDecoder decoder;
    QVERIFY(decoder.feed(bytes) && decoder.complete());
    const int channels = int(decoder.header().channels.size());
    for (bool progressive : {false, true}) {
      ui::TerrainMeshing meshing;
      meshing.enabled = true;
      meshing.progressive = progressive;
      meshing.epsilon0 = 0.01;
      ui::TerrainReconstructor studio(meshing);
      std::shared_ptr<const mesh::TriMesh> m;
      for (int c = progressive ? 1 : channels; c <= channels; ++c) m = studio.meshAt(decoder, c); // as channels arrive
      QVERIFY(m && m->n_faces() > 1000);
      const QString mine = out(progressive ? "dem_studio_p.obj" : "dem_studio.obj");
      app::writeGeometry(mine.toStdString(), decoder.grid(std::size_t(channels)), {.triangles = m.get()});
      const QString theirs = out(progressive ? "dem_cli_p.obj" : "dem_cli.obj");
      QStringList args{"--epsilon-rel", "0.01"};
      if (progressive) args << "--progressive";
      cliMesh(swv, theirs, args);
      sameBytes(mine, theirs);
    }
  }

  void gobletMeshesAsTheCommandLine() {
    const grid::Grid goblet = io::readGrid(data("parametric/goblet.raw"));
    const auto m = ui::surfaceMesh(goblet, 0.01);
    app::writeGeometry(out("goblet_studio.obj").toStdString(), goblet, {.triangles = m.get()});
    cliMesh(data("parametric/goblet.raw"), out("goblet_cli.obj"), {"--epsilon-rel", "0.01"});
    sameBytes(out("goblet_studio.obj"), out("goblet_cli.obj"));
  }

  void curvesMeshAsTheCommandLine() {
    for (const char* name : {"curve/spiral_xy.raw", "curve/spiral.raw"}) {
      const grid::Grid curve = io::readGrid(data(name));
      QVERIFY(ui::isCurve(curve));
      app::writeCurve(out("curve_studio.obj").toStdString(), curve, ui::adaptiveCurve(curve, 0.002));
      cliMesh(data(name), out("curve_cli.obj"), {"--epsilon-rel", "0.002"});
      sameBytes(out("curve_studio.obj"), out("curve_cli.obj"));
    }
  }
};

QTEST_MAIN(AppParityTest)
#include "app_parity_test.moc"
