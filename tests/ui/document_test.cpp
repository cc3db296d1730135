// SPDX-License-Identifier: AGPL-3.0-or-later
// The studio's Document (issue 10): it signals each change (and nothing when nothing changed),
// polyline and ellipse edits made with the tools on a viewport are undo commands on it, and the
// views keep no copy of its state (the viewport reads the document's own polylines, ellipses and
// isolines; the window's accessors are the document's).
#include "splinewave/ui/document.hpp"

#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"
#include "test_support.hpp"

#include <QSignalSpy>
#include <QUndoStack>
#include <QtTest>

#include <cmath>

using namespace splinewave;

namespace {

/// Smooth hills, 120 × 90 samples.
std::shared_ptr<grid::Grid> hills() {
  auto g = std::make_shared<grid::Grid>(grid::Grid::filled({120, 90}));
  for (std::size_t y = 0; y < 90; ++y)
    for (std::size_t x = 0; x < 120; ++x)
      g->values[x + 120 * y] = 100 + 30 * std::sin(double(x) / 13.0) * std::cos(double(y) / 11.0);
  return g;
}

void drag(ui::Viewport* v, QPoint from, QPoint to) {
  QTest::mousePress(v, Qt::LeftButton, {}, from);
  QMouseEvent move(QEvent::MouseMove, QPointF(to), v->mapToGlobal(QPointF(to)), Qt::NoButton, Qt::LeftButton,
                   Qt::NoModifier);
  QApplication::sendEvent(v, &move);
  QTest::mouseRelease(v, Qt::LeftButton, {}, to);
}

} // namespace

class DocumentTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void signalsEachChangeAndNothingElse() {
    ui::Document d;
    QSignalSpy dataset(&d, &ui::Document::datasetChanged);
    QSignalSpy settings(&d, &ui::Document::settingsChanged);
    QSignalSpy geometry(&d, &ui::Document::geometryChanged);
    QSignalSpy view(&d, &ui::Document::viewChanged);
    QSignalSpy results(&d, &ui::Document::resultsChanged);
    QSignalSpy modified(&d, &ui::Document::modifiedChanged);

    d.setDataset(hills(), "hills");
    QCOMPARE(dataset.count(), 1);
    QCOMPARE(results.count(), 1); // the derived results are cleared with the dataset
    QVERIFY(d.dataset());
    QCOMPARE(d.shownGrid(), d.dataset()); // nothing reconstructed yet

    ui::Project p = d.project();
    d.setSettings(p.compression, p.reconstruction, p.implicit, p.stream);
    QCOMPARE(settings.count(), 0); // equal: no signal
    p.compression.targetValue = 40;
    d.setSettings(p.compression, p.reconstruction, p.implicit, p.stream);
    QCOMPARE(settings.count(), 1);
    QCOMPARE(d.project().compression.targetValue, 40.0);

    ui::ViewOptions v = d.view();
    d.setView(v);
    QCOMPARE(view.count(), 0);
    v.colorMap = "viridis";
    d.setView(v);
    QCOMPARE(view.count(), 1);

    ui::ConstraintPath path;
    path.points = {{10, 10}, {50, 40}};
    d.editGeometry("Add Polyline", {path}, {});
    QCOMPARE(geometry.count(), 1);
    QCOMPARE(geometry.last().at(0).toBool(), true);  // polylines changed
    QCOMPARE(geometry.last().at(1).toBool(), false); // ellipses did not
    d.editGeometry("nothing", d.constraints(), d.regions());
    QCOMPARE(d.undoStack()->count(), 1); // an edit that changes nothing is no command
    QCOMPARE(geometry.count(), 1);

    ui::DerivedResults r;
    r.reconstruction = hills();
    r.channels = 3;
    r.isolines = {mesh::Polyline3{}};
    d.setResults(r);
    QCOMPARE(results.count(), 2);
    QCOMPARE(d.shownGrid(), r.reconstruction); // the reconstruction once there is one
    QCOMPARE(d.shownIsolines().size(), std::size_t(1));
    v.showReconstruction = false;
    d.setView(v);
    QCOMPARE(d.shownGrid(), d.dataset()); // the original, without the reconstruction's isolines
    QVERIFY(d.shownIsolines().empty());

