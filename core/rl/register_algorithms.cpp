// Every algorithm of this build, one line each. This is the only list of algorithms.
#include "core/rl/register_algorithms.h"

#include "core/rl/a2c/a2c_algorithm.h"
#include "core/rl/ase/ase_algorithm.h"
#include "core/rl/bdq/bdq_algorithm.h"
#include "core/rl/cacla/cacla_algorithm.h"
#include "core/rl/common/algorithm.h"
#include "core/rl/dqn/dqn_algorithm.h"
#include "core/rl/ppo/ppo_algorithm.h"
#include "core/rl/random/random_algorithm.h"
#include "core/rl/reinforce/reinforce_algorithm.h"
#include "core/rl/sac/sac_algorithm.h"

namespace dojo::rl {

void registerAll(AlgorithmRegistry& registry) {
  registerPpo(registry);
  registerSac(registry);
  registerDqn(registry);
  registerReinforce(registry);
  registerA2c(registry);
  registerAse(registry);
  registerRandom(registry);
  registerCacla(registry);
  registerBdq(registry);
}

}  // namespace dojo::rl
