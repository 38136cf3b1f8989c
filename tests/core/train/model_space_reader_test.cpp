// readModelSpace (the model files' space reader, JSON and ONNX): a space that is not a mapping, or
// not there at all, is an InputError naming the key, never a yaml-cpp exception.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "core/base/input_error.h"
#include "core/train/model_file_reader.h"

namespace dojo::core {
namespace {

TEST(ModelSpaceReader, ReadsABox) {
  const Space space = readModelSpace(YAML::Load("{kind: box, low: [-1, -2], high: [1, 2], shape: [2]}"), "m.json", "s");
  EXPECT_EQ(space.kind, Space::Kind::Box);
  EXPECT_EQ(space.flatSize(), 2);
}

// Found by fuzz_model_onnx (tests/fuzz/regressions/model_onnx/behaviour_not_a_mapping.onnx): a
// behaviour's space looked up in a list is an invalid node, whose mark yaml-cpp refuses to give.
TEST(ModelSpaceReader, RefusesASpaceLookedUpInAList) {
  const YAML::Node list = YAML::Load("[1, 2]");
  try {
    readModelSpace(list["action_space"], "m.onnx", "behaviours[0].action_space");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "m.onnx: behaviours[0].action_space: expected a mapping");
  }
  EXPECT_THROW(readModelSpace(YAML::Load("5"), "m.json", "s"), InputError);
}

}  // namespace
}  // namespace dojo::core
