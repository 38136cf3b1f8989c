// The camera's triangle source.
//
// 1. Each drawable is tessellated once (cameraMeshOf) and appended to one vertex and one triangle
//    array, its triangle indices offset to the shared vertex array.
// 2. Poses are copied in place every frame: World::poses() resizes only when the count changes,
//    which it never does for a built world.
#include "core/sim/camera_geometry.h"

#include <algorithm>
#include <stdexcept>

#include "core/sim/camera_mesh.h"
#include "core/sim/world.h"

namespace dojo::sim {

CameraGeometry::CameraGeometry(const std::vector<core::BodyVisual>& visuals) {
  // Tessellate every drawable, then pack them into the shared arrays.
  std::vector<CameraMesh> meshes;
  int vertexCount = 0;
  int triangleCount = 0;
  for (const core::BodyVisual& visual : visuals) {
    meshes.push_back(cameraMeshOf(visual));
    Part part{.name = visual.name,
              .firstVertex = vertexCount,
              .numVertices = static_cast<int>(meshes.back().vertices.cols()),
              .firstTriangle = triangleCount,
              .numTriangles = static_cast<int>(meshes.back().triangles.cols()),
              .color = visual.color.head<3>()};
    vertexCount += part.numVertices;
    triangleCount += part.numTriangles;
    m_parts.push_back(std::move(part));
  }
  m_vertices.resize(3, vertexCount);
  m_triangles.resize(3, triangleCount);
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const Part& part = m_parts[i];
    m_vertices.middleCols(part.firstVertex, part.numVertices) = meshes[i].vertices;
    m_triangles.middleCols(part.firstTriangle, part.numTriangles) = meshes[i].triangles.array() + part.firstVertex;
  }
  m_poses.assign(m_parts.size(), Pose{});
}

CameraGeometry::CameraGeometry(const World& world) : CameraGeometry(world.visuals()) { update(world); }

int CameraGeometry::findPart(const std::string& name) const {
  for (std::size_t i = 0; i < m_parts.size(); ++i)
    if (m_parts[i].name == name) return static_cast<int>(i);
  return -1;
}

void CameraGeometry::setPoses(const std::vector<Pose>& poses) {
  if (poses.size() != m_parts.size())
    throw std::invalid_argument("camera geometry: " + std::to_string(poses.size()) + " poses for " +
                                std::to_string(m_parts.size()) + " parts");
  std::copy(poses.begin(), poses.end(), m_poses.begin());
}

void CameraGeometry::update(const World& world) {
  world.poses(m_poses);
  if (m_poses.size() != m_parts.size())
    throw std::invalid_argument("camera geometry: the world has " + std::to_string(m_poses.size()) +
                                " drawables, the geometry was built for " + std::to_string(m_parts.size()));
}

}  // namespace dojo::sim
