// Every scene of this build, one line each. This is the only list of scenes.
#include "scenes/all_scenes.h"

#include "scenes/bimanual_reach/bimanual_reach_env.h"
#include "scenes/cartpole/cartpole_env.h"
#include "scenes/crawler/crawler_env.h"
#include "scenes/gripper_grasp/gripper_grasp_env.h"
#include "scenes/lunar_lander/lunar_lander_env.h"
#include "scenes/maze/maze_env.h"
#include "scenes/pendulum/pendulum_env.h"
#include "scenes/pong/pong_env.h"
#include "scenes/urdf_reach/urdf_reach_env.h"

namespace dojo::scenes {

void registerAll(core::SceneRegistry& registry) {
  registerCartPole(registry);
  registerBimanualReach(registry);
  registerMaze(registry);
  registerPendulum(registry);
  registerPong(registry);
  registerLunarLander(registry);
  registerGripperGrasp(registry);
  registerCrawler(registry);
  registerUrdfReach(registry);
}

}  // namespace dojo::scenes
