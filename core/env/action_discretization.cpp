// The pads of the gripper seed (spec §1.2): index i of P on [low, high] is low + i/(P − 1)·(high − low).
//  1. branches: one index per dimension, MultiDiscrete(P, …, P) (BDQ, Tavakoli et al. 2018).
//  2. one_at_a_time: Discrete(n·P); choice k sets dimension k / P to index k % P and keeps the others
//     at the centre (low + high)/2, so P = 2 on [−1, 1]³ gives the seed's six moves ±x, ±y, ±yaw.
//  3. product: Discrete(Pⁿ), choice k read as n base-P digits, dimension 0 the least significant.
#include "core/env/action_discretization.h"

#include <cmath>

#include "core/base/input_error.h"

namespace dojo::core {
namespace {
constexpr const char* kKey = "trainer.discretize_pads";
constexpr long long kMaxProductChoices = 1LL << 24;
}  // namespace

ActionDiscretizer::ActionDiscretizer(const Space& box, const ActionDiscretization& options)
    : m_box(box), m_options(options) {
  // Only a bounded Box can be cut into pads.
  if (options.pads < 2 || options.pads > 33)
    throw InputError({.key = kKey}, "must be 0 (off) or 2 to 33, got " + std::to_string(options.pads));
  if (box.kind != Space::Kind::Box)
    throw InputError({.key = kKey}, "needs a Box action space, the scene has " + box.describe());
  if (!box.low.allFinite() || !box.high.allFinite())
    throw InputError({.key = kKey}, "needs finite action bounds, the scene has " + box.describe());
  const int n = box.flatSize();
  const int pads = options.pads;
  switch (options.mode) {
    case DiscretizeMode::Branches:
      m_space = Space::multiDiscrete(std::vector<int>(static_cast<std::size_t>(n), pads));
      break;
    case DiscretizeMode::OneAtATime:
      m_space = Space::discrete(n * pads);
      break;
    case DiscretizeMode::Product: {
      long long choices = 1;
      for (int d = 0; d < n; ++d) {
        choices *= pads;
        if (choices > kMaxProductChoices)
          throw InputError({.key = kKey}, "product of " + std::to_string(pads) + " pads over " + std::to_string(n) +
                                              " dimensions exceeds 2^24 choices; use branches or one_at_a_time");
      }
      m_space = Space::discrete(static_cast<int>(choices));
      break;
    }
  }
}

float ActionDiscretizer::value(int dimension, int index) const {
  const float low = m_box.low[dimension], high = m_box.high[dimension];
  // The ends are exact: index 0 is low and index P − 1 is high.
  if (index == m_options.pads - 1) return high;
  return low + static_cast<float>(index) / static_cast<float>(m_options.pads - 1) * (high - low);
}

int ActionDiscretizer::index(float value, int count) const {
  if (!(value == std::floor(value) && value >= 0.0f && value < static_cast<float>(count)))
    throw InputError({.key = "action"}, "discrete action " + std::to_string(value) + " is not an index below " +
                                            std::to_string(count) + " of " + m_space.describe());
  return static_cast<int>(value);
}

void ActionDiscretizer::toBox(const Eigen::Ref<const Eigen::VectorXf>& discrete,
                              Eigen::Ref<Eigen::VectorXf> action) const {
  const int n = m_box.flatSize();
  const int pads = m_options.pads;
  switch (m_options.mode) {
    case DiscretizeMode::Branches:
      for (int d = 0; d < n; ++d) action[d] = value(d, index(discrete[d], pads));
      break;
    case DiscretizeMode::OneAtATime: {
      const int k = index(discrete[0], n * pads);
      for (int d = 0; d < n; ++d) action[d] = 0.5f * (m_box.low[d] + m_box.high[d]);
      action[k / pads] = value(k / pads, k % pads);
      break;
    }
    case DiscretizeMode::Product: {
      int k = index(discrete[0], m_space.nvec[0]);
      for (int d = 0; d < n; ++d, k /= pads) action[d] = value(d, k % pads);
      break;
    }
  }
}

Space discretizedSpace(const Space& action, const ActionDiscretization& options) {
  if (!options.active()) return action;
  return ActionDiscretizer(action, options).space();
}

}  // namespace dojo::core