    d.setModified(true);
    d.setModified(true);
    QCOMPARE(modified.count(), 1);
    d.setModified(false);
    QCOMPARE(modified.count(), 2);
  }

  void toolsEditTheDocumentAsUndoCommands() {
    ui::Document d;
    ui::Viewport viewport;
    viewport.setDocument(&d);
    viewport.resize(640, 480);
    auto g = hills();
    d.setDataset(g, "hills");
    viewport.setGrid(g);
    viewport.show();
    QVERIFY(QTest::qWaitForWindowExposed(&viewport));
    viewport.setStandardView(ui::StandardView::Top);
    auto at = [&](double x, double y) { return viewport.widgetPosition(x, y).toPoint(); };
    QSignalSpy geometry(&d, &ui::Document::geometryChanged);

    // Polyline: clicks, Enter finishes: one command on the document's stack.
    viewport.setTool(ui::Viewport::Tool::Polyline);
    viewport.setNewConstraintWidth(3.0);
    QTest::mouseClick(&viewport, Qt::LeftButton, {}, at(20, 20));
    QTest::mouseClick(&viewport, Qt::LeftButton, {}, at(80, 60));
    QCOMPARE(viewport.draftPolyline().size(), std::size_t(2));
    QVERIFY(d.constraints().empty()); // a draft is the tool's, not yet the document's
    QVERIFY(viewport.finishPolyline());
    QCOMPARE(d.constraints().size(), std::size_t(1));
    QCOMPARE(d.constraints()[0].width, 3.0);
    QVERIFY(std::hypot(d.constraints()[0].points[1][0] - 80, d.constraints()[0].points[1][1] - 60) < 2.0);
    QCOMPARE(d.undoStack()->count(), 1);
    QCOMPARE(d.undoStack()->undoText(), QString("Add Polyline"));
    // Dragging a vertex is a second command.
    const auto start = d.constraints()[0].points[0];
    drag(&viewport, at(start[0], start[1]), at(30, 50));
    QCOMPARE(d.undoStack()->count(), 2);
    QVERIFY(std::hypot(d.constraints()[0].points[0][0] - 30, d.constraints()[0].points[0][1] - 50) < 2.0);
    QCOMPARE(viewport.selectedConstraint(), 0);

    // Ellipse: a drag places one; Delete removes the selected one; each is a command.
    viewport.setTool(ui::Viewport::Tool::Ellipse);
    drag(&viewport, at(60, 45), at(75, 55));
    QCOMPARE(d.regions().size(), std::size_t(1));
    QVERIFY(std::abs(d.regions()[0].semiAxes[0] - 15) < 2.0 && std::abs(d.regions()[0].semiAxes[1] - 10) < 2.0);
    QCOMPARE(viewport.selectedRegion(), 0);
    QCOMPARE(viewport.selectedConstraint(), -1); // one selection at a time
    QCOMPARE(d.undoStack()->count(), 3);
    viewport.setFocus();
    QTest::keyClick(&viewport, Qt::Key_Delete);
    QVERIFY(d.regions().empty());
    QCOMPARE(d.undoStack()->count(), 4);

    // Undo and redo walk the document back and forth; the viewport draws what the document holds.
    d.undoStack()->undo(); // the ellipse is back
    QCOMPARE(d.regions().size(), std::size_t(1));
    QCOMPARE(viewport.regions().size(), std::size_t(1));
    d.undoStack()->undo(); // no ellipse
    QVERIFY(d.regions().empty());
    d.undoStack()->undo(); // the vertex where it was
    QCOMPARE(d.constraints()[0].points[0], start);
    d.undoStack()->undo(); // no polyline
    QVERIFY(d.constraints().empty() && viewport.constraints().empty());
    d.undoStack()->redo();
    d.undoStack()->redo();
    QCOMPARE(d.constraints().size(), std::size_t(1));
    QVERIFY(std::hypot(d.constraints()[0].points[0][0] - 30, d.constraints()[0].points[0][1] - 50) < 2.0);
    QCOMPARE(geometry.count(), 4 + 4 + 2);
  }

  void viewsHoldNoCopies() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.setAutoCompress(false);
    window.setGrid(hills(), "hills");
    ui::Document* d = window.document();
    QCOMPARE(window.viewport()->document(), d);
    QCOMPARE(window.undoStack(), d->undoStack());
    // The viewport's overlays are the document's own vectors, not copies kept in step.
    QCOMPARE(&window.viewport()->constraints(), &d->constraints());
    QCOMPARE(&window.viewport()->regions(), &d->regions());
    ui::EllipseRegion e;
    e.center = {40, 40};
    d->applyGeometry({}, {e});
    QCOMPARE(window.viewport()->regions().size(), std::size_t(1));
    QCOMPARE(window.project().regions, d->regions());
    QVERIFY(window.isModified()); // the window follows the document's signal
    // The window's results are the document's.
    QCOMPARE(&window.compressReport(), &d->results().report);
    QCOMPARE(&window.isolines(), &d->results().isolines);
    QCOMPARE(window.dataset(), d->dataset());
    QCOMPARE(window.currentFile(), QString("hills"));
    // A reconstruction set on the document is what the viewport shows.
    ui::DerivedResults r = d->results();
    r.reconstruction = hills();
    d->setResults(r);
    QCOMPARE(window.viewport()->grid(), d->results().reconstruction);
    QCOMPARE(window.reconstruction(), d->results().reconstruction);
  }
};

QTEST_MAIN(DocumentTest)
#include "document_test.moc"
