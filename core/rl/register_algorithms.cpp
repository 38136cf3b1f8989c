// Every algorithm of this build, one line each. This is the only list of algorithms.
#include "core/rl/common/algorithm.h"

namespace dojo::rl {

const AlgorithmRegistry& algorithmRegistry() {
  static const AlgorithmRegistry registry = [] {
    AlgorithmRegistry r;
    return r;
  }();
  return registry;
}

}  // namespace dojo::rl
