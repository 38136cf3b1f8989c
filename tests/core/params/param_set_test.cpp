// ParamSet and the config binder: types, ranges, choices, YAML locations and did-you-mean.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "core/params/param_binding.h"

namespace dojo::core {
namespace {

enum class Schedule { Constant, Linear };

struct ExampleConfig {
  double learningRate = 3e-4;
  int batchSize = 64;
  bool normalize = false;
  std::vector<int> hidden = {64, 64};
  Schedule schedule = Schedule::Linear;
  template <class B>
  void describe(B& b) {
    b.field(learningRate, {.key = "learning_rate",
                           .label = "Learning rate",
                           .help = "Step size.",
                           .min = 1e-7,
                           .max = 1.0,
                           .logScale = true,
                           .when = ApplyWhen::Live});
    b.field(batchSize, {.key = "batch_size", .label = "Batch", .help = "Samples per update.", .min = 1, .max = 1e6});
    b.field(normalize, {.key = "normalize", .label = "Normalize", .help = "Normalize inputs."});
    b.field(hidden, {.key = "net_arch", .label = "Hidden", .help = "Widths.", .min = 1, .max = 4096});
    b.enumField(schedule, {.key = "lr_schedule", .label = "Schedule", .help = "Schedule."},
                {{"constant", Schedule::Constant}, {"linear", Schedule::Linear}});
  }
};

TEST(ParamBinding, SpecsTakeTypesAndDefaultsFromFields) {
  const auto specs = paramSpecsOf<ExampleConfig>();
  ASSERT_EQ(specs.size(), 5u);
  EXPECT_EQ(specs[0].type, ParamType::Float);
  EXPECT_EQ(std::get<double>(specs[0].defaultValue), 3e-4);
  EXPECT_EQ(specs[1].type, ParamType::Int);
  EXPECT_EQ(specs[3].type, ParamType::IntList);
  EXPECT_EQ(specs[4].type, ParamType::Enum);
  EXPECT_EQ(std::get<std::string>(specs[4].defaultValue), "linear");
}

TEST(ParamBinding, RoundTripsThroughYamlText) {
  ParamSet set(paramSpecsOf<ExampleConfig>());
  const YAML::Node node =
      YAML::Load("learning_rate: 1e-3\nbatch_size: 128\nnet_arch: [32, 16]\nlr_schedule: constant\n");
  set.setFromYaml(node, "x.yaml", "algorithm.");
  const auto config = configFrom<ExampleConfig>(set);
  EXPECT_DOUBLE_EQ(config.learningRate, 1e-3);
  EXPECT_EQ(config.batchSize, 128);
  EXPECT_EQ(config.hidden, (std::vector<int>{32, 16}));
  EXPECT_EQ(config.schedule, Schedule::Constant);
  YAML::Node out;
  set.writeYaml(out);
  ParamSet again(paramSpecsOf<ExampleConfig>());
  again.setFromYaml(YAML::Load(YAML::Dump(out)), "y.yaml", "");
  EXPECT_EQ(formatParamValue(again.value("net_arch")), "[32, 16]");
  EXPECT_DOUBLE_EQ(again.number("learning_rate"), 1e-3);
}

TEST(ParamSet, ErrorsNameFileLineAndKey) {
  ParamSet set(paramSpecsOf<ExampleConfig>());
  try {
    set.setFromYaml(YAML::Load("batch_size: 64\nlearning_rte: 0.1\n"), "cfg.yaml", "algorithm.");
    FAIL() << "unknown key accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cfg.yaml:2:1: algorithm.learning_rte: unknown parameter (did you mean 'learning_rate'?)");
  }
  EXPECT_THROW(set.setFromYaml(YAML::Load("batch_size: 0\n"), "cfg.yaml", ""), InputError);
  EXPECT_THROW(set.setFromYaml(YAML::Load("batch_size: 1.5\n"), "cfg.yaml", ""), InputError);
  EXPECT_THROW(set.setFromYaml(YAML::Load("normalize: maybe\n"), "cfg.yaml", ""), InputError);
  EXPECT_THROW(set.setFromYaml(YAML::Load("lr_schedule: cosine\n"), "cfg.yaml", ""), InputError);
  EXPECT_THROW(set.setFromYaml(YAML::Load("learning_rate: .nan\n"), "cfg.yaml", ""), InputError);
  EXPECT_THROW(set.setFromText("net_arch", "[64, -1]"), InputError);
}

TEST(ParamSet, SetFromTextParsesYamlScalars) {
  ParamSet set(paramSpecsOf<ExampleConfig>());
  set.setFromText("learning_rate", "2.5e-4");
  set.setFromText("batch_size", "1e3");
  set.setFromText("normalize", "true");
  EXPECT_DOUBLE_EQ(set.number("learning_rate"), 2.5e-4);
  EXPECT_EQ(std::get<long long>(set.value("batch_size")), 1000);
  EXPECT_TRUE(std::get<bool>(set.value("normalize")));
}

}  // namespace
}  // namespace dojo::core
