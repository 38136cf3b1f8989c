#pragma once
// The robot-builder registry: scene files name a builder id, give its parameters and a pose.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/base/registry.h"
#include "core/params/param_set.h"
#include "core/sim/multibody_robot.h"

namespace dojo::sim {

/// One registered robot builder.
struct RobotBuilderEntry {
  /// Stable snake_case id, as in a scene file's `builder:` key.
  std::string id;
  /// Human name.
  std::string displayName;
  /// One sentence: what robot it builds.
  std::string description;
  /// The builder's parameters.
  std::function<std::vector<core::ParamSpec>()> paramSpecs;
  /// Builds the robot's spec from validated parameters, placed at `pose`, named `name`.
  /// Throws InputError (key = the parameter) for values that are individually valid but inconsistent.
  std::function<RobotSpec(const core::ParamSet& params, const Pose& pose, const std::string& name)> build;
  /// Optional, for builders that read files (`urdf`): build() with relative paths resolved against
  /// `folder` (the scene file's); used instead of build() when set.
  std::function<RobotSpec(const core::ParamSet& params, const Pose& pose, const std::string& name,
                          const std::filesystem::path& folder)>
      buildInFolder;
};

/// Builds with `entry`'s buildInFolder when it has one (paths relative to `folder`), else build().
RobotSpec buildRobot(const RobotBuilderEntry& entry, const core::ParamSet& params, const Pose& pose,
                     const std::string& name, const std::filesystem::path& folder);

using RobotBuilderRegistry = core::Registry<RobotBuilderEntry>;

/// Every robot builder of this build (filled on first use).
const RobotBuilderRegistry& robotBuilderRegistry();

}  // namespace dojo::sim
