// URDF files → UrdfModel.
//
// 1. The text is pre-scanned with tinyxml2 (urdf_xml_scan.h) for the element lines and the tree
//    checks, then parsed by liburdfdom (urdf::parseURDF); its console messages are captured, so a
//    refusal becomes one InputError with liburdfdom's reason instead of lines on stderr.
// 2. Links are listed depth first from the root, children in the file order of their joints, so
//    the link order (and the multibody built from it) does not depend on names.
// 3. Inertia: a diagonal tensor keeps the URDF inertial frame; any other is diagonalised
//    (Eigen's self-adjoint solver, axes made right-handed) and the frame turned onto its
//    eigenvectors. Moments must be positive; a link without mass may only be the root.
// 4. Geometry: box, sphere and cylinder (z axis) map onto our primitives; a mesh is read by assimp
//    and replaced by the convex hull of its vertices (at most kMaxHullVertices hull points).
// 5. Paths: relative mesh names resolve against the URDF's folder, `file://` is stripped and
//    `package://pkg/rest` looks for a folder `pkg` in the URDF's folder and each folder above it.
#include "core/sim/urdf_model.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/base/input_error.h"
#include "core/sim/convex_hull.h"
#include "core/sim/urdf_mesh.h"
#include "core/sim/urdf_xml_scan.h"

namespace dojo::sim {

using core::InputError;

namespace {

// The most hull points a mesh collision may have (the scene files' convex-mesh limit).
constexpr Eigen::Index kMaxHullVertices = 1000;

// Keeps liburdfdom's last error message instead of printing it.
class CapturingOutput final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) m_last = text;
  }
  const std::string& last() const { return m_last; }

 private:
  std::string m_last;
};

// Installs a CapturingOutput for the lifetime of the object.
class ScopedCapture {
 public:
  ScopedCapture() { console_bridge::useOutputHandler(&m_output); }
  ~ScopedCapture() { console_bridge::restorePreviousOutputHandler(); }
  ScopedCapture(const ScopedCapture&) = delete;
  ScopedCapture& operator=(const ScopedCapture&) = delete;
  const std::string& last() const { return m_output.last(); }

 private:
  CapturingOutput m_output;
};

Pose toPose(const urdf::Pose& p) {
  Pose pose;
  pose.position = Eigen::Vector3f(static_cast<float>(p.position.x), static_cast<float>(p.position.y),
                                  static_cast<float>(p.position.z));
  pose.orientation = Eigen::Quaternionf(static_cast<float>(p.rotation.w), static_cast<float>(p.rotation.x),
                                        static_cast<float>(p.rotation.y), static_cast<float>(p.rotation.z))
                         .normalized();
  return pose;
}

