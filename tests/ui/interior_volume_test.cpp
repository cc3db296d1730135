// SPDX-License-Identifier: AGPL-3.0-or-later
// The interior volume of a volume dataset (issue 5): the core's adaptive tetrahedra cut at the
// isovalue, shown as shrunken tetrahedra, cut by the Implicit panel's clip plane, exported to VTU.
#include "splinewave/error.hpp"
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/ui/interior_volume_view.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"

#include <QComboBox>
#include <QSlider>
#include <QtTest>

#include "test_support.hpp"

#include <cmath>
#include <numbers>

using namespace splinewave;

namespace {

constexpr std::size_t kN = 17;
constexpr double kRadius = 6.0;

ui::Project interiorProject(const ui::Project& base) {
  ui::Project p = base;
  p.compression.target = "all";
  p.implicit.isovalues = {0.0};
  p.implicit.interiorVolume = true;
  return p;
}

} // namespace

class InteriorVolumeTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void ballIsShownAsShrunkenTetrahedra() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.setGrid(ui::test::ballVolume(kN, kRadius), "ball");
    window.setProject(interiorProject(window.project()));
    window.waitForIdle();
    const auto volume = window.interiorVolume();
    QVERIFY(volume);
    QVERIFY(volume->tetCount() > 0);
    const double expected = 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
    const double v = mesh::totalVolume(*volume);
    // ε = 0.1 × range leaves tetrahedra of several samples, but those the sphere crosses are
    // refined until their planar cuts are within 0.01 samples of it (issue 14).
    QVERIFY2(std::abs(v - expected) < 0.01 * expected, qPrintable(QString("volume %1 vs %2").arg(v).arg(expected)));
    // Every tetrahedron drawn as its 4 faces, shrunken: no face shares a vertex with another tetrahedron.
    QVERIFY(window.reconstructionMesh());
    QCOMPARE(window.reconstructionMesh()->n_faces(), 4 * volume->tetCount());
    QCOMPARE(window.reconstructionMesh()->n_vertices(), 4 * volume->tetCount());
    QCOMPARE(window.viewport()->triangleCount(), 4 * volume->tetCount());
    QCOMPARE(window.viewport()->displayMode(), ui::Viewport::DisplayMode::Mesh);
  }

  void clipSliderDropsTheFarHalf() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.setGrid(ui::test::ballVolume(kN, kRadius), "ball");
    window.setProject(interiorProject(window.project()));
    window.waitForIdle();
    const std::size_t all = window.reconstructionMesh()->n_faces();
    auto* panel = window.findChild<ui::ImplicitPanel*>();
    QVERIFY(panel);
    auto* slider = panel->findChild<QSlider*>("clipPlane");
    QVERIFY(slider);
    QCOMPARE(slider->value(), 100);
    auto* axis = panel->findChild<QComboBox*>("clipAxis");
    QVERIFY(axis);
    axis->setCurrentIndex(0); // x
    slider->setValue(50);
    window.waitForIdle();
    QCOMPARE(window.project().implicit.clipAxis, 0);
    QCOMPARE(window.project().implicit.clipPosition, 0.5);
    const auto& clipped = *window.reconstructionMesh();
    QVERIFY2(clipped.n_faces() > 0 && clipped.n_faces() < all * 3 / 4,
             qPrintable(QString("%1 of %2 faces").arg(clipped.n_faces()).arg(all)));
    // Vertices 4k … 4k + 3 are tetrahedron k: every centroid kept lies at x ≤ 0.5 × (17 − 1).
    QCOMPARE(clipped.n_vertices() % 4, std::size_t(0));
    for (std::size_t k = 0; k < clipped.n_vertices(); k += 4) {
      double x = 0;
      for (std::size_t i = k; i < k + 4; ++i) x += clipped.point(OpenMesh::VertexHandle(int(i)))[0] / 4;
      QVERIFY2(x <= 8.0 + 1e-9, qPrintable(QString::number(x)));
    }
    // The tetrahedra kept for export are not clipped.
    QCOMPARE(4 * window.interiorVolume()->tetCount(), all);
  }

  void clipSliderFiltersTheCachedTetrahedra() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.setGrid(ui::test::ballVolume(kN, kRadius), "ball");
    window.setProject(interiorProject(window.project()));
    window.waitForIdle();
    const auto tets = window.interiorVolume();
    QVERIFY(tets);
    auto* slider = window.findChild<ui::ImplicitPanel*>()->findChild<QSlider*>("clipPlane");
    QVERIFY(slider);
    for (int position : {60, 30, 100}) {
      slider->setValue(position);
      // Applied at once on the GUI thread from the same tetrahedra: no job started or queued.
      QVERIFY(!window.isBusy());
      QCOMPARE(window.interiorVolume(), tets);
      const ui::VolumeClip clip{window.project().implicit.clipAxis, position / 100.0};
      std::size_t kept = 0;
      for (std::size_t k = 0; k < tets->tetCount(); ++k) {
        std::array<double, 3> c{0, 0, 0};
        for (std::size_t v : tets->tets[k])
          for (std::size_t a = 0; a < 3; ++a) c[a] += tets->points[v][a] / 4;
        kept += ui::keptByClip(c, {kN, kN, kN}, clip) ? 1 : 0;
      }
      QCOMPARE(window.reconstructionMesh()->n_faces(), 4 * kept);
      QCOMPARE(window.viewport()->triangleCount(), 4 * kept);
      qInfo("clip at %d %%: %zu of %zu tetrahedra in %.2f ms", position, kept, tets->tetCount(), window.lastClipMs());
    }
    QCOMPARE(window.reconstructionMesh()->n_faces(), 4 * tets->tetCount()); // 100 %: all again
  }

  void shrunkenTetrahedraFacesPointOutward() {
    mesh::TetMesh t;
    t.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    t.values = {1, 2, 3, 4};
    t.tets = {{0, 1, 2, 3}};
    QVERIFY(mesh::signedVolume(t, 0) > 0);
    mesh::TriMesh m = ui::shrunkenTetrahedra(t, {2, 2, 2}, {}, 0.8);
    QCOMPARE(m.n_faces(), std::size_t(4));
    const mesh::TriMesh::Point c(0.25, 0.25, 0.25);
    for (const auto fh : m.faces()) {
      std::vector<mesh::TriMesh::Point> p;
      for (const auto vh : m.fv_range(fh)) p.push_back(m.point(vh));
      const auto n = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
      QVERIFY(OpenMesh::dot(n, p[0] - c) > 0);
      for (const auto& q : p) QVERIFY((q - c).norm() <= 0.8 * std::sqrt(0.6875) + 1e-9); // 0.8 × the farthest corner
    }
    // A clip plane at x = 0.1 of the extent drops it (centroid at x = 0.25).
    QCOMPARE(ui::shrunkenTetrahedra(t, {2, 2, 2}, {0, 0.1}, 0.8).n_faces(), std::size_t(0));
  }

  void exportWritesTheTetrahedraAsVtu() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.setGrid(ui::test::ballVolume(kN, kRadius), "ball");
    ui::Project p = interiorProject(window.project());
    p.implicit.interiorVolume = false;
    window.setProject(p);
    window.waitForIdle();
    QVERIFY(!window.interiorVolume());
    const QString path = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("interior_volume.vtu");
    QFile::remove(path);
    QVERIFY_THROWS_EXCEPTION(InvalidArgument, window.exportInteriorVolume(path));
    QVERIFY(!QFile::exists(path));
    p.implicit.interiorVolume = true;
    window.setProject(p);
    window.waitForIdle();
    QVERIFY(window.interiorVolume());
    window.exportInteriorVolume(path);
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray head = f.read(4096);
    const QByteArray cells = "NumberOfCells=\"" + QByteArray::number(qulonglong(window.interiorVolume()->tetCount())) + "\"";
    QVERIFY2(head.contains(cells), head.constData());
    QVERIFY(head.contains("UnstructuredGrid"));
  }
};

QTEST_MAIN(InteriorVolumeTest)
#include "interior_volume_test.moc"
