// Mesh vertices through assimp.
//
// 1. assimp reads the file with duplicate vertices joined; its node hierarchy is walked so each
//    mesh's vertices get their node's transform (DAE files place meshes by nodes).
// 2. Only vertex positions matter: the collision shape is their convex hull. Exact duplicates are
//    dropped (assimp keeps an STL's per-facet corners apart).
#include "core/sim/urdf_mesh.h"

#include <array>
#include <set>
#include <stdexcept>
#include <vector>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

namespace dojo::sim {

namespace {

// Appends the vertices of `node` and its children, moved by the accumulated node transforms.
void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, std::vector<Eigen::Vector3f>& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.emplace_back(p.x, p.y, p.z);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], transform, out);
}

}  // namespace

Eigen::Matrix3Xf loadMeshVertices(const std::filesystem::path& path, const Eigen::Vector3f& scale) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode) throw std::runtime_error(importer.GetErrorString());
  std::vector<Eigen::Vector3f> points;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), points);
  if (points.empty()) throw std::runtime_error("the mesh has no vertices");
  // Exact duplicates (STL repeats every corner per facet) once each, in first-seen order.
  std::set<std::array<float, 3>> seen;
  std::vector<Eigen::Vector3f> unique;
  for (const Eigen::Vector3f& p : points)
    if (seen.insert({p.x(), p.y(), p.z()}).second) unique.push_back(p);
  Eigen::Matrix3Xf out(3, static_cast<Eigen::Index>(unique.size()));
  for (std::size_t i = 0; i < unique.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = unique[i].cwiseProduct(scale);
  return out;
}

}  // namespace dojo::sim
