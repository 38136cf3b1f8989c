// libFuzzer target: a URDF file, read, mapped and built as `robodojo urdf FILE` does
// (sim::loadUrdfModel, sim::urdfRobotSpec, World::addRobot). Meshes resolve against a link to
// resources/robots/meshes, as for the shipped robots.
#include <stdexcept>

#include "core/base/resource_dir.h"
#include "core/sim/urdf_model.h"
#include "core/sim/urdf_robot.h"
#include "core/sim/world.h"
#include "tests/fuzz/fuzz_support/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dojo;
  fuzz::linkIntoScratch("meshes", core::resourceDir() / "robots" / "meshes");
  const auto file = fuzz::writeScratchFile("robot.urdf", fuzz::inputBytes(data, size));
  fuzz::expectInputErrorOnly([&] {
    const sim::UrdfModel model = sim::loadUrdfModel(file);
    const sim::RobotSpec spec = sim::urdfRobotSpec(model, {}, {}, model.name);
    // The command turns the builder's invalid_argument into an InputError naming the robot.
    try {
      sim::World world;
      world.addRobot(spec);
    } catch (const std::invalid_argument& e) {
      throw core::InputError({.file = file.string(), .key = "robot"}, e.what());
    }
  });
  fuzz::requireNothingWritten({"meshes", "robot.urdf"});
  return 0;
}
