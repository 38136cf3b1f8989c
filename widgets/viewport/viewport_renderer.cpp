#include "widgets/viewport/viewport_renderer.h"

#include <algorithm>

#include "widgets/viewport/viewport_shaders.h"

namespace dojo::widgets {
namespace {

// Clear colour, sun direction (towards the light) and selection look.
constexpr float kBackground[3] = {0.15f, 0.16f, 0.18f};
const Eigen::Vector3f kLightDirection = Eigen::Vector3f(0.45f, -0.35f, 1.0f).normalized();
constexpr float kSelectedHighlight = 0.35f;
const Eigen::Vector3f kSelectionColor(1.0f, 0.82f, 0.25f);
const Eigen::Vector3f kSelectionEdgeColor(1.0f, 0.85f, 0.2f);
// Warning look (overlaps, outside the arena, ...): a red tint and red box edges.
constexpr float kWarningHighlight = 0.45f;
const Eigen::Vector3f kWarningColor(1.0f, 0.2f, 0.15f);
// On-top items (the gizmo) are mostly unlit so their colours read clearly.
constexpr float kOnTopFlat = 0.6f;
// Per-body flag bits.
constexpr unsigned char kSelectedFlag = 1, kWarningFlag = 2;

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
  m_surface.highlightColor = m_surfaceProgram.uniformLocation("uHighlightColor");
  m_surface.flat = m_surfaceProgram.uniformLocation("uFlat");
  m_line.viewProjection = m_lineProgram.uniformLocation("uViewProjection");
  m_line.model = m_lineProgram.uniformLocation("uModel");

  // The shared unit meshes, grid and axes live as long as the context.
  m_box = upload(PrimitiveMeshes::box());
  m_sphere = upload(PrimitiveMeshes::sphere());
  m_cylinder = upload(PrimitiveMeshes::cylinder());
  m_plane = upload(PrimitiveMeshes::plane());
  m_cone = upload(PrimitiveMeshes::cone());
  m_torus = upload(PrimitiveMeshes::torus());
  m_grid = upload(PrimitiveMeshes::grid());
  m_axes = upload(PrimitiveMeshes::axes());
  m_unitBoxEdges = upload(PrimitiveMeshes::boxEdges(Eigen::Vector3f::Constant(-0.5f), Eigen::Vector3f::Constant(0.5f),
                                                    kSelectionEdgeColor));
  m_warningBoxEdges = upload(
      PrimitiveMeshes::boxEdges(Eigen::Vector3f::Constant(-0.5f), Eigen::Vector3f::Constant(0.5f), kWarningColor));
  m_initialized = true;
  return true;
}

void ViewportRenderer::releaseResources() {
  // Destroying the wrappers deletes their GL objects in the current context.
  m_box.reset();
  m_sphere.reset();
  m_cylinder.reset();
  m_plane.reset();
  m_cone.reset();
  m_torus.reset();
  m_grid.reset();
  m_axes.reset();
  m_unitBoxEdges.reset();
  m_warningBoxEdges.reset();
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
    case MeshKind::Box:
      return m_box.get();
    case MeshKind::Sphere:
      return m_sphere.get();
    case MeshKind::Cylinder:
      return m_cylinder.get();
    case MeshKind::Plane:
      return m_plane.get();
    case MeshKind::Cone:
      return m_cone.get();
    case MeshKind::Torus:
      return m_torus.get();
    case MeshKind::Custom:
      return static_cast<std::size_t>(item.body) < m_custom.size() ? m_custom[static_cast<std::size_t>(item.body)].get()
                                                                   : nullptr;
  }
  return nullptr;
}

void ViewportRenderer::render(const SceneDrawList& scene, const OrbitCamera& camera, int selectedBody,
                              int framebufferWidth, int framebufferHeight) {
  ViewportOverlay overlay;
  if (selectedBody >= 0) overlay.selectedBodies.push_back(selectedBody);
  render(scene, camera, overlay, framebufferWidth, framebufferHeight);
}

void ViewportRenderer::drawSurface(const DrawItem& item) {
  GpuMesh* mesh = meshFor(item);
  if (!mesh) return;
  // Warnings outrank the selection tint; the selection still gets its box.
  const unsigned char flags = item.body >= 0 && static_cast<std::size_t>(item.body) < m_bodyFlags.size()
                                  ? m_bodyFlags[static_cast<std::size_t>(item.body)]
                                  : 0;
  const bool warning = flags & kWarningFlag, selected = flags & kSelectedFlag;
  glUniformMatrix4fv(m_surface.model, 1, GL_FALSE, item.model.data());
  glUniformMatrix3fv(m_surface.normalMatrix, 1, GL_FALSE, item.normalMatrix.data());
  glUniform4fv(m_surface.color, 1, item.color.data());
  glUniform1f(m_surface.highlight, warning ? kWarningHighlight : selected ? kSelectedHighlight : 0.0f);
  glUniform3fv(m_surface.highlightColor, 1, (warning ? kWarningColor : kSelectionColor).data());
  drawMesh(*mesh);
}

