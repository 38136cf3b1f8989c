// robodojo urdf FILE [--json]: the URDF model as RoboDojo will build it (like check_urdf).
//
// 1. The file goes through the same loader and builder as a scene file's `builder: urdf` robot,
//    and the robot is built once into an empty world, so every refusal happens here too (exit 2).
// 2. Links: mass, the URDF inertial origin and tensor, the principal frame the multibody moves
//    the link in and its moments, each collision (primitive or mesh hull). Joints: type, parent
//    and child, origin, axis, limits, effort, velocity, damping, and the multibody's offsets.
#include <cmath>
#include <iostream>
#include <sstream>

#include "app/cli/command.h"
#include "core/base/input_error.h"
#include "core/sim/urdf_robot.h"
#include "core/sim/world.h"
#include "core/train/json_text.h"

namespace dojo::app {
namespace {

using core::jsonNumber;
using core::jsonString;

std::string vec(const Eigen::Vector3f& v) {
  return "[" + jsonNumber(v.x()) + ", " + jsonNumber(v.y()) + ", " + jsonNumber(v.z()) + "]";
}
std::string vec(const Eigen::Vector3d& v) { return vec(Eigen::Vector3f(v.cast<float>())); }
std::string quat(const Eigen::Quaternionf& q) {
  return "[" + jsonNumber(q.w()) + ", " + jsonNumber(q.x()) + ", " + jsonNumber(q.y()) + ", " + jsonNumber(q.z()) + "]";
}
// Roll, pitch, yaw (rad) of a rotation, URDF's convention (R = Rz(yaw)·Ry(pitch)·Rx(roll)).
Eigen::Vector3f rpy(const Eigen::Quaternionf& q) {
  const Eigen::Vector3f zyx = q.toRotationMatrix().eulerAngles(2, 1, 0);
  return {zyx.z(), zyx.y(), zyx.x()};
}
// A limit for text: "inf" for a continuous joint.
std::string limitText(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return core::formatNumber(x);
}
std::string pieceText(const sim::UrdfCollision& c) {
  std::ostringstream out;
  out << sim::shapeName(c.shape.kind) << " size " << vec(c.shape.size) << " at " << vec(c.origin.position) << " rpy "
      << vec(rpy(c.origin.orientation));
  if (!c.meshFile.empty())
    out << " mesh " << c.meshFile << " (" << c.meshVertices << " vertices, " << c.hullVertices << " on the hull)";
  return out.str();
}

// The text report.
void printText(const sim::UrdfModel& model, const sim::RobotSpec& spec) {
  double total = 0.0;
  int moving = 0;
  for (const auto& link : model.links) total += link.mass;
  for (const auto& joint : model.joints) moving += joint.type != sim::UrdfJointType::Fixed;
  std::cout << "robot " << model.name << " (" << model.file << "): " << model.links.size() << " links, "
            << model.joints.size() << " joints (" << moving << " moving), total mass " << core::formatNumber(total)
            << " kg, base " << (spec.baseMass > 0.0f ? "floating" : "fixed") << "\n";
  for (const auto& link : model.links) {
    std::cout << "link " << link.name << " (line " << link.line << "): mass " << core::formatNumber(link.mass)
              << " kg\n";
    if (link.mass > 0.0) {
      std::cout << "  inertial origin " << vec(link.inertialOrigin.position) << " rpy "
                << vec(rpy(link.inertialOrigin.orientation)) << ", inertia [ixx iyy izz ixy ixz iyz] ["
                << link.inertia(0, 0) << " " << link.inertia(1, 1) << " " << link.inertia(2, 2) << " "
                << link.inertia(0, 1) << " " << link.inertia(0, 2) << " " << link.inertia(1, 2) << "]\n";
      std::cout << "  principal frame " << vec(link.principalFrame.position) << " quaternion "
                << quat(link.principalFrame.orientation) << ", moments " << vec(link.principalMoments) << " kg m^2\n";
    }
    if (link.collisions.empty()) std::cout << "  no collision\n";
    for (const auto& c : link.collisions) std::cout << "  collision (line " << c.line << "): " << pieceText(c) << "\n";
  }
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const auto& joint = model.joints[j];
    const sim::LinkSpec& built = spec.links[j];
    std::cout << "joint " << joint.name << " (line " << joint.line << "): " << sim::urdfJointTypeName(joint.type) << " "
              << joint.parent << " -> " << joint.child << ", origin " << vec(joint.origin.position) << " rpy "
              << vec(rpy(joint.origin.orientation));
    if (joint.type != sim::UrdfJointType::Fixed)
      std::cout << ", axis " << vec(joint.axis) << ", limits [" << limitText(joint.lower) << ", "
                << limitText(joint.upper) << "], effort " << core::formatNumber(joint.effort) << ", velocity "
                << core::formatNumber(joint.velocity) << " (motor speed " << core::formatNumber(built.maxSpeed)
                << "), damping " << core::formatNumber(joint.damping);
    std::cout << "\n  multibody: parent com -> pivot " << vec(built.parentToJoint) << ", pivot -> com "
              << vec(built.jointToCenter) << ", frame rotation " << quat(built.frameRotation) << ", axis "
              << vec(built.axis) << ", shape " << sim::shapeName(built.shape.kind) << "\n";
  }
  std::cout << std::flush;
}

// The JSON report: one object with links and joints.
void printJson(const sim::UrdfModel& model, const sim::RobotSpec& spec) {
  std::string links, joints;
  for (const auto& link : model.links) {
    std::string collisions;
    for (const auto& c : link.collisions) {
      core::JsonObject o;
      o.string("shape", sim::shapeName(c.shape.kind)).raw("size", vec(c.shape.size)).raw("xyz", vec(c.origin.position));
      o.raw("quaternion", quat(c.origin.orientation)).integer("line", c.line);
      if (!c.meshFile.empty())
        o.string("mesh", c.meshFile).integer("mesh_vertices", c.meshVertices).integer("hull_vertices", c.hullVertices);
      collisions += (collisions.empty() ? "" : ",") + o.str();
    }
    const Eigen::Matrix3d& i = link.inertia;
    core::JsonObject o;
    o.string("name", link.name).integer("line", link.line).number("mass", link.mass);
    o.raw("inertial_xyz", vec(link.inertialOrigin.position))
        .raw("inertial_quaternion", quat(link.inertialOrigin.orientation));
    o.raw("inertia", "[" + jsonNumber(i(0, 0)) + "," + jsonNumber(i(1, 1)) + "," + jsonNumber(i(2, 2)) + "," +
                         jsonNumber(i(0, 1)) + "," + jsonNumber(i(0, 2)) + "," + jsonNumber(i(1, 2)) + "]");
    o.raw("principal_xyz", vec(link.principalFrame.position))
        .raw("principal_quaternion", quat(link.principalFrame.orientation));
    o.raw("principal_moments", vec(link.principalMoments)).raw("collisions", "[" + collisions + "]");
    links += (links.empty() ? "" : ",") + o.str();
  }
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const auto& joint = model.joints[j];
    const sim::LinkSpec& built = spec.links[j];
    core::JsonObject o;
    o.string("name", joint.name).integer("line", joint.line).string("type", sim::urdfJointTypeName(joint.type));
    o.string("parent", joint.parent).string("child", joint.child);
    o.raw("xyz", vec(joint.origin.position))
        .raw("quaternion", quat(joint.origin.orientation))
        .raw("axis", vec(joint.axis));
    o.number("lower", joint.lower).number("upper", joint.upper).number("effort", joint.effort);
    o.number("velocity", joint.velocity).number("damping", joint.damping).number("motor_speed", built.maxSpeed);
    o.raw("multibody_parent_to_pivot", vec(built.parentToJoint))
        .raw("multibody_pivot_to_com", vec(built.jointToCenter));
    o.raw("multibody_frame_rotation", quat(built.frameRotation)).raw("multibody_axis", vec(built.axis));
    joints += (joints.empty() ? "" : ",") + o.str();
  }
  core::JsonObject root;
  root.string("name", model.name).string("file", model.file).boolean("fixed_base", spec.baseMass <= 0.0f);
  root.raw("links", "[" + links + "]").raw("joints", "[" + joints + "]");
  std::cout << root.str() << std::endl;
}

class UrdfCommand final : public Command {
 public:
  CLI::App* declare(CLI::App& parent) override {
    CLI::App* sub = parent.add_subcommand("urdf", "Print a URDF robot as RoboDojo builds it (links, joints, shapes).");
    sub->add_option("file", m_file, "The .urdf file.")->required();
    sub->add_flag("--json", m_json, "Print one JSON object instead of text.");
    return sub;
  }

  int run() override {
    // Load, map and build once, as a scene file's `builder: urdf` robot would be.
    const sim::UrdfModel model = sim::loadUrdfModel(m_file);
    const sim::RobotSpec spec = sim::urdfRobotSpec(model, {}, {}, model.name);
    try {
      sim::World world;
      world.addRobot(spec);
    } catch (const std::invalid_argument& e) {
      throw core::InputError({.file = m_file, .key = "robot"}, e.what());
    }
    if (m_json)
      printJson(model, spec);
    else
      printText(model, spec);
    return kExitOk;
  }

 private:
  std::string m_file;
  bool m_json = false;
};

}  // namespace

std::unique_ptr<Command> makeUrdfCommand() { return std::make_unique<UrdfCommand>(); }

}  // namespace dojo::app
