// loadYamlText: a key given twice in any mapping is refused with its line, column and path.
#include "core/params/yaml_load.h"

#include <gtest/gtest.h>

#include "core/base/input_error.h"
#include "core/params/param_set.h"

namespace dojo::core {
namespace {

// The InputError `text` gives, or one with the message "none".
InputError errorOf(const std::string& text, const std::string& prefix = "") {
  try {
    loadYamlText(text, "f.yaml", prefix);
  } catch (const InputError& e) {
    return e;
  }
  return InputError({}, "none");
}

TEST(YamlLoad, RefusesATopLevelKeyGivenTwice) {
  const InputError e = errorOf("a: 1\nb: 2\na: 3\n");
  EXPECT_STREQ(e.what(), "f.yaml:3:1: a: duplicate key 'a' (first at line 1, column 1)");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().key, "a");
}

TEST(YamlLoad, FindsDuplicatesAtAnyDepthWithTheirPath) {
  EXPECT_STREQ(errorOf("trainer:\n  steps: 1\n  seed: 2\n  steps: 3\n").what(),
               "f.yaml:4:3: trainer.steps: duplicate key 'steps' (first at line 2, column 3)");
  EXPECT_STREQ(errorOf("bodies:\n  - {name: a}\n  - {name: b, mass: 1, mass: 2}\n").what(),
               "f.yaml:3:24: bodies[1].mass: duplicate key 'mass' (first at line 3, column 15)");
  EXPECT_STREQ(errorOf("x: {y: 1, y: 2}\n", "scene.params").what(),
               "f.yaml:1:11: scene.params.x.y: duplicate key 'y' (first at line 1, column 5)");
}

TEST(YamlLoad, AcceptsTheSameKeyInDifferentMappings) {
  const YAML::Node root = loadYamlText("a: {id: 1}\nb: {id: 2}\nc: [{id: 3}, {id: 4}]\n", "f.yaml");
  EXPECT_EQ(root["b"]["id"].as<int>(), 2);
  EXPECT_EQ(root["c"][1]["id"].as<int>(), 4);
  EXPECT_TRUE(loadYamlText("", "f.yaml").IsNull());
}

// Found by fuzz_scene_file (tests/fuzz/regressions/scene_file/list_as_key.yaml): a complex key
// reached a loader's key.as<std::string>() and escaped as YAML::TypedBadConversion.
TEST(YamlLoad, RefusesAListOrAMappingAsAKey) {
  EXPECT_STREQ(errorOf("bodies:\n  ? [a, b]\n  : 1\n").what(), "f.yaml:2:5: bodies: a key must be a name, not a list");
  EXPECT_STREQ(errorOf("? {a: 1}\n: 2\n").what(), "f.yaml:1:3: a key must be a name, not a mapping");
}

TEST(YamlLoad, LeavesSyntaxErrorsToTheCaller) { EXPECT_THROW(loadYamlText("a: [1, 2\n", "f.yaml"), YAML::Exception); }

TEST(YamlLoad, SetValuesRefuseDuplicateKeysToo) {
  ParamSpec spec;
  spec.key = "name";
  spec.type = ParamType::String;
  spec.defaultValue = std::string("x");
  ParamSet set({spec});
  try {
    set.setFromText("name", "{a: 1, a: 2}", {"", 0, 0, "--set name"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("duplicate key 'a'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dojo::core
