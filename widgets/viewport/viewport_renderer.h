#pragma once
// ViewportRenderer: the OpenGL side of the viewport (buffers, shaders, draw calls), no Qt widgets.

#include <memory>
#include <utility>
#include <vector>

#include <QOpenGLBuffer>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QString>

#include "widgets/viewport/orbit_camera.h"
#include "widgets/viewport/primitive_meshes.h"
#include "widgets/viewport/scene_draw_list.h"

namespace dojo::widgets {

/// What is drawn over the plain scene: selection, warnings and the edit gizmo.
struct ViewportOverlay {
  /// Bodies drawn tinted with a yellow bounding box (selection).
  std::vector<int> selectedBodies;
  /// Bodies drawn with a red warning tint and a red bounding box.
  std::vector<int> highlightedBodies;
  /// Items drawn last, over everything, nearly unlit (the edit gizmo); body indices are ignored.
  std::vector<DrawItem> onTop;
};

/// Draws a SceneDrawList with a ground grid and axes through an OpenGL 3.3 core context.
/// Every call needs the context current; one renderer belongs to one context.
class ViewportRenderer : protected QOpenGLExtraFunctions {
 public:
  /// Creates a renderer holding no GL objects yet.
  ViewportRenderer();
  /// Frees the wrappers; call releaseResources() first while the context is current.
  ~ViewportRenderer();
  ViewportRenderer(const ViewportRenderer&) = delete;
  ViewportRenderer& operator=(const ViewportRenderer&) = delete;

  /// Compiles the shaders and uploads the shared meshes; returns false with the log in `error`.
  bool initialize(QString* error);
  /// True after a successful initialize() and before releaseResources().
  bool isInitialized() const { return m_initialized; }
  /// Frees every GL object (call before the context goes away).
  void releaseResources();
  /// Uploads the meshes of the scene's Mesh bodies (call after the description changes).
  void uploadCustomMeshes(const SceneDrawList& scene);
  /// Clears the framebuffer and draws grid, axes, bodies and the selection (−1: none), at the
  /// given framebuffer size in device pixels.
  void render(const SceneDrawList& scene, const OrbitCamera& camera, int selectedBody, int framebufferWidth,
              int framebufferHeight);
  /// Clears and draws the scene with an overlay: opaque bodies, grid and axes, selection and warning
  /// boxes, then bodies with alpha < 1 blended back to front, then the overlay's on-top items.
  void render(const SceneDrawList& scene, const OrbitCamera& camera, const ViewportOverlay& overlay,
              int framebufferWidth, int framebufferHeight);

 private:
  /// One vertex array with its buffers; triangles (position, normal) or lines (position, colour).
  struct GpuMesh {
    QOpenGLVertexArrayObject vao;
    QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
    int count = 0;
    bool lines = false;
  };

  std::unique_ptr<GpuMesh> upload(const TriangleMesh& mesh);
  std::unique_ptr<GpuMesh> upload(const LineSet& lines);
  void drawMesh(GpuMesh& mesh);
  void drawLines(GpuMesh& mesh, const Eigen::Matrix4f& model);
  GpuMesh* meshFor(const DrawItem& item);
  void drawSurface(const DrawItem& item);
  void drawBoundsBox(const SceneDrawList& scene, int body, GpuMesh& edges);

  /// Uniform locations, looked up once after linking.
  struct SurfaceUniforms {
    int viewProjection = -1, model = -1, normalMatrix = -1, color = -1, eye = -1, lightDirection = -1, highlight = -1,
        highlightColor = -1, flat = -1;
  };
  struct LineUniforms {
    int viewProjection = -1, model = -1;
  };

  bool m_initialized = false;
  QOpenGLShaderProgram m_surfaceProgram;
  QOpenGLShaderProgram m_lineProgram;
  SurfaceUniforms m_surface;
  LineUniforms m_line;
  std::unique_ptr<GpuMesh> m_box, m_sphere, m_cylinder, m_plane, m_cone, m_torus;
  std::unique_ptr<GpuMesh> m_grid, m_axes, m_unitBoxEdges, m_warningBoxEdges;
  /// Per-body flags for the current frame (bit 0 selected, bit 1 warning) and the translucent items'
  /// order, kept between frames to avoid reallocating.
  std::vector<unsigned char> m_bodyFlags;
  std::vector<std::pair<float, const DrawItem*>> m_translucent;
  /// One entry per body; null unless the body is a Mesh with triangles.
  std::vector<std::unique_ptr<GpuMesh>> m_custom;
};

}  // namespace dojo::widgets
