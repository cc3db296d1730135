// SPDX-License-Identifier: AGPL-3.0-or-later
// OpenGL 3.3 core upload and drawing of height fields and slices.
#include "splinewave/ui/scene_renderer.hpp"

#include "splinewave/error.hpp"

#include <QFile>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>

#include <cstddef>
#include <utility>

// Q_INIT_RESOURCE must be used outside any namespace; the .qrc lives in a static library, so
// its registration is not linked in unless referenced.
static void initSplinewaveResources() { Q_INIT_RESOURCE(splinewave); }

namespace splinewave::ui {

namespace {

QOpenGLExtraFunctions& gl() { return *QOpenGLContext::currentContext()->extraFunctions(); }

QString readResource(const QString& path) {
  static const bool registered = (initSplinewaveResources(), true);
  (void)registered;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) throw Error("missing shader resource " + path.toStdString());
  return QString::fromUtf8(file.readAll());
}

} // namespace

SceneRenderer::SceneRenderer() = default;

SceneRenderer::~SceneRenderer() = default; // GL objects must be freed by release() beforehand

std::unique_ptr<QOpenGLShaderProgram> SceneRenderer::compile(const QString& name) {
  auto program = std::make_unique<QOpenGLShaderProgram>();
  const QString base = ":/splinewave/shaders/" + name;
  for (auto [type, suffix] : {std::pair{QOpenGLShader::Vertex, ".vert"},
                              std::pair{QOpenGLShader::Fragment, ".frag"}}) {
    if (!program->addShaderFromSourceCode(type, readResource(base + suffix)))
      throw Error("shader " + (base + suffix).toStdString() + " does not compile: " +
                  program->log().toStdString());
  }
  if (!program->link())
    throw Error("shader program " + name.toStdString() + " does not link: " +
                program->log().toStdString());
  return program;
}

void SceneRenderer::initialize(const QSize& pixelSize) {
  QOpenGLContext* context = QOpenGLContext::currentContext();
  if (!context) throw Error("no current OpenGL context");
  const QSurfaceFormat format = context->format();
  m_contextDescription =
      QString("%1, OpenGL %2.%3")
          .arg(reinterpret_cast<const char*>(gl().glGetString(GL_RENDERER)))
          .arg(format.majorVersion())
          .arg(format.minorVersion());
  if (context->isOpenGLES() || format.version() < qMakePair(3, 3))
    throw Error("OpenGL 3.3 core is required, the context is " +
                m_contextDescription.toStdString());

  m_surfaceProgram = compile("surface");
  m_sliceProgram = compile("slice");
  m_lineProgram = compile("line");

  create(m_surface);
  create(m_detail);

  m_lineVao.create();
  m_lineVertices.create();
  m_lineVao.bind();
  m_lineVertices.bind();
  for (int attribute = 0; attribute < 2; ++attribute) {
    gl().glEnableVertexAttribArray(GLuint(attribute));
    gl().glVertexAttribPointer(GLuint(attribute), 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                               reinterpret_cast<void*>(std::size_t(attribute) * 3 * sizeof(float)));
  }
  m_lineVao.release();

  // Textured quads (position, texture coordinate): the slice, and the screen-space overlay.
  for (auto [vao, vertices] : {std::pair{&m_sliceVao, &m_sliceVertices}, std::pair{&m_overlayVao, &m_overlayVertices}}) {
    vao->create();
    vertices->create();
    vao->bind();
    vertices->bind();
    gl().glEnableVertexAttribArray(0);
    gl().glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
    gl().glEnableVertexAttribArray(1);
    gl().glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float),
                               reinterpret_cast<void*>(3 * sizeof(float)));
    vao->release();
  }
  gl().glGenTextures(1, &m_sliceTexture);
  gl().glGenTextures(1, &m_overlayTexture);
  m_initialized = true;
  warmUp(pixelSize);
}

