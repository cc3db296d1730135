// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The OpenGL side of the viewport: owns the shader programs, buffers and textures, uploads
/// SurfaceMesh / SliceImage data and draws them for a Camera. Every member function except the
/// constructor and accessors needs the owning widget's context to be current (OpenGL 3.3 core).
#include "splinewave/ui/camera.hpp"
#include "splinewave/ui/grid_geometry.hpp"
#include "splinewave/ui/mesh_geometry.hpp"

#include <QColor>
#include <QImage>
#include <QPoint>
#include <QOpenGLBuffer>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QSize>
#include <QString>
#include <QVector4D>

#include <memory>

namespace splinewave::ui {

/// Uploads and draws the scene of one viewport.
class SceneRenderer {
public:
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Compiles the shaders from the resources (:/splinewave/shaders/) and creates the GL objects.
  /// Throws splinewave::Error naming the shader and the compiler log if that fails, or if the
  /// context is older than OpenGL 3.3.
  /// \p pixelSize: the framebuffer's, for drawing the warm-up scene (see warmUp).
  void initialize(const QSize& pixelSize = QSize(8, 8));
  /// True after a successful initialize() and until release().
  bool isInitialized() const { return m_initialized; }
  /// Frees every GL object (call with the context current, e.g. on aboutToBeDestroyed).
  void release();

  /// Replaces the scene by \p mesh (uploaded now). An empty mesh clears the scene.
  void setSurface(const SurfaceMesh& mesh);
  /// A finer surface drawn in place of the surface's part inside its x-y bounds (a zoomed-in
  /// view's patch, Viewport::setDetailPatch); an empty mesh removes it. Kept by setSurface.
  void setDetailSurface(const SurfaceMesh& mesh);
  /// True while a detail surface is drawn.
  bool hasDetailSurface() const { return m_detail.indexCount > 0; }
  /// Replaces the scene by the textured quad of \p slice (uploaded now); with \p keepSurface,
  /// the surface stays and the slice is drawn with it (a volume's slice through its isosurface).
  void setSlice(const SliceImage& slice, bool keepSurface = false);
  /// Removes whatever is shown (the overlay lines too).
  void clearScene();
  /// Replaces the overlay lines (drawn over the surface, unlit).
  void setLines(const LineSet& lines);
  /// An image drawn over everything at device-pixel position \p topLeft (origin top left), e.g.
  /// the colour bar; texels with alpha < 0.5 are not drawn. A null image removes it.
  void setOverlayImage(const QImage& image, const QPoint& topLeft);
  /// Draws the surface's edges over it (the E key).
  void setWireframe(bool on) { m_wireframe = on; }
  bool wireframe() const { return m_wireframe; }

  /// Clears to the background and draws the scene for \p camera into the bound framebuffer of
  /// \p pixelSize device pixels.
  void render(const Camera& camera, const QSize& pixelSize);

  /// Background colour (ParaView's default blue-grey).
  void setBackground(const QColor& color) { m_background = color; }
  /// The background colour.
  QColor background() const { return m_background; }
  /// "GL_RENDERER, GL_VERSION" of the context, after initialize().
  QString contextDescription() const { return m_contextDescription; }

private:
  std::unique_ptr<QOpenGLShaderProgram> compile(const QString& name);
  /// Draws a tiny scene once so the driver compiles its shader variants at initialize().
  void warmUp(const QSize& pixelSize);
  /// Uploads \p image (RGBA8888) into \p texture with \p filter (GL_LINEAR / GL_NEAREST).
  void uploadTexture(unsigned int texture, const QImage& image, int filter);
  /// Draws the 6-vertex quad of \p vao textured with \p texture (the slice program).
  void drawTexturedQuad(QOpenGLVertexArrayObject& vao, unsigned int texture, const QMatrix4x4& modelView,
                        const QMatrix4x4& projection);

  bool m_initialized = false;
  QColor m_background{82, 87, 110};
  QString m_contextDescription;

  std::unique_ptr<QOpenGLShaderProgram> m_surfaceProgram;
  std::unique_ptr<QOpenGLShaderProgram> m_sliceProgram;
  /// One surface's GL objects: two VAOs over one vertex buffer, the triangles and the
  /// wireframe's edge pairs.
  struct SurfaceBuffers {
    QOpenGLVertexArrayObject vao, edgeVao;
    QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
    QOpenGLBuffer edgeIndices{QOpenGLBuffer::IndexBuffer};
    int indexCount = 0, edgeIndexCount = 0;
  };
  /// Creates \p b's buffers and records the vertex layout in its VAOs.
  void create(SurfaceBuffers& b);
  /// Uploads \p mesh into \p b (an empty mesh: nothing drawn).
  void upload(SurfaceBuffers& b, const SurfaceMesh& mesh);
  static void destroy(SurfaceBuffers& b);
  SurfaceBuffers m_surface;     ///< the scene's surface
  SurfaceBuffers m_detail;      ///< a zoomed-in view's finer patch (setDetailSurface)
  QVector4D m_hole{0, 0, 0, 0}; ///< the patch's local x0, y0, x1, y1 (all 0: none)

  std::unique_ptr<QOpenGLShaderProgram> m_lineProgram;
  QOpenGLVertexArrayObject m_lineVao;
  QOpenGLBuffer m_lineVertices{QOpenGLBuffer::VertexBuffer};
  int m_lineVertexCount = 0;
  bool m_wireframe = false;

  QOpenGLVertexArrayObject m_overlayVao;
  QOpenGLBuffer m_overlayVertices{QOpenGLBuffer::VertexBuffer};
  unsigned int m_overlayTexture = 0;
  bool m_hasOverlay = false;

  QOpenGLVertexArrayObject m_sliceVao;
  QOpenGLBuffer m_sliceVertices{QOpenGLBuffer::VertexBuffer};
  unsigned int m_sliceTexture = 0;
  bool m_hasSlice = false;
};

} // namespace splinewave::ui
