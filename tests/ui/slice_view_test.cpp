// SPDX-License-Identifier: AGPL-3.0-or-later
// Orthogonal slices of a volume (issue 5): buildSlice along x, y and z, and the Slice panel's
// axis choice and index slider driving the viewport.
#include "splinewave/ui/grid_geometry.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/screenshot.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"
#include "test_support.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QSlider>
#include <QtTest>

using namespace splinewave;

namespace {

/// Value = x + 10 y + 100 z, so every sample is told apart.
std::shared_ptr<grid::Grid> indexed(std::size_t nx, std::size_t ny, std::size_t nz) {
  auto g = std::make_shared<grid::Grid>(grid::Grid::filled({nx, ny, nz}));
  for (std::size_t z = 0; z < nz; ++z)
    for (std::size_t y = 0; y < ny; ++y)
      for (std::size_t x = 0; x < nx; ++x) g->values[x + nx * (y + ny * z)] = double(x + 10 * y + 100 * z);
  return g;
}

int grey(const QImage& image, int i, int j) { return qRed(image.pixel(i, j)); }

} // namespace

class SliceViewTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void slicesAlongEachAxisHoldTheirSamples() {
    const auto g = indexed(4, 3, 5); // values 0 … 3 + 20 + 400 = 423
    auto expectGrey = [](double value) { return int(std::lround(value * 255.0 / 423.0)); };
    const ui::SliceImage x = ui::buildSlice(*g, 2, 0); // y across, z down
    QCOMPARE(x.image.size(), QSize(3, 5));
    QCOMPARE(x.axis, 0);
    QCOMPARE(grey(x.image, 1, 4), expectGrey(2 + 10 * 1 + 100 * 4));
    QCOMPARE(x.corner, QVector3D(2, 0, 0));
    QCOMPARE(x.edgeX, QVector3D(0, 2, 0));
    QCOMPARE(x.edgeY, QVector3D(0, 0, 4));
    const ui::SliceImage y = ui::buildSlice(*g, 1, 1); // x across, z down
    QCOMPARE(y.image.size(), QSize(4, 5));
    QCOMPARE(grey(y.image, 3, 2), expectGrey(3 + 10 * 1 + 100 * 2));
    QCOMPARE(y.corner, QVector3D(0, 1, 0));
    const ui::SliceImage z = ui::buildSlice(*g, 4, 2);
    QCOMPARE(z.image.size(), QSize(4, 3));
    QCOMPARE(grey(z.image, 3, 2), expectGrey(3 + 10 * 2 + 100 * 4));
    QCOMPARE(z.corner, QVector3D(0, 0, 4));
    QCOMPARE(ui::middleSlice(*g, 0), std::size_t(2));
    QCOMPARE(ui::middleSlice(*g, 1), std::size_t(1));
  }

  void slicePanelChoosesAxisAndIndex() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.setAutoCompress(false);
    window.setGrid(indexed(64, 48, 9), "indexed volume");
    QCOMPARE(window.viewport()->displayMode(), ui::Viewport::DisplayMode::Slice);
    QCOMPARE(window.viewport()->sliceAxis(), 2);
    QCOMPARE(window.viewport()->sliceIndex(), std::size_t(4));
    auto* panel = window.findChild<ui::SlicePanel*>();
    QVERIFY(panel);
    auto* axis = panel->findChild<QComboBox*>("sliceAxis");
    auto* slider = panel->findChild<QSlider*>("sliceIndex");
    QVERIFY(axis && slider);
    QCOMPARE(slider->maximum(), 8);
    axis->setCurrentIndex(0); // x: the slider spans 0 … 63, starting in the middle
    QCOMPARE(slider->maximum(), 63);
    QCOMPARE(window.viewport()->sliceAxis(), 0);
    QCOMPARE(window.viewport()->sliceIndex(), std::size_t(32));
    QCOMPARE(window.project().view.sliceIndex, -1);
    slider->setValue(10);
    QCOMPARE(window.project().view.sliceAxis, 0);
    QCOMPARE(window.project().view.sliceIndex, 10);
    QCOMPARE(window.viewport()->sliceIndex(), std::size_t(10));
    QVERIFY2(window.statusSummary().contains("slice x = 10 of 64"), qPrintable(window.statusSummary()));
    QVERIFY(window.isModified());
    // Facing the x slice, the picture shows its grey ramp.
    const QImage image = ui::renderScreenshot(window, QSize(400, 300));
    ui::test::writeTestImage(image, "slice_view_x10");
    QVERIFY2(ui::test::distinctColors(image) > 20, qPrintable(QString::number(ui::test::distinctColors(image))));
    // A project's slice is applied (clamped to the volume).
    ui::Project p = window.project();
    p.view.sliceAxis = 1;
    p.view.sliceIndex = 1000;
    window.setProject(p);
    QCOMPARE(window.viewport()->sliceAxis(), 1);
    QCOMPARE(window.viewport()->sliceIndex(), std::size_t(47));
    QCOMPARE(slider->value(), 47);
    QCOMPARE(axis->currentIndex(), 1);
  }

  void sliceIsDrawnWithTheIsosurface() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.setGrid(ui::test::ballVolume(33, 10.0), "ball");
    ui::Project p = window.project();
    p.compression.target = "all";
    p.implicit.isovalues = {0.0};
    window.setProject(p);
    window.waitForIdle();
    ui::Viewport* v = window.viewport();
    QCOMPARE(v->displayMode(), ui::Viewport::DisplayMode::Mesh); // the sphere
    QVERIFY(v->triangleCount() > 100);
    QVERIFY(v->sliceWithMesh()); // on by default
    QVERIFY(v->sliceShown());
    // Grey pixels (slice) and bone-white ones (r > b: the isosurface's colour) in one image.
    auto isGrey = [](QRgb c) { return qRed(c) == qGreen(c) && qGreen(c) == qBlue(c); };
    auto isBone = [](QRgb c) { return qRed(c) > qBlue(c) + 12 && qGreen(c) > qBlue(c); };
    const QImage both = ui::renderScreenshot(window, QSize(400, 300));
    ui::test::writeTestImage(both, "slice_with_isosurface");
    const int greyBoth = ui::test::countPixels(both, isGrey), boneBoth = ui::test::countPixels(both, isBone);
    QVERIFY2(greyBoth > 2000 && boneBoth > 2000, qPrintable(QString("grey %1, bone %2").arg(greyBoth).arg(boneBoth)));
    // The toggle in the Slice panel: off, the isosurface alone.
    auto* toggle = window.findChild<ui::SlicePanel*>()->findChild<QCheckBox*>("sliceWithSurface");
    QVERIFY(toggle);
    QVERIFY(toggle->isChecked());
    toggle->setChecked(false);
    QVERIFY(!window.project().view.sliceWithSurface);
    QVERIFY(!v->sliceShown());
    QCOMPARE(v->displayMode(), ui::Viewport::DisplayMode::Mesh);
    const QImage alone = ui::renderScreenshot(window, QSize(400, 300));
    QVERIFY2(ui::test::countPixels(alone, isGrey) < greyBoth / 4, qPrintable(QString("%1 vs %2").arg(ui::test::countPixels(alone, isGrey)).arg(greyBoth)));
    QVERIFY(ui::test::countPixels(alone, isBone) > 2000);
    // On again, and the slice follows the index slider while the sphere stays.
    toggle->setChecked(true);
    QVERIFY(v->sliceShown());
    auto* index = window.findChild<ui::SlicePanel*>()->findChild<QSlider*>("sliceIndex");
    index->setValue(2);
    QCOMPARE(v->sliceIndex(), std::size_t(2));
    QCOMPARE(v->displayMode(), ui::Viewport::DisplayMode::Mesh);
    QVERIFY(v->sliceShown());
  }
};

QTEST_MAIN(SliceViewTest)
#include "slice_view_test.moc"