void SceneRenderer::warmUp(const QSize& pixelSize) {
  // Mesa's llvmpipe compiles each shader for the state it is drawn with at its first draw
  // (measured 60–80 ms for the first frame of the DEM, 19 ms for the next): draw one tiny
  // triangle, its edges, a slice and a line now, while the view is set up, so that the first
  // frame of real data does not stall the event loop.
  SurfaceMesh tiny;
  constexpr std::uint32_t n = 200;
  for (std::uint32_t j = 0; j < n; ++j)
    for (std::uint32_t i = 0; i < n; ++i)
      tiny.vertices.push_back(SurfaceVertex{{float(i) / n, float(j) / n, 0}, {0, 0, 1}, {1, 1, 1}});
  for (std::uint32_t j = 0; j + 1 < n; ++j)
    for (std::uint32_t i = 0; i + 1 < n; ++i)
      tiny.indices.insert(tiny.indices.end(), {i + n * j, i + 1 + n * j, i + 1 + n * (j + 1), i + n * j, i + 1 + n * (j + 1), i + n * (j + 1)});
  tiny.edges = uniqueEdges(tiny.indices);
  tiny.boundsMax = QVector3D(1, 1, 0);
  LineSet line;
  line.addPolyline({QVector3D(0, 0, 0), QVector3D(1, 1, 0)}, false, QVector3D(1, 1, 1));
  SliceImage slice;
  slice.image = QImage(2, 2, QImage::Format_RGBA8888);
  slice.image.fill(Qt::gray);
  slice.edgeX = QVector3D(1, 0, 0);
  slice.edgeY = QVector3D(0, 1, 0);
  const bool wireframe = m_wireframe;
  m_wireframe = true;
  Camera camera;
  camera.setSceneBounds(QVector3D(0, 0, 0), QVector3D(1, 1, 1));
  camera.reset();
  setSurface(tiny);
  setLines(line);
  render(camera, pixelSize);
  setSlice(slice);
  setOverlayImage(slice.image, QPoint(0, 0));
  render(camera, pixelSize);
  gl().glFinish();
  setOverlayImage(QImage(), QPoint());
  m_wireframe = wireframe;
  clearScene();
}

void SceneRenderer::release() {
  if (!m_initialized) return;
  destroy(m_surface);
  destroy(m_detail);
  m_hole = QVector4D(0, 0, 0, 0);
  m_sliceVao.destroy();
  m_sliceVertices.destroy();
  m_lineVao.destroy();
  m_lineVertices.destroy();
  m_lineProgram.reset();
  m_lineVertexCount = 0;
  gl().glDeleteTextures(1, &m_sliceTexture);
  m_sliceTexture = 0;
  m_overlayVao.destroy();
  m_overlayVertices.destroy();
  gl().glDeleteTextures(1, &m_overlayTexture);
  m_overlayTexture = 0;
  m_hasOverlay = false;
  m_surfaceProgram.reset();
  m_sliceProgram.reset();
  m_hasSlice = false;
  m_initialized = false;
}

void SceneRenderer::clearScene() {
  m_surface.indexCount = m_surface.edgeIndexCount = 0;
  m_detail.indexCount = m_detail.edgeIndexCount = 0;
  m_hole = QVector4D(0, 0, 0, 0);
  m_hasSlice = false;
  m_lineVertexCount = 0;
}

void SceneRenderer::setLines(const LineSet& lines) {
  m_lineVertexCount = int(lines.vertices.size());
  if (lines.empty()) return;
  m_lineVertices.bind();
  m_lineVertices.allocate(lines.vertices.data(), int(lines.vertices.size() * sizeof(LineVertex)));
  m_lineVertices.release();
}

void SceneRenderer::create(SurfaceBuffers& b) {
  b.vertices.create();
  for (auto [vao, indices] : {std::pair{&b.vao, &b.indices}, std::pair{&b.edgeVao, &b.edgeIndices}}) {
    indices->create();
    vao->create();
    vao->bind();
    b.vertices.bind();
    indices->bind(); // recorded in the VAO
    constexpr int stride = sizeof(SurfaceVertex);
    for (int attribute = 0; attribute < 3; ++attribute) {
      gl().glEnableVertexAttribArray(GLuint(attribute));
      gl().glVertexAttribPointer(GLuint(attribute), 3, GL_FLOAT, GL_FALSE, stride,
                                 reinterpret_cast<void*>(std::size_t(attribute) * 3 * sizeof(float)));
    }
    vao->release();
  }
}

void SceneRenderer::destroy(SurfaceBuffers& b) {
  b.vao.destroy();
  b.edgeVao.destroy();
  b.vertices.destroy();
  b.indices.destroy();
  b.edgeIndices.destroy();
  b.indexCount = b.edgeIndexCount = 0;
}

