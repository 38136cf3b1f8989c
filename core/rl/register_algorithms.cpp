// Every algorithm of this build, one line each. This is the only list of algorithms.
#include "core/rl/common/algorithm.h"
#include "core/rl/dqn/dqn_algorithm.h"
#include "core/rl/ppo/ppo_algorithm.h"
#include "core/rl/sac/sac_algorithm.h"

namespace dojo::rl {

const AlgorithmRegistry& algorithmRegistry() {
  static const AlgorithmRegistry registry = [] {
    AlgorithmRegistry r;
    registerPpo(r);
    registerSac(r);
    registerDqn(r);
    return r;
  }();
  return registry;
}

}  // namespace dojo::rl
