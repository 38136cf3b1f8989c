#include "widgets/viewport/viewport_renderer.h"

#include "widgets/viewport/viewport_shaders.h"

namespace dojo::widgets {
namespace {

// Clear colour, sun direction (towards the light) and selection look.
constexpr float kBackground[3] = {0.15f, 0.16f, 0.18f};
const Eigen::Vector3f kLightDirection = Eigen::Vector3f(0.45f, -0.35f, 1.0f).normalized();
constexpr float kSelectedHighlight = 0.35f;
const Eigen::Vector3f kSelectionEdgeColor(1.0f, 0.85f, 0.2f);

// Links a program from two sources, appending any log to `error`.
bool buildProgram(QOpenGLShaderProgram& program, const char* vertex, const char* fragment, QString* error) {
  const bool ok = program.addShaderFromSourceCode(QOpenGLShader::Vertex, vertex) &&
                  program.addShaderFromSourceCode(QOpenGLShader::Fragment, fragment) && program.link();
  if (!ok && error) *error += program.log();
  return ok;
}

}  // namespace

ViewportRenderer::ViewportRenderer() = default;

ViewportRenderer::~ViewportRenderer() = default;

bool ViewportRenderer::initialize(QString* error) {
  initializeOpenGLFunctions();
  // Both programs, with their uniform locations.
  if (!buildProgram(m_surfaceProgram, shaders::kSurfaceVertex, shaders::kSurfaceFragment, error)) return false;
  if (!buildProgram(m_lineProgram, shaders::kLineVertex, shaders::kLineFragment, error)) return false;
  m_surface.viewProjection = m_surfaceProgram.uniformLocation("uViewProjection");
  m_surface.model = m_surfaceProgram.uniformLocation("uModel");
  m_surface.normalMatrix = m_surfaceProgram.uniformLocation("uNormalMatrix");
  m_surface.color = m_surfaceProgram.uniformLocation("uColor");
  m_surface.eye = m_surfaceProgram.uniformLocation("uEye");
  m_surface.lightDirection = m_surfaceProgram.uniformLocation("uLightDirection");
  m_surface.highlight = m_surfaceProgram.uniformLocation("uHighlight");
  m_line.viewProjection = m_lineProgram.uniformLocation("uViewProjection");
  m_line.model = m_lineProgram.uniformLocation("uModel");

  // The shared unit meshes, grid and axes live as long as the context.
  m_box = upload(PrimitiveMeshes::box());
  m_sphere = upload(PrimitiveMeshes::sphere());
  m_cylinder = upload(PrimitiveMeshes::cylinder());
  m_plane = upload(PrimitiveMeshes::plane());
  m_grid = upload(PrimitiveMeshes::grid());
  m_axes = upload(PrimitiveMeshes::axes());
  m_unitBoxEdges = upload(PrimitiveMeshes::boxEdges(Eigen::Vector3f::Constant(-0.5f), Eigen::Vector3f::Constant(0.5f),
                                                    kSelectionEdgeColor));
  m_initialized = true;
  return true;
}

void ViewportRenderer::releaseResources() {
  // Destroying the wrappers deletes their GL objects in the current context.
  m_box.reset();
  m_sphere.reset();
  m_cylinder.reset();
  m_plane.reset();
  m_grid.reset();
  m_axes.reset();
  m_unitBoxEdges.reset();
  m_custom.clear();
  m_surfaceProgram.removeAllShaders();
  m_lineProgram.removeAllShaders();
  m_initialized = false;
}

void ViewportRenderer::uploadCustomMeshes(const SceneDrawList& scene) {
  m_custom.clear();
  m_custom.resize(static_cast<std::size_t>(scene.bodyCount()));
  for (int i = 0; i < scene.bodyCount(); ++i) {
    const core::BodyVisual& body = scene.description().bodies[static_cast<std::size_t>(i)];
    if (body.shape != core::BodyVisual::Shape::Mesh) continue;
    const TriangleMesh mesh = PrimitiveMeshes::fromTriangles(body.meshVertices, body.meshTriangles);
    if (mesh.triangleCount() > 0) m_custom[static_cast<std::size_t>(i)] = upload(mesh);
  }
}

std::unique_ptr<ViewportRenderer::GpuMesh> ViewportRenderer::upload(const TriangleMesh& mesh) {
  auto gpu = std::make_unique<GpuMesh>();
  // Interleave position and normal: six floats per vertex.
  std::vector<float> data;
  data.reserve(mesh.positions.size() * 6);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    data.insert(data.end(), mesh.positions[i].data(), mesh.positions[i].data() + 3);
    data.insert(data.end(), mesh.normals[i].data(), mesh.normals[i].data() + 3);
  }
  gpu->vao.create();
  gpu->vao.bind();
  gpu->vertices.create();
  gpu->vertices.bind();
  gpu->vertices.allocate(data.data(), static_cast<int>(data.size() * sizeof(float)));
  gpu->indices.create();
  gpu->indices.bind();
  gpu->indices.allocate(mesh.indices.data(), static_cast<int>(mesh.indices.size() * sizeof(std::uint32_t)));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  gpu->vao.release();
  gpu->count = static_cast<int>(mesh.indices.size());
  return gpu;
}