// The principal frame and moments of an inertia tensor given in `origin`'s axes.
void principalAxes(const Eigen::Matrix3d& inertia, const Pose& origin, UrdfLink& link) {
  const bool diagonal = inertia(0, 1) == 0.0 && inertia(0, 2) == 0.0 && inertia(1, 2) == 0.0;
  link.principalFrame = origin;
  if (diagonal) {
    link.principalMoments = inertia.diagonal();
    return;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  Eigen::Matrix3d axes = solver.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  link.principalMoments = solver.eigenvalues();
  link.principalFrame.orientation =
      (origin.orientation * Eigen::Quaternionf(axes.cast<float>()).normalized()).normalized();
}

// The file a mesh name points at.
std::filesystem::path resolveMesh(const std::string& name, const std::filesystem::path& urdfFolder) {
  const std::string package = "package://";
  const std::string fileScheme = "file://";
  if (name.rfind(fileScheme, 0) == 0) return name.substr(fileScheme.size());
  if (name.rfind(package, 0) == 0) {
    const std::string rest = name.substr(package.size());
    const std::string pkg = rest.substr(0, rest.find('/'));
    const std::string inside = rest.find('/') == std::string::npos ? "" : rest.substr(rest.find('/') + 1);
    for (std::filesystem::path dir = std::filesystem::absolute(urdfFolder); !dir.empty(); dir = dir.parent_path()) {
      if (dir.filename() == pkg) return dir / inside;
      if (std::filesystem::is_directory(dir / pkg)) return dir / pkg / inside;
      if (dir == dir.parent_path()) break;
    }
    return urdfFolder / pkg / inside;
  }
  const std::filesystem::path p(name);
  return p.is_absolute() ? p : urdfFolder / p;
}

// One <collision> as a shape in the link frame.
UrdfCollision collisionOf(const urdf::Collision& c, const std::string& key, int line, int meshLine,
                          const std::string& file, const std::filesystem::path& folder) {
  UrdfCollision out;
  out.origin = toPose(c.origin);
  out.line = line;
  if (!c.geometry) throw InputError({.file = file, .line = line, .key = key + ".geometry"}, "missing geometry");
  switch (c.geometry->type) {
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(*c.geometry);
      out.shape.kind = ShapeKind::Sphere;
      out.shape.size = Eigen::Vector3f(static_cast<float>(s.radius), 0.0f, 0.0f);
      break;
    }
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      out.shape.kind = ShapeKind::Box;
      out.shape.size =
          Eigen::Vector3f(static_cast<float>(b.dim.x), static_cast<float>(b.dim.y), static_cast<float>(b.dim.z));
      // liburdfdom takes any three numbers; a box needs three positive finite sides.
      if (!out.shape.size.allFinite() || (out.shape.size.array() <= 0.0f).any())
        throw InputError({.file = file, .line = line, .key = key + ".box"}, "the box's sides must be positive");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& y = static_cast<const urdf::Cylinder&>(*c.geometry);
      out.shape.kind = ShapeKind::Cylinder;
      out.shape.size = Eigen::Vector3f(static_cast<float>(y.radius), static_cast<float>(y.length), 0.0f);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
      const std::string meshKey = key + ".mesh";
      const int at = meshLine > 0 ? meshLine : line;
      const std::filesystem::path path = resolveMesh(m.filename, folder);
      out.meshFile = path.string();
      if (!std::filesystem::is_regular_file(path))
        throw InputError({.file = file, .line = at, .key = meshKey},
                         "mesh file '" + m.filename + "' not found (looked for " + path.string() + ")");
      const Eigen::Vector3f scale(static_cast<float>(m.scale.x), static_cast<float>(m.scale.y),
                                  static_cast<float>(m.scale.z));
      Eigen::Matrix3Xf vertices;
      try {
        vertices = loadMeshVertices(path, scale);
      } catch (const std::exception& e) {
        throw InputError({.file = file, .line = at, .key = meshKey},
                         "cannot read mesh '" + m.filename + "': " + e.what());
      }
      const HullMesh hull = convexHullMesh(vertices);
      if (hull.vertices.cols() < 4)
        throw InputError({.file = file, .line = at, .key = meshKey},
                         "mesh '" + m.filename + "' is flat: its hull has no volume");
      if (hull.vertices.cols() > kMaxHullVertices)
        throw InputError({.file = file, .line = at, .key = meshKey},
                         "mesh '" + m.filename + "' has " + std::to_string(hull.vertices.cols()) +
                             " hull points; at most " + std::to_string(kMaxHullVertices) + " (simplify it)");
      out.meshVertices = static_cast<int>(vertices.cols());
      out.hullVertices = static_cast<int>(hull.vertices.cols());
      out.shape.kind = ShapeKind::ConvexMesh;
      out.shape.vertices = hull.vertices;
      out.shape.size = hull.vertices.rowwise().maxCoeff() - hull.vertices.rowwise().minCoeff();
      break;
    }
  }
  if (!out.shape.size.allFinite() || (out.shape.kind != ShapeKind::ConvexMesh && !(out.shape.size.x() > 0.0f)))
    throw InputError({.file = file, .line = line, .key = key + ".geometry"}, "sizes must be positive and finite");
  return out;
}

// One <link> with its inertia and collisions.
UrdfLink linkOf(const urdf::Link& l, const UrdfLinkLines& lines, bool root, const std::string& file,
                const std::filesystem::path& folder) {
  UrdfLink link;
  link.name = l.name;
  link.line = lines.link;
  const std::string key = "link[" + l.name + "]";
  const int massLine = lines.mass > 0 ? lines.mass : lines.inertial > 0 ? lines.inertial : lines.link;
  if (l.inertial) {
    const urdf::Inertial& in = *l.inertial;
    link.mass = in.mass;
    link.inertialOrigin = toPose(in.origin);
    link.inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  }
  if (!std::isfinite(link.mass) || link.mass < 0.0)
    throw InputError({.file = file, .line = massLine, .key = key + ".inertial.mass"}, "mass must be finite and ≥ 0");
  if (!root && link.mass <= 0.0)
    throw InputError({.file = file, .line = massLine, .key = key + ".inertial.mass"},
                     "a link on a joint needs a mass > 0 (give it an <inertial>)");
  if (link.mass > 0.0) {
    principalAxes(link.inertia, link.inertialOrigin, link);
    if (!link.inertia.allFinite() || !(link.principalMoments.array() > 0.0).all())
      throw InputError(
          {.file = file, .line = lines.inertial > 0 ? lines.inertial : lines.link, .key = key + ".inertial.inertia"},
          "the inertia tensor must be positive definite");
  }
  for (std::size_t i = 0; i < l.collision_array.size(); ++i) {
    const int line = i < lines.collisions.size() ? lines.collisions[i] : lines.link;
    const int meshLine = i < lines.meshes.size() ? lines.meshes[i] : 0;
    link.collisions.push_back(collisionOf(*l.collision_array[i], key + ".collision[" + std::to_string(i) + "]", line,
                                          meshLine, file, folder));
  }
  return link;
}

