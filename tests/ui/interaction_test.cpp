// SPDX-License-Identifier: AGPL-3.0-or-later
// Viewport and window interaction on the sample DEM: the status-bar probe shows the position and
// value under the cursor, the wheel zooms toward the point under the cursor (it stays there),
// E toggles the edges, dropping a file opens it and lists it under the recent files.
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"
#include "test_support.hpp"

#include <QMimeData>
#include <QtTest>

using namespace splinewave;

class InteractionTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private:
  std::unique_ptr<ui::MainWindow> m_window;

private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("SplinewaveTests");
    QCoreApplication::setApplicationName("interaction_test");
    if (ui::test::sampleDem().isEmpty()) QSKIP("sample DEM not found");
  }

  void init() {
    m_window = std::make_unique<ui::MainWindow>();
    m_window->setErrorDialogsEnabled(false);
    m_window->setAutoCompress(false);
    m_window->resize(1200, 800);
    m_window->loadFile(ui::test::sampleDem());
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    m_window->viewport()->setFocus();
    QTest::keyClick(m_window->viewport(), Qt::Key_7);
  }
  void cleanup() { m_window.reset(); }

  void probeShowsPositionAndValueUnderTheCursor() {
    ui::Viewport* v = m_window->viewport();
    const QPoint p = v->widgetPosition(100, 200).toPoint();
    QMouseEvent move(QEvent::MouseMove, QPointF(p), v->mapToGlobal(QPointF(p)), Qt::NoButton, Qt::NoButton,
                     Qt::NoModifier);
    QApplication::sendEvent(v, &move);
    const QString text = m_window->probeText();
    const auto hit = v->pick(QPointF(p));
    QVERIFY(hit);
    QVERIFY2(std::abs((*hit)[0] - 100) < 1.5 && std::abs((*hit)[1] - 200) < 1.5, qPrintable(text));
    const grid::Grid& g = *m_window->dataset();
    const double sample = g.values[100 + g.dims[0] * 200];
    QVERIFY2(std::abs((*hit)[2] - sample) < 40, qPrintable(QString("%1 vs sample %2").arg((*hit)[2]).arg(sample)));
    // The probe prints the picked point (2 decimals).
    QVERIFY2(text.contains(QString("x %1").arg((*hit)[0], 0, 'f', 2)) && text.contains(QString("y %1").arg((*hit)[1], 0, 'f', 2)) &&
                 text.contains("value"),
             qPrintable(text));
    // Off the data the probe is empty.
    QMouseEvent away(QEvent::MouseMove, QPointF(3, 3), v->mapToGlobal(QPointF(3, 3)), Qt::NoButton, Qt::NoButton,
                     Qt::NoModifier);
    QApplication::sendEvent(v, &away);
    QVERIFY(m_window->probeText().isEmpty());
  }

  void wheelZoomsTowardTheCursor() {
    ui::Viewport* v = m_window->viewport();
    const QPointF cursor = v->widgetPosition(60, 60);
    const double before = v->camera().distance();
    QWheelEvent wheel(cursor, v->mapToGlobal(cursor), QPoint(), QPoint(0, 240), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(v, &wheel);
    QVERIFY(v->camera().distance() < before * 0.8);
    const QPointF after = v->widgetPosition(60, 60);
    QVERIFY2(std::hypot(after.x() - cursor.x(), after.y() - cursor.y()) < 3.0,
             qPrintable(QString("(%1, %2) → (%3, %4)").arg(cursor.x()).arg(cursor.y()).arg(after.x()).arg(after.y())));
    // The centre of the view moved toward the cursor (a plain zoom would keep it fixed).
    const QPointF centreSample = v->widgetPosition(201, 171);
    QVERIFY(std::hypot(centreSample.x() - v->width() / 2.0, centreSample.y() - v->height() / 2.0) > 20);
  }

  void eTogglesTheEdges() {
    ui::Viewport* v = m_window->viewport();
    QVERIFY(!v->wireframe());
    QTest::keyClick(v, Qt::Key_E);
    QVERIFY(v->wireframe());
    QTest::keyClick(v, Qt::Key_E);
    QVERIFY(!v->wireframe());
  }

  void droppingAFileOpensItAndListsItAsRecent() {
    const QString goblet =
        QFileInfo(QFileInfo(ui::test::sampleDem()).dir().filePath("../parametric/goblet.json")).canonicalFilePath();
    QMimeData data;
    data.setUrls({QUrl::fromLocalFile(goblet)});
    QSignalSpy errors(m_window.get(), &ui::MainWindow::errorReported);
    QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    // Delivered to the window's event handler directly: QApplication routes a Drop only during a
    // drag the drag manager started, which a test cannot simulate.
    static_cast<QObject*>(m_window.get())->event(&drop);
    QTest::qWait(200);
    QVERIFY2(errors.isEmpty(), qPrintable(errors.value(0).value(0).toString()));
    QTRY_COMPARE(m_window->currentFile(), goblet);
    QCOMPARE(m_window->viewport()->displayMode(), ui::Viewport::DisplayMode::Mesh);
    QSettings settings;
    QCOMPARE(settings.value("recentFiles").toStringList().value(0), goblet);
  }
};

QTEST_MAIN(InteractionTest)
#include "interaction_test.moc"
