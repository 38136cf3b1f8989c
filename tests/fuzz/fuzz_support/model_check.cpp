#include "tests/fuzz/fuzz_support/model_check.h"

#include <cmath>

#include "core/train/model_file_reader.h"
#include "core/train/model_policy.h"

namespace dojo::fuzz {
namespace {

// A single observation inside `space`: the middle of finite Box bounds, 0 elsewhere.
Eigen::MatrixXf observationInside(const core::Space& space) {
  Eigen::MatrixXf x = Eigen::MatrixXf::Zero(space.flatSize(), 1);
  if (space.kind != core::Space::Kind::Box) return x;
  for (Eigen::Index i = 0; i < x.rows() && i < space.low.size() && i < space.high.size(); ++i)
    if (std::isfinite(space.low[i]) && std::isfinite(space.high[i])) x(i, 0) = 0.5f * (space.low[i] + space.high[i]);
  return x;
}

}  // namespace

void loadAndRunModel(const std::filesystem::path& file) {
  // The eval command's order: read (format by content), check the spaces, then act.
  core::PolicyModel model = core::readModelFile(file);
  for (std::size_t b = 0; b < model.behaviours.size(); ++b) {
    const core::BehaviourModel& behaviour = model.behaviours[b];
    core::requireModelFits(model, static_cast<int>(b), behaviour.observationSpace, behaviour.actionSpace, model.scene,
                           file.string());
    core::ModelPolicy policy(behaviour);
    Eigen::MatrixXf actions;
    policy.predict(observationInside(behaviour.observationSpace), actions);
  }
}

}  // namespace dojo::fuzz
