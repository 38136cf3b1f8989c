// solver_iterations: the scene-file key reaches Bullet's solver, the default (50) is what the
// existing scenes have always used, and bad values are refused with line and key.
#include <gtest/gtest.h>

#include "core/sim/scene_file.h"

namespace dojo::sim {
namespace {

// A stack of six 1 kg boxes resting on a plane for 1 s; returns how far the top box sank below
// where it would rest without any penetration.
float stackSink(int iterations) {
  std::string text = "solver_iterations: " + std::to_string(iterations) +
                     "\nbodies:\n  - {name: floor, shape: plane, size: [1, 1], static: true}\n";
  for (int k = 0; k < 6; ++k)
    text += "  - {name: b" + std::to_string(k) + ", shape: box, size: [0.1, 0.1, 0.1], mass: 1, position: [0, 0, " +
            std::to_string(0.05 + 0.1 * k) + "]}\n";
  const SceneDescription scene = parseSceneText(text, "stack.yaml");
  World world(scene.world);
  buildWorld(scene, world);
  for (int i = 0; i < 240; ++i) world.step();
  return 0.55f - world.bodyPose(world.findBody("b5")).position.z();
}

TEST(SolverIterations, TheSceneKeyReachesTheSolver) {
  EXPECT_EQ(parseSceneText("bodies: []\n", "a.yaml").world.solverIterations, 50);
  EXPECT_EQ(WorldSettings{}.solverIterations, 50);
  EXPECT_EQ(parseSceneText("solver_iterations: 150\n", "a.yaml").world.solverIterations, 150);
  // More iterations resolve the stack's contacts better: the top box sinks less.
  const float few = stackSink(2), many = stackSink(150);
  EXPECT_GT(few, many);
  EXPECT_LT(many, 0.002f);
}

TEST(SolverIterations, BadValuesAreRefusedWithLineAndKey) {
  for (const char* value : {"0", "1001", "2.5", "many"}) {
    try {
      parseSceneText(std::string("gravity: [0, 0, -9.81]\nsolver_iterations: ") + value + "\n", "bad.yaml");
      ADD_FAILURE() << value;
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.where().line, 2) << value;
      EXPECT_EQ(e.where().key, "solver_iterations") << value;
    }
  }
}

}  // namespace
}  // namespace dojo::sim