void SceneRenderer::upload(SurfaceBuffers& b, const SurfaceMesh& mesh) {
  b.indexCount = b.edgeIndexCount = 0;
  if (mesh.empty()) return;
  b.vao.bind();
  b.vertices.bind();
  b.vertices.allocate(mesh.vertices.data(), int(mesh.vertices.size() * sizeof(SurfaceVertex)));
  b.indices.bind();
  b.indices.allocate(mesh.indices.data(), int(mesh.indices.size() * sizeof(std::uint32_t)));
  b.vao.release();
  b.indexCount = int(mesh.indices.size());
  b.edgeVao.bind();
  b.edgeIndices.bind();
  b.edgeIndices.allocate(mesh.edges.data(), int(mesh.edges.size() * sizeof(std::uint32_t)));
  b.edgeVao.release();
  b.edgeIndexCount = int(mesh.edges.size());
}

void SceneRenderer::setSurface(const SurfaceMesh& mesh) {
  m_hasSlice = false;
  upload(m_surface, mesh);
}

void SceneRenderer::setDetailSurface(const SurfaceMesh& mesh) {
  upload(m_detail, mesh);
  m_hole = mesh.empty() ? QVector4D(0, 0, 0, 0) // all 0: no fragment is inside
                        : QVector4D(mesh.boundsMin.x(), mesh.boundsMin.y(), mesh.boundsMax.x(), mesh.boundsMax.y());
}

void SceneRenderer::setSlice(const SliceImage& slice, bool keepSurface) {
  if (!keepSurface) m_surface.indexCount = m_surface.edgeIndexCount = 0;
  m_hasSlice = false;
  const QImage image = slice.image.convertToFormat(QImage::Format_RGBA8888);
  if (image.isNull()) return;
  // Corners at the outer samples' centres: texture coordinates half a texel inwards.
  const float u0 = 0.5f / float(image.width()), u1 = 1.0f - u0;
  const float v0 = 0.5f / float(image.height()), v1 = 1.0f - v0;
  const QVector3D p00 = slice.corner, p10 = p00 + slice.edgeX, p01 = p00 + slice.edgeY,
                  p11 = p10 + slice.edgeY;
  const float quad[] = {p00.x(), p00.y(), p00.z(), u0, v0, p10.x(), p10.y(), p10.z(), u1, v0,
                        p11.x(), p11.y(), p11.z(), u1, v1, p00.x(), p00.y(), p00.z(), u0, v0,
                        p11.x(), p11.y(), p11.z(), u1, v1, p01.x(), p01.y(), p01.z(), u0, v1};
  m_sliceVertices.bind();
  m_sliceVertices.allocate(quad, int(sizeof(quad)));
  m_sliceVertices.release();

  uploadTexture(m_sliceTexture, image, GL_LINEAR);
  m_hasSlice = true;
}

void SceneRenderer::setOverlayImage(const QImage& source, const QPoint& topLeft) {
  m_hasOverlay = false;
  const QImage image = source.convertToFormat(QImage::Format_RGBA8888);
  if (image.isNull()) return;
  const float x0 = float(topLeft.x()), y0 = float(topLeft.y());
  const float x1 = x0 + float(image.width()), y1 = y0 + float(image.height());
  const float quad[] = {x0, y0, 0, 0, 0, x1, y0, 0, 1, 0, x1, y1, 0, 1, 1,
                        x0, y0, 0, 0, 0, x1, y1, 0, 1, 1, x0, y1, 0, 0, 1};
  m_overlayVertices.bind();
  m_overlayVertices.allocate(quad, int(sizeof(quad)));
  m_overlayVertices.release();
  uploadTexture(m_overlayTexture, image, GL_NEAREST); // pixel for pixel
  m_hasOverlay = true;
}

void SceneRenderer::uploadTexture(unsigned int texture, const QImage& image, int filter) {
  gl().glBindTexture(GL_TEXTURE_2D, texture);
  gl().glPixelStorei(GL_UNPACK_ALIGNMENT, 4); // RGBA8888 scanlines are 4-byte aligned
  gl().glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width(), image.height(), 0, GL_RGBA,
                    GL_UNSIGNED_BYTE, image.constBits());
  gl().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  gl().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  gl().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl().glBindTexture(GL_TEXTURE_2D, 0);
}

