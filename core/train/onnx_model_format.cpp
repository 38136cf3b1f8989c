#include "core/train/onnx_model_format.h"

#include "core/train/json_text.h"
#include "core/train/model_export.h"
#include "core/train/onnx_model_writer.h"

namespace dojo::core {

std::vector<std::pair<std::string, std::string>> onnxMetadataOf(const PolicyModel& model) {
  // Per behaviour: its spaces (the scene check), its rule and its tensor names.
  std::string behaviours = "[";
  for (std::size_t b = 0; b < model.behaviours.size(); ++b) {
    const BehaviourModel& m = model.behaviours[b];
    const OnnxBehaviourNames names = onnxBehaviourNames(model, static_cast<int>(b));
    JsonObject o;
    o.string("name", m.name).raw("observation_space", modelSpaceJson(m.observationSpace));
    o.raw("action_space", modelSpaceJson(m.actionSpace)).string("action_rule", m.actionRule);
    o.string("input", names.input).string("action", names.action);
    if (!names.scores.empty()) o.string("scores", names.scores);
    behaviours += (b ? "," : "") + o.str();
  }
  return {{"robodojo.format", "robodojo-onnx"},
          {"robodojo.version", std::to_string(kOnnxFormatVersion)},
          {"robodojo.scene", model.scene},
          {"robodojo.algorithm", model.algorithm},
          {"robodojo.step", std::to_string(model.step)},
          {"robodojo.behaviours", behaviours + "]"}};
}

}  // namespace dojo::core
