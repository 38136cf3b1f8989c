#pragma once
// Mesh files for URDF collisions (STL, OBJ, DAE and the other formats assimp reads): the vertices,
// which the loader turns into a convex hull.

#include <filesystem>

#include <Eigen/Core>

namespace dojo::sim {

/// Every distinct vertex of every mesh in the file, scaled per axis, in the file's frame (m; a DAE's unit
/// and up axis applied by assimp). Throws std::runtime_error with assimp's reason when the file
/// cannot be read or holds no vertex.
Eigen::Matrix3Xf loadMeshVertices(const std::filesystem::path& path, const Eigen::Vector3f& scale);

}  // namespace dojo::sim