void SceneRenderer::drawTexturedQuad(QOpenGLVertexArrayObject& vao, unsigned int texture, const QMatrix4x4& modelView,
                                     const QMatrix4x4& projection) {
  QOpenGLExtraFunctions& f = gl();
  m_sliceProgram->bind();
  m_sliceProgram->setUniformValue("uModelView", modelView);
  m_sliceProgram->setUniformValue("uProjection", projection);
  m_sliceProgram->setUniformValue("uSlice", 0);
  f.glActiveTexture(GL_TEXTURE0);
  f.glBindTexture(GL_TEXTURE_2D, texture);
  vao.bind();
  f.glDrawArrays(GL_TRIANGLES, 0, 6);
  vao.release();
  f.glBindTexture(GL_TEXTURE_2D, 0);
  m_sliceProgram->release();
}

void SceneRenderer::render(const Camera& camera, const QSize& pixelSize) {
  QOpenGLExtraFunctions& f = gl();
  f.glViewport(0, 0, pixelSize.width(), pixelSize.height());
  f.glClearColor(m_background.redF(), m_background.greenF(), m_background.blueF(), 1.0f);
  f.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!m_initialized) return;
  f.glEnable(GL_DEPTH_TEST);
  f.glDisable(GL_CULL_FACE);

  const QMatrix4x4 view = camera.viewMatrix();
  const QMatrix4x4 projection =
      camera.projectionMatrix(double(pixelSize.width()) / std::max(1, pixelSize.height()));

  if (m_surface.indexCount > 0) {
    m_surfaceProgram->bind();
    m_surfaceProgram->setUniformValue("uModelView", view);
    m_surfaceProgram->setUniformValue("uProjection", projection);
    m_surfaceProgram->setUniformValue("uNormalMatrix", view.normalMatrix());
    // The surface, with the hole the detail patch fills (if any), then the patch.
    for (SurfaceBuffers* part : {&m_surface, &m_detail}) {
      if (part->indexCount == 0) continue;
      m_surfaceProgram->setUniformValue("uHole", part == &m_surface ? m_hole : QVector4D(0, 0, 0, 0));
      m_surfaceProgram->setUniformValue("uFlat", false);
      part->vao.bind();
      // Push the filled surface back a little so edges and overlay lines on it win the depth test.
      f.glEnable(GL_POLYGON_OFFSET_FILL);
      f.glPolygonOffset(1.0f, 1.0f);
      f.glDrawElements(GL_TRIANGLES, part->indexCount, GL_UNSIGNED_INT, nullptr);
      f.glDisable(GL_POLYGON_OFFSET_FILL);
      part->vao.release();
      if (m_wireframe && part->edgeIndexCount > 0) {
        m_surfaceProgram->setUniformValue("uFlat", true);
        m_surfaceProgram->setUniformValue("uFlatColor", QVector3D(0.4f, 0.4f, 0.4f));
        part->edgeVao.bind();
        f.glDrawElements(GL_LINES, part->edgeIndexCount, GL_UNSIGNED_INT, nullptr);
        part->edgeVao.release();
      }
    }
    m_surfaceProgram->release();
  }
  if (m_hasSlice) drawTexturedQuad(m_sliceVao, m_sliceTexture, view, projection);
  if (m_lineVertexCount > 0) {
    m_lineProgram->bind();
    m_lineProgram->setUniformValue("uModelView", view);
    m_lineProgram->setUniformValue("uProjection", projection);
    m_lineVao.bind();
    f.glDrawArrays(GL_LINES, 0, m_lineVertexCount);
    m_lineVao.release();
    m_lineProgram->release();
  }
  if (m_hasOverlay) {
    f.glDisable(GL_DEPTH_TEST);
    QMatrix4x4 pixels;
    pixels.ortho(0.0f, float(pixelSize.width()), float(pixelSize.height()), 0.0f, -1.0f, 1.0f);
    drawTexturedQuad(m_overlayVao, m_overlayTexture, QMatrix4x4(), pixels);
    f.glEnable(GL_DEPTH_TEST);
  }
}

} // namespace splinewave::ui
