#pragma once
// The action discretization of a run: a Box action space seen as a few evenly spaced values per
// dimension (the gripper seed's "pads"), declared once as ParamSpecs in the trainer section.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/env/space.h"
#include "core/params/param_binding.h"

namespace dojo::core {

/// How the discrete choices cover the Box.
enum class DiscretizeMode {
  Branches,    ///< MultiDiscrete(P, …, P): one index per dimension (BDQ's action branches)
  OneAtATime,  ///< Discrete(n·P): choice k moves dimension k / P to its value k % P, the others rest at the centre
  Product      ///< Discrete(Pⁿ): every combination, dimension 0 the fastest-changing digit
};

/// The run's discretization (trainer keys discretize_pads, discretize_mode). Index i of P on a
/// dimension with bounds [low, high] is the value low + i/(P − 1)·(high − low); on [−1, 1] that is
/// i/(P − 1)·2 − 1, the spec's a_d = idx_d/(P − 1)·2 − 1. pads 0 leaves the action space alone.
struct ActionDiscretization {
  /// Values per Box dimension, 2..33; 0 turns the discretization off (discretize_pads).
  int pads = 0;
  /// How the choices combine across dimensions (discretize_mode).
  DiscretizeMode mode = DiscretizeMode::Branches;

  /// Whether the discretization changes anything.
  bool active() const { return pads != 0; }

  template <class Binder>
  void describe(Binder& b) {
    b.field(pads, {.key = "discretize_pads",
                   .label = "Action pads",
                   .help = "Evenly spaced values per Box action dimension (2 to 33), from low to high; 0 keeps the "
                           "continuous actions.",
                   .min = 0,
                   .max = 33,
                   .group = "Actions",
                   .when = ApplyWhen::Restart});
    b.enumField(mode,
                {.key = "discretize_mode",
                 .label = "Discretization",
                 .help = "branches: MultiDiscrete, one index per dimension (BDQ); one_at_a_time: Discrete(n·P), each "
                         "choice moves one dimension, the others stay at the centre (the seed's DQN); product: "
                         "Discrete(P^n), every combination.",
                 .group = "Actions",
                 .when = ApplyWhen::Restart},
                {{"branches", DiscretizeMode::Branches},
                 {"one_at_a_time", DiscretizeMode::OneAtATime},
                 {"product", DiscretizeMode::Product}});
  }
};

/// Maps discrete actions of a discretized Box to the Box's values. Construction validates once;
/// mapping allocates nothing.
class ActionDiscretizer {
 public:
  /// For a Box `box` with finite bounds and `options.pads` in 2..33; anything else throws InputError
  /// naming trainer.discretize_pads (a non-Box space, infinite bounds, a product over 2^24 choices).
  ActionDiscretizer(const Space& box, const ActionDiscretization& options);

  /// The discrete space the learner sees.
  const Space& space() const { return m_space; }
  /// The Box it maps to.
  const Space& box() const { return m_box; }
  /// The value of index `index` (0..P−1) on Box dimension `dimension`.
  float value(int dimension, int index) const;
  /// Writes the Box action for one discrete action (its flat form: one index, or one per branch).
  /// Indices out of range or not integral throw InputError naming the action.
  void toBox(const Eigen::Ref<const Eigen::VectorXf>& discrete, Eigen::Ref<Eigen::VectorXf> action) const;

 private:
  int index(float value, int count) const;

  Space m_box;
  Space m_space;
  ActionDiscretization m_options;
};

/// The space a learner acts in under `options`: `action` itself when inactive, else the discretized space
/// (with ActionDiscretizer's errors).
Space discretizedSpace(const Space& action, const ActionDiscretization& options);

}  // namespace dojo::core
