// SPDX-License-Identifier: AGPL-3.0-or-later
// The viewport tools with simulated mouse events on the sample DEM (seen from the top):
// clicking a polyline adds a constraint that goes losslessly into the recompressed stream and
// makes the adaptive mesh denser within its width, dragging moves a vertex, Delete removes it,
// undo / redo restore each step; dragging out an ellipse recompresses with the local oracle and
// the mesh becomes denser and the error smaller inside it; its handle resizes it.
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"
#include "test_support.hpp"

#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <functional>

using namespace splinewave;

namespace {

/// Faces of \p mesh whose centroid (x, y) satisfies \p inside.
int facesWhere(const mesh::TriMesh& m, const std::function<bool(double, double)>& inside) {
  int count = 0;
  for (const auto f : m.faces()) {
    double x = 0, y = 0;
    for (const auto v : m.fv_range(f)) {
      x += m.point(v)[0] / 3;
      y += m.point(v)[1] / 3;
    }
    count += inside(x, y) ? 1 : 0;
  }
  return count;
}

/// Distance from (x, y) to the polyline \p points.
double distanceToPath(const std::vector<std::array<double, 2>>& points, double x, double y) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const auto& a = points[i];
    const auto& b = points[i + 1];
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double t = std::clamp(((x - a[0]) * dx + (y - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(x - a[0] - t * dx, y - a[1] - t * dy));
  }
  return best;
}

bool insideEllipse(const ui::EllipseRegion& e, double x, double y) {
  const double c = std::cos(e.rotation), s = std::sin(e.rotation);
  const double u = ((x - e.center[0]) * c + (y - e.center[1]) * s) / e.semiAxes[0];
  const double v = (-(x - e.center[0]) * s + (y - e.center[1]) * c) / e.semiAxes[1];
  return u * u + v * v <= 1;
}

/// RMS error of \p decoded against \p original over the samples inside \p e.
double rmsInside(const grid::Grid& original, const grid::Grid& decoded, const ui::EllipseRegion& e) {
  double sum = 0;
  int n = 0;
  for (std::size_t j = 0; j < original.dims[1]; ++j)
    for (std::size_t i = 0; i < original.dims[0]; ++i)
      if (insideEllipse(e, double(i), double(j))) {
        const std::size_t k = i + original.dims[0] * j;
        sum += (original.values[k] - decoded.values[k]) * (original.values[k] - decoded.values[k]);
        ++n;
      }
  return std::sqrt(sum / std::max(1, n));
}

std::size_t streamConstraints(const std::vector<std::uint8_t>& bytes) {
  stream::StreamDecoder d;
  d.feed(bytes);
  return d.constraints().size();
}

} // namespace

class ToolsTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private:
  std::unique_ptr<ui::MainWindow> m_window;

  ui::Viewport* openTopView() {
    m_window = std::make_unique<ui::MainWindow>();
    m_window->setErrorDialogsEnabled(false);
    m_window->resize(1300, 850);
    // Keep 5 % (the studio's former default, which these checks were made for; a fixed budget
    // shows the constraint's and the ellipse's effect on the mesh and error directly).
    ui::Project settings = m_window->project();
    settings.compression.target = "keep";
    settings.compression.targetValue = 0.05;
    m_window->setProject(settings);
    m_window->loadFile(ui::test::sampleDem());
    m_window->show();
    if (!QTest::qWaitForWindowExposed(m_window.get())) return nullptr;
    m_window->waitForIdle();
    ui::Viewport* v = m_window->viewport();
    v->setFocus();
    QTest::keyClick(v, Qt::Key_7);
    return v;
  }

  QPoint at(ui::Viewport* v, double x, double y) { return v->widgetPosition(x, y).toPoint(); }

