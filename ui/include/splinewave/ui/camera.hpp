// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Orbit camera of the viewport, driven like ParaView / 3D Slicer: a virtual trackball rotates
/// the scene about a focal point, panning moves the focal point in the view plane, zooming
/// changes the distance to it. World space is right-handed with +z up (height fields rise in z).
/// Pure math on Qt's vector types, no OpenGL, so it is testable without a context.
#include <QMatrix4x4>
#include <QPointF>
#include <QQuaternion>
#include <QSizeF>
#include <QVector3D>

namespace splinewave::ui {

/// The named views of the keys 1 / 3 / 7 (and Ctrl+1/3/7 for the opposite sides).
enum class StandardView {
  Front,   ///< looking along +y (from the south), z up
  Back,    ///< looking along -y, z up
  Right,   ///< looking along -x (from the east), z up
  Left,    ///< looking along +x, z up
  Top,     ///< looking down -z, y up
  Bottom,  ///< looking up +z, y down
  Oblique, ///< from the south-west and above (the default for height fields)
};

/// A perspective orbit camera about a focal point.
class Camera {
public:
  Camera();

  /// Remembers the scene's bounding box (world units) so reset() and the clip planes fit it.
  /// An empty or inverted box is replaced by the unit cube.
  void setSceneBounds(const QVector3D& minCorner, const QVector3D& maxCorner);
  /// Size of the scene's bounding box (world units).
  QVector3D sceneExtent() const { return m_sceneMax - m_sceneMin; }
  /// Chooses the view reset() returns to (Oblique for terrain, Top for a slice).
  void setHomeView(StandardView view) { m_homeView = view; }
  /// The view reset() returns to.
  StandardView homeView() const { return m_homeView; }

  /// Width / height of the viewport, used by reset() and setStandardView() to fit the scene
  /// (default 1.6). Ignored unless positive and finite.
  void setAspect(double aspect);
  /// The aspect the fit uses.
  double aspect() const { return m_aspect; }

  /// Looks at the whole scene from the home view (the Enter key).
  void reset();
  /// Looks at the whole scene from \p view (the keys 1/3/7), keeping nothing of the old pose;
  /// the distance is the smallest at which the bounding box fits the frustum (5 % margin).
  void setStandardView(StandardView view);

  /// Trackball rotation for a drag from \p from to \p to, both in widget pixels of a viewport of
  /// \p viewportSize (origin top left, y down). The scene turns as if grabbed under the cursor.
  void rotate(const QPointF& from, const QPointF& to, const QSizeF& viewportSize);
  /// Moves the focal point so that the scene under the cursor follows a drag of \p deltaPixels
  /// (x right, y down) in a viewport of \p viewportSize.
  void pan(const QPointF& deltaPixels, const QSizeF& viewportSize);
  /// Multiplies the distance to the focal point by \p factor (< 1 moves closer), clamped so the
  /// camera neither passes the focal point nor flies out of sight.
  void zoom(double factor);

  /// World-to-eye transform.
  QMatrix4x4 viewMatrix() const;
  /// Perspective projection for a viewport of \p aspect = width / height, with near and far
  /// planes fitted to the scene bounds.
  QMatrix4x4 projectionMatrix(double aspect) const;

  /// The point the camera orbits about (world).
  QVector3D focalPoint() const { return m_focalPoint; }
  /// Distance from the eye to the focal point (world units).
  double distance() const { return m_distance; }
  /// Eye position (world).
  QVector3D eyePosition() const;
  /// Unit viewing direction, eye towards the focal point (world).
  QVector3D viewDirection() const;
  /// Unit up vector of the screen (world).
  QVector3D upVector() const;
  /// Camera-to-world rotation (the eye looks along its local -z, local +y is up).
  QQuaternion orientation() const { return m_orientation; }
  /// Vertical field of view in degrees.
  double verticalFieldOfView() const { return m_fovDegrees; }

  /// Sets the pose directly (projects restore it): focal point, camera-to-world rotation
  /// (normalised here) and distance (> 0, else kept).
  void setPose(const QVector3D& focalPoint, const QQuaternion& orientation, double distance);
  /// Moves the focal point by \p offset (world), keeping orientation and distance.
  void translate(const QVector3D& offset) { m_focalPoint += offset; }

  /// Camera-to-world rotation of a standard view.
  static QQuaternion standardOrientation(StandardView view);

private:
  double sceneRadius() const;

  QVector3D m_sceneMin{-1, -1, -1};
  QVector3D m_sceneMax{1, 1, 1};
  QVector3D m_focalPoint{0, 0, 0};
  QQuaternion m_orientation;
  double m_distance = 5.0;
  double m_fovDegrees = 30.0;
  double m_aspect = 1.6;
  StandardView m_homeView = StandardView::Oblique;
};

} // namespace splinewave::ui
