// The robot builders of this build, one line each.
#include "core/sim/robot_builder.h"

#include "core/sim/crawler_robot.h"
#include "core/sim/humanoid_upper_body.h"
#include "core/sim/urdf_robot.h"
#include "core/sim/wsg50_gripper.h"

namespace dojo::sim {

const RobotBuilderRegistry& robotBuilderRegistry() {
  static const RobotBuilderRegistry registry = [] {
    RobotBuilderRegistry r;
    registerHumanoidUpperBody(r);
    registerWsg50Gripper(r);
    registerCrawler(r);
    registerUrdfRobot(r);
    return r;
  }();
  return registry;
}

RobotSpec buildRobot(const RobotBuilderEntry& entry, const core::ParamSet& params, const Pose& pose,
                     const std::string& name, const std::filesystem::path& folder) {
  if (entry.buildInFolder) return entry.buildInFolder(params, pose, name, folder);
  return entry.build(params, pose, name);
}

}  // namespace dojo::sim
