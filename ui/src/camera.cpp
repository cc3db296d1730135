// SPDX-License-Identifier: AGPL-3.0-or-later
// Orbit camera with a virtual trackball (Shoemake's arcball with Bell's hyperbolic sheet
// outside the ball, as in ParaView's vtkInteractorStyleTrackballCamera family).
#include "splinewave/ui/camera.hpp"

#include <algorithm>
#include <cmath>

namespace splinewave::ui {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Maps a widget pixel onto the trackball: a sphere of radius 1 over the smaller viewport side,
/// continued by a hyperbolic sheet so drags outside the ball still rotate smoothly.
QVector3D trackballPoint(const QPointF& pixel, const QSizeF& size) {
  const double scale = std::max(1.0, std::min(size.width(), size.height())) / 2.0;
  const double x = (pixel.x() - size.width() / 2.0) / scale;
  const double y = (size.height() / 2.0 - pixel.y()) / scale;
  const double r2 = x * x + y * y;
  const double z = r2 <= 0.5 ? std::sqrt(1.0 - r2) : 0.5 / std::sqrt(r2);
  return QVector3D(float(x), float(y), float(z)).normalized();
}

} // namespace

Camera::Camera() { reset(); }

void Camera::setSceneBounds(const QVector3D& minCorner, const QVector3D& maxCorner) {
  const bool valid = minCorner.x() <= maxCorner.x() && minCorner.y() <= maxCorner.y() &&
                     minCorner.z() <= maxCorner.z() && (maxCorner - minCorner).length() > 0;
  m_sceneMin = valid ? minCorner : QVector3D(-1, -1, -1);
  m_sceneMax = valid ? maxCorner : QVector3D(1, 1, 1);
}

double Camera::sceneRadius() const {
  return std::max(1e-30, double((m_sceneMax - m_sceneMin).length()) / 2.0);
}

void Camera::reset() { setStandardView(m_homeView); }

void Camera::setPose(const QVector3D& focalPoint, const QQuaternion& orientation, double distance) {
  m_focalPoint = focalPoint;
  if (!orientation.isNull())
    m_orientation = std::abs(orientation.lengthSquared() - 1.0f) > 1e-5f ? orientation.normalized() : orientation;
  if (distance > 0 && std::isfinite(distance)) m_distance = distance;
}

void Camera::setStandardView(StandardView view) {
  m_orientation = standardOrientation(view);
  m_focalPoint = (m_sceneMin + m_sceneMax) / 2.0f;
  // Closest distance at which all eight corners of the bounds lie inside the frustum: a corner
  // at eye-space offset (x, y, z) from the focal point needs d >= z + |x| / tan(h/2) and
  // d >= z + |y| / tan(v/2).
  const double tanV = std::tan(m_fovDegrees / 2.0 * kPi / 180.0);
  const double tanH = tanV * m_aspect;
  const QQuaternion toEye = m_orientation.conjugated();
  double distance = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const QVector3D p((corner & 1) ? m_sceneMax.x() : m_sceneMin.x(),
                      (corner & 2) ? m_sceneMax.y() : m_sceneMin.y(),
                      (corner & 4) ? m_sceneMax.z() : m_sceneMin.z());
    const QVector3D e = toEye.rotatedVector(p - m_focalPoint);
    distance = std::max({distance, e.z() + std::abs(e.x()) / tanH, e.z() + std::abs(e.y()) / tanV});
  }
  m_distance = std::max(distance * 1.05, sceneRadius() * 1e-3);
}

void Camera::setAspect(double aspect) {
  if (aspect > 0 && std::isfinite(aspect)) m_aspect = aspect;
}

