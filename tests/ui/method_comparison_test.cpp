// SPDX-License-Identifier: AGPL-3.0-or-later
// The three isosurface methods side by side (issue 5, paper Fig. 19): B-spline, linear marching
// tetrahedra and marching cubes next to each other along x, their triangle counts in Statistics.
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/method_comparison.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"

#include <QtTest>

#include "test_support.hpp"

#include <cmath>

using namespace splinewave;

namespace {

constexpr std::size_t kN = 17;


} // namespace

class MethodComparisonTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void threeSurfacesSideBySideWithTheirCounts() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.setGrid(ui::test::ballVolume(kN, 6.0), "ball");
    ui::Project p = window.project();
    p.compression.target = "all";
    p.implicit.isovalues = {0.0};
    p.implicit.compareMethods = true;
    window.setProject(p);
    window.waitForIdle();
    const auto counts = window.methodTriangles();
    QVERIFY(counts.has_value());
    for (std::size_t c : *counts) QVERIFY(c > 100);
    // Marching tetrahedra cut every cube into 6 tetrahedra: more triangles than marching cubes.
    QVERIFY2((*counts)[1] > (*counts)[2], qPrintable(QString("%1 vs %2").arg((*counts)[1]).arg((*counts)[2])));
    const mesh::TriMesh& m = *window.reconstructionMesh();
    QCOMPARE(m.n_faces(), (*counts)[0] + (*counts)[1] + (*counts)[2]);
    QCOMPARE(window.viewport()->triangleCount(), m.n_faces());
    // Each method's triangles lie in its own slot along x.
    const double step = (1.0 + ui::kComparisonGap) * double(kN - 1);
    std::array<std::size_t, 3> inSlot{};
    for (const auto fh : m.faces()) {
      double x = 0;
      for (const auto vh : m.fv_range(fh)) x += m.point(vh)[0] / 3;
      const auto slot = std::size_t(std::floor(x / step));
      QVERIFY(slot < 3);
      QVERIFY(x - double(slot) * step <= double(kN - 1));
      ++inSlot[slot];
    }
    QVERIFY(inSlot == *counts);
    const QString stats = window.statisticsPanel()->text();
    for (std::size_t c : *counts) QVERIFY2(stats.contains(QString::number(c)), qPrintable(stats));
    QVERIFY2(stats.contains("marching cubes"), qPrintable(stats));
    // Off again: one surface, no comparison line; with the paper's method it is the B-spline's
    // marching tetrahedra of the first slot (the default "auto" draws bspline-mc on the full grid).
    p.implicit.compareMethods = false;
    p.implicit.method = "bspline";
    window.setProject(p);
    window.waitForIdle();
    QVERIFY(!window.methodTriangles());
    QVERIFY(!window.statisticsPanel()->text().contains("marching cubes"));
    QCOMPARE(window.reconstructionMesh()->n_faces(), (*counts)[0]); // the B-spline surface
  }
};

QTEST_MAIN(MethodComparisonTest)
#include "method_comparison_test.moc"