private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("SplinewaveTests");
    QCoreApplication::setApplicationName("tools_test");
    if (ui::test::sampleDem().isEmpty()) QSKIP("sample DEM not found");
  }
  void cleanup() { m_window.reset(); }

  void polylineAddsAConstraintAndUndoRemovesIt() {
    ui::Viewport* v = openTopView();
    QVERIFY(v);
    const auto before = m_window->reconstructionMesh();
    QVERIFY(before);
    v->setTool(ui::Viewport::Tool::Polyline);
    const std::vector<std::array<double, 2>> targets{{60, 80}, {200, 170}, {340, 260}};
    QTest::mouseClick(v, Qt::LeftButton, {}, at(v, 60, 80));
    QTest::mouseClick(v, Qt::LeftButton, {}, at(v, 200, 170));
    // A double click on the last point: its first click adds the point, the double click finishes.
    QTest::mouseClick(v, Qt::LeftButton, {}, at(v, 340, 260));
    QTest::mouseDClick(v, Qt::LeftButton, {}, at(v, 340, 260));
    const ui::Project p = m_window->project();
    QCOMPARE(p.constraints.size(), std::size_t(1));
    const ui::ConstraintPath& path = p.constraints.front();
    QCOMPARE(path.points.size(), std::size_t(3));
    for (std::size_t i = 0; i < 3; ++i)
      QVERIFY2(std::hypot(path.points[i][0] - targets[i][0], path.points[i][1] - targets[i][1]) < 2.0,
               qPrintable(QString("vertex %1 picked at (%2, %3)").arg(i).arg(path.points[i][0]).arg(path.points[i][1])));
    QCOMPARE(m_window->undoStack()->count(), 1);

    m_window->waitForIdle(); // recompressed in the background with the constraint
    QCOMPARE(streamConstraints(*m_window->compressedStream()), std::size_t(1));
    const auto after = m_window->reconstructionMesh();
    QVERIFY(after && after != before);
    auto near = [&](double x, double y) { return distanceToPath(path.points, x, y) <= path.width; };
    const int nearBefore = facesWhere(*before, near), nearAfter = facesWhere(*after, near);
    qInfo("triangles within the polyline's width: %d before, %d after", nearBefore, nearAfter);
    QVERIFY2(nearAfter > nearBefore, qPrintable(QString("%1 → %2").arg(nearBefore).arg(nearAfter)));
    ui::test::writeTestImage(v->grabFramebuffer(), "tools_polyline");

    m_window->undoStack()->undo();
    QVERIFY(m_window->project().constraints.empty());
    QVERIFY(v->constraints().empty());
    m_window->waitForIdle();
    QCOMPARE(streamConstraints(*m_window->compressedStream()), std::size_t(0));
    QCOMPARE(facesWhere(*m_window->reconstructionMesh(), near), nearBefore);
    m_window->undoStack()->redo();
    QCOMPARE(m_window->project().constraints.size(), std::size_t(1));
  }

  void dragMovesAVertexAndDeleteRemovesThePolyline() {
    ui::Viewport* v = openTopView();
    QVERIFY(v);
    m_window->setAutoCompress(false);
    v->setTool(ui::Viewport::Tool::Polyline);
    QTest::mouseClick(v, Qt::LeftButton, {}, at(v, 100, 100));
    QTest::mouseClick(v, Qt::LeftButton, {}, at(v, 200, 120));
    QTest::keyClick(v, Qt::Key_Return); // Enter finishes
    QCOMPARE(m_window->project().constraints.size(), std::size_t(1));
    const auto start = m_window->project().constraints[0].points[1];
    const QPoint from = at(v, start[0], start[1]), to = at(v, 220, 180);
    QTest::mousePress(v, Qt::LeftButton, {}, from);
    QMouseEvent move(QEvent::MouseMove, QPointF(to), v->mapToGlobal(QPointF(to)), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(v, &move);
    QTest::mouseRelease(v, Qt::LeftButton, {}, to);
    const auto moved = m_window->project().constraints[0].points[1];
    QVERIFY2(std::hypot(moved[0] - 220, moved[1] - 180) < 2.0, qPrintable(QString("%1, %2").arg(moved[0]).arg(moved[1])));
    QCOMPARE(m_window->undoStack()->count(), 2);
    QCOMPARE(v->selectedConstraint(), 0);
    QTest::keyClick(v, Qt::Key_Delete);
    QVERIFY(m_window->project().constraints.empty());
    m_window->undoStack()->undo(); // back, moved
    QCOMPARE(m_window->project().constraints[0].points[1], moved);
    m_window->undoStack()->undo(); // back, not moved
    QCOMPARE(m_window->project().constraints[0].points[1], start);
  }

  void ellipseMakesTheMeshDenserInside() {
    ui::Viewport* v = openTopView();
    QVERIFY(v);
    const auto beforeMesh = m_window->reconstructionMesh();
    const auto beforeGrid = m_window->reconstruction();
    v->setTool(ui::Viewport::Tool::Ellipse);
    const QPoint centre = at(v, 200, 170), corner = at(v, 245, 195);
    QTest::mousePress(v, Qt::LeftButton, {}, centre);
    QMouseEvent move(QEvent::MouseMove, QPointF(corner), v->mapToGlobal(QPointF(corner)), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(v, &move);
    QTest::mouseRelease(v, Qt::LeftButton, {}, corner);
    QCOMPARE(m_window->project().regions.size(), std::size_t(1));
    const ui::EllipseRegion e = m_window->project().regions[0];
    QVERIFY2(std::hypot(e.center[0] - 200, e.center[1] - 170) < 2.0, "centre");
    QVERIFY2(std::abs(e.semiAxes[0] - 45) < 2.0 && std::abs(e.semiAxes[1] - 25) < 2.0,
             qPrintable(QString("semi-axes %1, %2").arg(e.semiAxes[0]).arg(e.semiAxes[1])));

    m_window->waitForIdle(); // recompressed with the local oracle
    const auto afterMesh = m_window->reconstructionMesh();
    auto inside = [&](double x, double y) { return insideEllipse(e, x, y); };
    const int in0 = facesWhere(*beforeMesh, inside), in1 = facesWhere(*afterMesh, inside);
    const double rms0 = rmsInside(*m_window->dataset(), *beforeGrid, e);
    const double rms1 = rmsInside(*m_window->dataset(), *m_window->reconstruction(), e);
    qInfo("inside the ellipse: %d → %d triangles, RMS error %.3f → %.3f", in0, in1, rms0, rms1);
    QVERIFY2(in1 > in0, qPrintable(QString("%1 → %2").arg(in0).arg(in1)));
    QVERIFY2(rms1 < rms0 / 2, qPrintable(QString("%1 → %2").arg(rms0).arg(rms1)));
    ui::test::writeTestImage(v->grabFramebuffer(), "tools_ellipse");

    // The +axis-0 handle resizes axis 0.
    m_window->setAutoCompress(false);
    QCOMPARE(v->selectedRegion(), 0);
    const QPoint handle = at(v, e.center[0] + e.semiAxes[0], e.center[1]), wider = at(v, e.center[0] + 70, e.center[1]);
    QTest::mousePress(v, Qt::LeftButton, {}, handle);
    QMouseEvent drag(QEvent::MouseMove, QPointF(wider), v->mapToGlobal(QPointF(wider)), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(v, &drag);
    QTest::mouseRelease(v, Qt::LeftButton, {}, wider);
    const ui::EllipseRegion resized = m_window->project().regions[0];
    QVERIFY2(std::abs(resized.semiAxes[0] - 70) < 2.0, qPrintable(QString::number(resized.semiAxes[0])));
    QCOMPARE(resized.semiAxes[1], e.semiAxes[1]);
    m_window->undoStack()->undo();
    QCOMPARE(m_window->project().regions[0], e);
  }
};

QTEST_MAIN(ToolsTest)
#include "tools_test.moc"