void ViewportRenderer::drawBoundsBox(const SceneDrawList& scene, int body, GpuMesh& edges) {
  if (body < 0 || body >= scene.bodyCount()) return;
  const Eigen::AlignedBox3f box = scene.localBounds(body);
  // Slightly larger than the body so the edges are not hidden by its faces.
  const Eigen::Vector3f extent = box.sizes().cwiseMax(1e-3f) * 1.04f;
  const Eigen::Affine3f model = scene.bodyTransform(body) * Eigen::Translation3f(box.center()) * Eigen::Scaling(extent);
  drawLines(edges, model.matrix());
}

void ViewportRenderer::render(const SceneDrawList& scene, const OrbitCamera& camera, const ViewportOverlay& overlay,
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

  // Per-body selection and warning flags for this frame.
  m_bodyFlags.assign(static_cast<std::size_t>(scene.bodyCount()), 0);
  for (int b : overlay.selectedBodies)
    if (b >= 0 && b < scene.bodyCount()) m_bodyFlags[static_cast<std::size_t>(b)] |= kSelectedFlag;
  for (int b : overlay.highlightedBodies)
    if (b >= 0 && b < scene.bodyCount()) m_bodyFlags[static_cast<std::size_t>(b)] |= kWarningFlag;

  // Opaque surfaces, pushed back a little so grid lines on a ground plane stay visible.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  m_surfaceProgram.bind();
  const Eigen::Vector3f eye = camera.eye();
  glUniformMatrix4fv(m_surface.viewProjection, 1, GL_FALSE, viewProjection.data());
  glUniform3fv(m_surface.eye, 1, eye.data());
  glUniform3fv(m_surface.lightDirection, 1, kLightDirection.data());
  glUniform1f(m_surface.flat, 0.0f);
  for (const DrawItem& item : scene.items())
    if (item.color.w() >= 1.0f) drawSurface(item);
  m_surfaceProgram.release();
  glDisable(GL_POLYGON_OFFSET_FILL);

  // Grid and axes, then the selected and warned bodies' bounding boxes.
  m_lineProgram.bind();
  glUniformMatrix4fv(m_line.viewProjection, 1, GL_FALSE, viewProjection.data());
  drawLines(*m_grid, Eigen::Matrix4f::Identity());
  drawLines(*m_axes, Eigen::Matrix4f::Identity());
  for (int b : overlay.selectedBodies) drawBoundsBox(scene, b, *m_unitBoxEdges);
  for (int b : overlay.highlightedBodies) drawBoundsBox(scene, b, *m_warningBoxEdges);
  m_lineProgram.release();

  // Translucent surfaces, farthest first, blended over what is drawn without writing depth.
  m_translucent.clear();
  for (const DrawItem& item : scene.items())
    if (item.color.w() < 1.0f) m_translucent.emplace_back((item.model.block<3, 1>(0, 3) - eye).squaredNorm(), &item);
  if (!m_translucent.empty()) {
    std::sort(m_translucent.begin(), m_translucent.end(),
              [](const auto& a, const auto& b) { return a.first > b.first; });
    glEnable(GL_BLEND);
    // Colour blends by alpha; the framebuffer's own alpha stays opaque.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glDepthMask(GL_FALSE);
    // Each item's inside (back faces) before its outside, so a closed shape blends in order.
    glEnable(GL_CULL_FACE);
    m_surfaceProgram.bind();
    for (const auto& entry : m_translucent) {
      glCullFace(GL_FRONT);
      drawSurface(*entry.second);
      glCullFace(GL_BACK);
      drawSurface(*entry.second);
    }
    m_surfaceProgram.release();
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }

  // On-top items: a fresh depth buffer so they hide each other but nothing in the scene hides them.
  if (!overlay.onTop.empty()) {
    glClear(GL_DEPTH_BUFFER_BIT);
    m_surfaceProgram.bind();
    glUniform1f(m_surface.flat, kOnTopFlat);
    m_bodyFlags.clear();
    for (const DrawItem& item : overlay.onTop) drawSurface(item);
    glUniform1f(m_surface.flat, 0.0f);
    m_surfaceProgram.release();
  }
}

}  // namespace dojo::widgets