// One <joint>, checked.
UrdfJoint jointOf(const urdf::Joint& j, const UrdfJointLines& lines, const std::string& file) {
  UrdfJoint joint;
  joint.name = j.name;
  joint.line = lines.joint;
  joint.parent = j.parent_link_name;
  joint.child = j.child_link_name;
  joint.origin = toPose(j.parent_to_joint_origin_transform);
  const std::string key = "joint[" + j.name + "]";
  joint.type = j.type == urdf::Joint::REVOLUTE     ? UrdfJointType::Revolute
               : j.type == urdf::Joint::CONTINUOUS ? UrdfJointType::Continuous
               : j.type == urdf::Joint::PRISMATIC  ? UrdfJointType::Prismatic
                                                   : UrdfJointType::Fixed;
  if (joint.type == UrdfJointType::Fixed) return joint;
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  if (!axis.allFinite() || axis.norm() < 1e-9)
    throw InputError({.file = file, .line = lines.axis, .key = key + ".axis"}, "the axis must not be zero");
  joint.axis = axis.normalized();
  if (j.limits) {
    joint.lower = j.limits->lower;
    joint.upper = j.limits->upper;
    joint.effort = j.limits->effort;
    joint.velocity = j.limits->velocity;
  }
  if (j.dynamics) joint.damping = j.dynamics->damping;
  if (joint.type == UrdfJointType::Continuous) {
    joint.lower = -std::numeric_limits<double>::infinity();
    joint.upper = std::numeric_limits<double>::infinity();
  } else if (!(joint.lower <= joint.upper)) {
    throw InputError({.file = file, .line = lines.limit, .key = key + ".limit"}, "lower must not exceed upper");
  }
  if (!std::isfinite(joint.effort) || joint.effort < 0.0 || !std::isfinite(joint.velocity) || joint.velocity < 0.0)
    throw InputError({.file = file, .line = lines.limit, .key = key + ".limit"}, "effort and velocity must be ≥ 0");
  if (!std::isfinite(joint.damping) || joint.damping < 0.0)
    throw InputError({.file = file, .line = lines.joint, .key = key + ".dynamics"}, "damping must be ≥ 0");
  return joint;
}

}  // namespace

const char* urdfJointTypeName(UrdfJointType type) {
  switch (type) {
    case UrdfJointType::Revolute:
      return "revolute";
    case UrdfJointType::Continuous:
      return "continuous";
    case UrdfJointType::Prismatic:
      return "prismatic";
    case UrdfJointType::Fixed:
      return "fixed";
  }
  return "?";
}

int UrdfModel::findLink(const std::string& linkName) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == linkName) return static_cast<int>(i);
  return -1;
}

UrdfModel loadUrdfModel(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({.file = file, .key = "file"}, "cannot read the URDF file");
  std::ostringstream text;
  text << in.rdbuf();

  // Lines and the tree first, then liburdfdom with its messages captured.
  const UrdfXmlScan scan = scanUrdfXml(text.str(), file);
  urdf::ModelInterfaceSharedPtr parsed;
  {
    ScopedCapture capture;
    try {
      parsed = urdf::parseURDF(text.str());
    } catch (const std::exception& e) {
      throw InputError({.file = file, .line = scan.robotLine, .key = "robot"}, std::string("liburdfdom: ") + e.what());
    }
    if (!parsed)
      throw InputError(
          {.file = file, .line = scan.robotLine, .key = "robot"},
          "liburdfdom refused the model: " + (capture.last().empty() ? "no reason given" : capture.last()));
  }

  // Depth first from the root, children in the file order of their joints.
  UrdfModel model;
  model.file = file;
  model.name = parsed->getName();
  const std::filesystem::path folder = path.parent_path();
  std::vector<std::pair<std::string, const urdf::Joint*>> stack{{scan.root, nullptr}};
  while (!stack.empty()) {
    const auto [name, joint] = stack.back();
    stack.pop_back();
    const urdf::LinkConstSharedPtr link = parsed->getLink(name);
    if (joint) model.joints.push_back(jointOf(*joint, scan.joints.at(joint->name), file));
    model.links.push_back(linkOf(*link, scan.links.at(name), joint == nullptr, file, folder));
    std::vector<const urdf::Joint*> children;
    for (const auto& child : link->child_joints) children.push_back(child.get());
    std::sort(children.begin(), children.end(), [&](const urdf::Joint* a, const urdf::Joint* b) {
      return scan.joints.at(a->name).joint > scan.joints.at(b->name).joint;  // reversed: the stack pops the first
    });
    for (const urdf::Joint* child : children) stack.emplace_back(child->child_link_name, child);
  }
  return model;
}

}  // namespace dojo::sim
