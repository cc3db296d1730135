// SPDX-License-Identifier: AGPL-3.0-or-later
// OpenGL 3.3 core upload and drawing of height fields and slices.
#include "splinewave/ui/scene_renderer.hpp"

#include "splinewave/error.hpp"

#include <QFile>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>

#include <cstddef>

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

void SceneRenderer::initialize() {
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

  m_surfaceVao.create();
  m_surfaceVertices.create();
  m_surfaceIndices.create();
  m_surfaceVao.bind();
  m_surfaceVertices.bind();
  m_surfaceIndices.bind(); // recorded in the VAO
  constexpr int stride = sizeof(SurfaceVertex);
  for (int attribute = 0; attribute < 3; ++attribute) {
    gl().glEnableVertexAttribArray(GLuint(attribute));
    gl().glVertexAttribPointer(GLuint(attribute), 3, GL_FLOAT, GL_FALSE, stride,
                               reinterpret_cast<void*>(std::size_t(attribute) * 3 * sizeof(float)));
  }
  m_surfaceVao.release();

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

  m_sliceVao.create();
  m_sliceVertices.create();
  m_sliceVao.bind();
  m_sliceVertices.bind();
  gl().glEnableVertexAttribArray(0);
  gl().glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
  gl().glEnableVertexAttribArray(1);
  gl().glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float),
                             reinterpret_cast<void*>(3 * sizeof(float)));
  m_sliceVao.release();
  gl().glGenTextures(1, &m_sliceTexture);
  m_initialized = true;
}

void SceneRenderer::release() {
  if (!m_initialized) return;
  m_surfaceVao.destroy();
  m_surfaceVertices.destroy();
  m_surfaceIndices.destroy();
  m_sliceVao.destroy();
  m_sliceVertices.destroy();
  m_lineVao.destroy();
  m_lineVertices.destroy();
  m_lineProgram.reset();
  m_lineVertexCount = 0;
  gl().glDeleteTextures(1, &m_sliceTexture);
  m_sliceTexture = 0;
  m_surfaceProgram.reset();
  m_sliceProgram.reset();
  m_surfaceIndexCount = 0;
  m_hasSlice = false;
  m_initialized = false;
}

void SceneRenderer::clearScene() {
  m_surfaceIndexCount = 0;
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

void SceneRenderer::setSurface(const SurfaceMesh& mesh) {
  m_surfaceIndexCount = 0;
  m_hasSlice = false;
  if (mesh.empty()) return;
  m_surfaceVao.bind();
  m_surfaceVertices.bind();
  m_surfaceVertices.allocate(mesh.vertices.data(),
                             int(mesh.vertices.size() * sizeof(SurfaceVertex)));
  m_surfaceIndices.bind();
  m_surfaceIndices.allocate(mesh.indices.data(),
                            int(mesh.indices.size() * sizeof(std::uint32_t)));
  m_surfaceVao.release();
  m_surfaceIndexCount = int(mesh.indices.size());
}

void SceneRenderer::setSlice(const SliceImage& slice) {
  m_surfaceIndexCount = 0;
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

  gl().glBindTexture(GL_TEXTURE_2D, m_sliceTexture);
  gl().glPixelStorei(GL_UNPACK_ALIGNMENT, 4); // RGBA8888 scanlines are 4-byte aligned
  gl().glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width(), image.height(), 0, GL_RGBA,
                    GL_UNSIGNED_BYTE, image.constBits());
  gl().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl().glBindTexture(GL_TEXTURE_2D, 0);
  m_hasSlice = true;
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

  if (m_surfaceIndexCount > 0) {
    m_surfaceProgram->bind();
    m_surfaceProgram->setUniformValue("uModelView", view);
    m_surfaceProgram->setUniformValue("uProjection", projection);
    m_surfaceProgram->setUniformValue("uNormalMatrix", view.normalMatrix());
    m_surfaceProgram->setUniformValue("uFlat", false);
    m_surfaceVao.bind();
    // Push the filled surface back a little so edges and overlay lines on it win the depth test.
    f.glEnable(GL_POLYGON_OFFSET_FILL);
    f.glPolygonOffset(1.0f, 1.0f);
    f.glDrawElements(GL_TRIANGLES, m_surfaceIndexCount, GL_UNSIGNED_INT, nullptr);
    f.glDisable(GL_POLYGON_OFFSET_FILL);
    if (m_wireframe) {
      // glPolygonMode is desktop GL only, so not in QOpenGLExtraFunctions: resolve it.
      using PolygonMode = void (*)(GLenum, GLenum);
      const auto polygonMode = reinterpret_cast<PolygonMode>(
          QOpenGLContext::currentContext()->getProcAddress("glPolygonMode"));
      if (polygonMode) {
        m_surfaceProgram->setUniformValue("uFlat", true);
        m_surfaceProgram->setUniformValue("uFlatColor", QVector3D(0.4f, 0.4f, 0.4f));
        polygonMode(GL_FRONT_AND_BACK, GL_LINE);
        f.glDrawElements(GL_TRIANGLES, m_surfaceIndexCount, GL_UNSIGNED_INT, nullptr);
        polygonMode(GL_FRONT_AND_BACK, GL_FILL);
      }
    }
    m_surfaceVao.release();
    m_surfaceProgram->release();
  }
  if (m_hasSlice) {
    m_sliceProgram->bind();
    m_sliceProgram->setUniformValue("uModelView", view);
    m_sliceProgram->setUniformValue("uProjection", projection);
    m_sliceProgram->setUniformValue("uSlice", 0);
    f.glActiveTexture(GL_TEXTURE0);
    f.glBindTexture(GL_TEXTURE_2D, m_sliceTexture);
    m_sliceVao.bind();
    f.glDrawArrays(GL_TRIANGLES, 0, 6);
    m_sliceVao.release();
    f.glBindTexture(GL_TEXTURE_2D, 0);
    m_sliceProgram->release();
  }
  if (m_lineVertexCount > 0) {
    m_lineProgram->bind();
    m_lineProgram->setUniformValue("uModelView", view);
    m_lineProgram->setUniformValue("uProjection", projection);
    m_lineVao.bind();
    f.glDrawArrays(GL_LINES, 0, m_lineVertexCount);
    m_lineVao.release();
    m_lineProgram->release();
  }
}

} // namespace splinewave::ui
