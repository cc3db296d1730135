// SPDX-License-Identifier: AGPL-3.0-or-later
// Camera: standard views look where their names say, reset fits the scene, trackball / pan /
// zoom move the camera the way a user expects (ParaView conventions). No OpenGL.
#include "splinewave/ui/camera.hpp"

#include <QtTest>

using splinewave::ui::Camera;
using splinewave::ui::StandardView;

namespace {

bool near(const QVector3D& a, const QVector3D& b, float tolerance = 1e-4f) {
  return (a - b).length() <= tolerance;
}

/// Projects a world point to normalized device coordinates.
QVector3D project(const Camera& camera, const QVector3D& p, double aspect) {
  return (camera.projectionMatrix(aspect) * camera.viewMatrix()).map(p);
}

} // namespace

class CameraTest : public QObject {
  Q_OBJECT

private slots:
  void standardViewsLookAlongTheirAxes() {
    Camera camera;
    camera.setStandardView(StandardView::Front);
    QVERIFY(near(camera.viewDirection(), {0, 1, 0}));
    QVERIFY(near(camera.upVector(), {0, 0, 1}));
    camera.setStandardView(StandardView::Right);
    QVERIFY(near(camera.viewDirection(), {-1, 0, 0}));
    QVERIFY(near(camera.upVector(), {0, 0, 1}));
    camera.setStandardView(StandardView::Top);
    QVERIFY(near(camera.viewDirection(), {0, 0, -1}));
    QVERIFY(near(camera.upVector(), {0, 1, 0}));
    camera.setStandardView(StandardView::Bottom);
    QVERIFY(near(camera.viewDirection(), {0, 0, 1}));
    camera.setStandardView(StandardView::Oblique);
    QVERIFY(camera.viewDirection().z() < -0.3f); // looks down
    QVERIFY(camera.upVector().z() > 0.5f);       // z stays up on screen
  }

  void resetFitsTheWholeSceneInView() {
    Camera camera;
    camera.setSceneBounds({0, -300, 0}, {400, 0, 50});
    const double aspect = 1280.0 / 800.0;
    camera.setAspect(aspect);
    for (StandardView view : {StandardView::Oblique, StandardView::Front, StandardView::Top,
                              StandardView::Right}) {
      camera.setStandardView(view);
      QVERIFY(near(camera.focalPoint(), {200, -150, 25}));
      double largest = 0;
      for (int c = 0; c < 8; ++c) {
        const QVector3D p((c & 1) ? 400 : 0, (c & 2) ? 0 : -300, (c & 4) ? 50 : 0);
        const QVector3D ndc = project(camera, p, aspect);
        QVERIFY2(std::abs(ndc.x()) <= 1 && std::abs(ndc.y()) <= 1 && std::abs(ndc.z()) <= 1,
                 "a corner of the scene is clipped");
        largest = std::max({largest, double(std::abs(ndc.x())), double(std::abs(ndc.y()))});
      }
      QVERIFY2(largest > 0.8, "the scene should fill most of the view");
    }
  }

  void rotateTurnsTheSceneWithTheMouse() {
    Camera camera;
    camera.setStandardView(StandardView::Front);
    const QSizeF size(800, 600);
    // Dragging right turns the scene to the right: the camera swings to the left (west), so a
    // point on the +x side comes towards the viewer.
    camera.rotate({400, 300}, {500, 300}, size);
    QVERIFY(camera.viewDirection().x() > 0.1f);
    QVERIFY(near(camera.upVector(), {0, 0, 1}, 1e-3f)); // horizontal drag keeps z up
    // Dragging back returns (trackball is reversible along the same path).
    camera.rotate({500, 300}, {400, 300}, size);
    QVERIFY(near(camera.viewDirection(), {0, 1, 0}, 1e-3f));
  }

  void panMovesTheSceneWithTheCursor() {
    Camera camera;
    camera.setSceneBounds({-1, -1, -1}, {1, 1, 1});
    camera.setStandardView(StandardView::Top);
    const double aspect = 1.0;
    const QVector3D origin(0, 0, 0);
    const QVector3D before = project(camera, origin, aspect);
    camera.pan({100, 0}, {400, 400}); // 100 px right of 400 = 0.5 in NDC
    const QVector3D after = project(camera, origin, aspect);
    QCOMPARE(qRound((after.x() - before.x()) * 100), 50);
    QCOMPARE(qRound((after.y() - before.y()) * 100), 0);
  }

  void zoomChangesDistanceWithinLimits() {
    Camera camera;
    camera.reset();
    const double d = camera.distance();
    camera.zoom(0.5);
    QCOMPARE(camera.distance(), d * 0.5);
    for (int i = 0; i < 200; ++i) camera.zoom(0.5);
    QVERIFY(camera.distance() > 0);
    camera.zoom(-1); // ignored
    camera.zoom(std::numeric_limits<double>::quiet_NaN());
    QVERIFY(camera.distance() > 0);
  }
};

QTEST_APPLESS_MAIN(CameraTest)
#include "camera_test.moc"