QQuaternion Camera::standardOrientation(StandardView view) {
  // fromAxes takes the camera's right, up and backward (towards the viewer) axes in world space.
  switch (view) {
  case StandardView::Front:
    return QQuaternion::fromAxes({1, 0, 0}, {0, 0, 1}, {0, -1, 0});
  case StandardView::Back:
    return QQuaternion::fromAxes({-1, 0, 0}, {0, 0, 1}, {0, 1, 0});
  case StandardView::Right:
    return QQuaternion::fromAxes({0, 1, 0}, {0, 0, 1}, {1, 0, 0});
  case StandardView::Left:
    return QQuaternion::fromAxes({0, -1, 0}, {0, 0, 1}, {-1, 0, 0});
  case StandardView::Top:
    return QQuaternion();
  case StandardView::Bottom:
    return QQuaternion::fromAxes({1, 0, 0}, {0, -1, 0}, {0, 0, -1});
  case StandardView::Oblique:
    break;
  }
  // From the south-west, 35 degrees above the horizon: azimuth first (about world z), then
  // tilt the front view back.
  const QQuaternion azimuth = QQuaternion::fromAxisAndAngle(0, 0, 1, -30.0f);
  const QQuaternion front = standardOrientation(StandardView::Front);
  const QQuaternion tilt = QQuaternion::fromAxisAndAngle(1, 0, 0, -35.0f);
  return (azimuth * front * tilt).normalized();
}

void Camera::rotate(const QPointF& from, const QPointF& to, const QSizeF& viewportSize) {
  const QVector3D a = trackballPoint(from, viewportSize);
  const QVector3D b = trackballPoint(to, viewportSize);
  const QVector3D axis = QVector3D::crossProduct(a, b);
  const double sinAngle = axis.length();
  if (sinAngle < 1e-9) return;
  const double angle = std::atan2(sinAngle, double(QVector3D::dotProduct(a, b)));
  // A rotation R of the scene in eye space is the inverse rotation of the camera; the axis is in
  // camera coordinates, so it composes on the right of the camera-to-world rotation.
  const QQuaternion sceneRotation =
      QQuaternion::fromAxisAndAngle(axis / float(sinAngle), float(angle * 180.0 / kPi));
  m_orientation = (m_orientation * sceneRotation.inverted()).normalized();
}

void Camera::pan(const QPointF& deltaPixels, const QSizeF& viewportSize) {
  const double height = std::max(1.0, viewportSize.height());
  const double halfFov = m_fovDegrees / 2.0 * kPi / 180.0;
  const double worldPerPixel = 2.0 * m_distance * std::tan(halfFov) / height;
  const QVector3D right = m_orientation.rotatedVector({1, 0, 0});
  const QVector3D up = m_orientation.rotatedVector({0, 1, 0});
  // Dragging right moves the scene right, i.e. the focal point left.
  m_focalPoint -= float(worldPerPixel) * (right * float(deltaPixels.x()) -
                                          up * float(deltaPixels.y()));
}

void Camera::zoom(double factor) {
  if (!(factor > 0) || !std::isfinite(factor)) return;
  const double radius = sceneRadius();
  m_distance = std::clamp(m_distance * factor, radius * 1e-4, radius * 1e3);
}

QMatrix4x4 Camera::viewMatrix() const {
  QMatrix4x4 view;
  view.translate(0, 0, float(-m_distance));
  view.rotate(m_orientation.conjugated());
  view.translate(-m_focalPoint);
  return view;
}

QMatrix4x4 Camera::projectionMatrix(double aspect) const {
  const double radius = sceneRadius();
  // Distance from the eye to the scene centre, so the clip planes bracket the bounding sphere
  // wherever panning has moved the focal point.
  const QVector3D centre = (m_sceneMin + m_sceneMax) / 2.0f;
  const double centreDepth = QVector3D::dotProduct(centre - eyePosition(), viewDirection());
  const double farPlane = std::max(centreDepth + radius * 1.1, radius * 1e-3);
  const double nearPlane = std::max(centreDepth - radius * 1.1, farPlane * 1e-4);
  QMatrix4x4 projection;
  projection.perspective(float(m_fovDegrees), float(std::max(1e-6, aspect)), float(nearPlane),
                         float(farPlane));
  return projection;
}

QVector3D Camera::eyePosition() const {
  return m_focalPoint - viewDirection() * float(m_distance);
}

QVector3D Camera::viewDirection() const { return m_orientation.rotatedVector({0, 0, -1}); }

QVector3D Camera::upVector() const { return m_orientation.rotatedVector({0, 1, 0}); }

} // namespace splinewave::ui