std::unique_ptr<ViewportRenderer::GpuMesh> ViewportRenderer::upload(const LineSet& lines) {
  auto gpu = std::make_unique<GpuMesh>();
  // Interleave position and colour; lines are drawn unindexed.
  std::vector<float> data;
  data.reserve(lines.positions.size() * 6);
  for (std::size_t i = 0; i < lines.positions.size(); ++i) {
    data.insert(data.end(), lines.positions[i].data(), lines.positions[i].data() + 3);
    data.insert(data.end(), lines.colors[i].data(), lines.colors[i].data() + 3);
  }
  gpu->vao.create();
  gpu->vao.bind();
  gpu->vertices.create();
  gpu->vertices.bind();
  gpu->vertices.allocate(data.data(), static_cast<int>(data.size() * sizeof(float)));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  gpu->vao.release();
  gpu->count = static_cast<int>(lines.positions.size());
  gpu->lines = true;
  return gpu;
}

void ViewportRenderer::drawMesh(GpuMesh& mesh) {
  mesh.vao.bind();
  glDrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
  mesh.vao.release();
}

void ViewportRenderer::drawLines(GpuMesh& mesh, const Eigen::Matrix4f& model) {
  glUniformMatrix4fv(m_line.model, 1, GL_FALSE, model.data());
  mesh.vao.bind();
  glDrawArrays(GL_LINES, 0, mesh.count);
  mesh.vao.release();
}

ViewportRenderer::GpuMesh* ViewportRenderer::meshFor(const DrawItem& item) {
  switch (item.mesh) {
    case MeshKind::Box: return m_box.get();
    case MeshKind::Sphere: return m_sphere.get();
    case MeshKind::Cylinder: return m_cylinder.get();
    case MeshKind::Plane: return m_plane.get();
    case MeshKind::Custom:
      return static_cast<std::size_t>(item.body) < m_custom.size() ? m_custom[static_cast<std::size_t>(item.body)].get()
                                                                    : nullptr;
  }
  return nullptr;
}

void ViewportRenderer::render(const SceneDrawList& scene, const OrbitCamera& camera, int selectedBody,
                              int framebufferWidth, int framebufferHeight) {
  // Frame state: set fully every frame, since QPainter overlays change it between frames.
  glViewport(0, 0, framebufferWidth, framebufferHeight);
  glClearColor(kBackground[0], kBackground[1], kBackground[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!m_initialized) return;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  const Eigen::Matrix4f viewProjection = camera.projectionMatrix() * camera.viewMatrix();

  // Surfaces, pushed back a little so grid lines on a ground plane stay visible.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  m_surfaceProgram.bind();
  const Eigen::Vector3f eye = camera.eye();
  glUniformMatrix4fv(m_surface.viewProjection, 1, GL_FALSE, viewProjection.data());
  glUniform3fv(m_surface.eye, 1, eye.data());
  glUniform3fv(m_surface.lightDirection, 1, kLightDirection.data());
  for (const DrawItem& item : scene.items()) {
    GpuMesh* mesh = meshFor(item);
    if (!mesh) continue;
    glUniformMatrix4fv(m_surface.model, 1, GL_FALSE, item.model.data());
    glUniformMatrix3fv(m_surface.normalMatrix, 1, GL_FALSE, item.normalMatrix.data());
    glUniform4fv(m_surface.color, 1, item.color.data());
    glUniform1f(m_surface.highlight, item.body == selectedBody ? kSelectedHighlight : 0.0f);
    drawMesh(*mesh);
  }
  m_surfaceProgram.release();
  glDisable(GL_POLYGON_OFFSET_FILL);

  // Grid and axes, then the selected body's bounding box.
  m_lineProgram.bind();
  glUniformMatrix4fv(m_line.viewProjection, 1, GL_FALSE, viewProjection.data());
  drawLines(*m_grid, Eigen::Matrix4f::Identity());
  drawLines(*m_axes, Eigen::Matrix4f::Identity());
  if (selectedBody >= 0 && selectedBody < scene.bodyCount()) {
    const Eigen::AlignedBox3f box = scene.localBounds(selectedBody);
    // Slightly larger than the body so the edges are not hidden by its faces.
    const Eigen::Vector3f extent = box.sizes().cwiseMax(1e-3f) * 1.04f;
    const Eigen::Affine3f model = scene.bodyTransform(selectedBody) * Eigen::Translation3f(box.center()) *
                                  Eigen::Scaling(extent);
    drawLines(*m_unitBoxEdges, model.matrix());
  }
  m_lineProgram.release();
}

}  // namespace dojo::widgets
