// Models you can open: `robodojo export --format json|onnx` then `robodojo eval --model FILE`
// reproduces the run's own evaluation; the shipped models play in their scenes; a model for
// another scene and damaged model files exit 2 naming the file and the field.
#include <gtest/gtest.h>

#include <fstream>

#include "process_runner.h"

namespace dojo::cli_test {
namespace {

const std::filesystem::path kSource = DOJO_SOURCE_DIR;

// The value of a numeric field in a one-line JSON object.
double jsonField(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return -1e300;
  return std::stod(json.substr(at + key.size() + 3));
}

TEST(ModelFiles, ExportedJsonAndOnnxEvaluateAsTheRun) {
  ScratchDir dir;
  // The cartpole PPO preset (so `eval --model` builds the same evaluation env), normalized observations.
  const ProcessResult trained =
      runRobodojo({"train", "--scene", "cartpole", "--algo", "ppo", "--steps", "3000", "--set",
                   "normalize_observation=true", "--set", "batch_size=64", "--set", "n_epochs=2", "--set",
                   "eval_every=0", "--set", "checkpoint_every=3000", "--out", "run"},
                  dir.path());
  ASSERT_EQ(trained.exitCode, 0) << trained.err;
  ASSERT_EQ(runRobodojo({"export", "run", "--format", "json", "--out", "model.json"}, dir.path()).exitCode, 0);
  const ProcessResult onnx = runRobodojo({"export", "run", "--format", "onnx", "--out", "model.onnx"}, dir.path());
  ASSERT_EQ(onnx.exitCode, 0) << onnx.err;

  // The same episodes from the checkpoint, the JSON model and the ONNX model.
  const std::vector<std::string> episodes = {"--episodes", "6", "--seed", "9", "--json"};
  auto eval = [&](std::vector<std::string> args) {
    args.insert(args.end(), episodes.begin(), episodes.end());
    const ProcessResult r = runRobodojo(args, dir.path());
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return r.out;
  };
  const std::string fromRun = eval({"eval", "run"});
  const std::string fromJson = eval({"eval", "--model", "model.json"});
  const std::string fromOnnx = eval({"eval", "--model", "model.onnx", "--scene", "cartpole"});
  EXPECT_EQ(jsonField(fromJson, "mean_return"), jsonField(fromRun, "mean_return")) << fromJson << fromRun;
  EXPECT_EQ(jsonField(fromOnnx, "mean_return"), jsonField(fromRun, "mean_return")) << fromOnnx << fromRun;
  EXPECT_EQ(jsonField(fromOnnx, "episodes"), 6);

  // Another scene's spaces: exit 2, one line naming the file and the space.
  for (const char* file : {"model.json", "model.onnx"}) {
    const ProcessResult wrong = runRobodojo({"eval", "--model", file, "--scene", "pendulum"}, dir.path());
    EXPECT_EQ(wrong.exitCode, 2) << wrong.err;
    EXPECT_NE(wrong.err.find(file), std::string::npos) << wrong.err;
    EXPECT_NE(wrong.err.find("observation_space"), std::string::npos) << wrong.err;
    EXPECT_NE(wrong.err.find("pendulum"), std::string::npos) << wrong.err;
  }
}

TEST(ModelFiles, DamagedModelFilesExitTwoNamingFileAndField) {
  ScratchDir dir;
  const std::string good = readText(kSource / "resources/models/lunar_lander_ppo.json");
  struct Case {
    std::string name, text, field;
  };
  std::string noWeight = good;
  noWeight.replace(noWeight.find("\"weight\""), 8, "\"weights\"");
  std::string badRule = good;
  badRule.replace(badRule.find("\"argmax\""), 8, "\"argmin\"");
  std::string shortBias = good;
  shortBias.replace(shortBias.find("\"bias\":["), 8, "\"bias\":[1,");
  const std::vector<Case> cases = {
      {"torn.json", good.substr(0, good.size() / 2), "torn.json"},
      {"other.json", "{\"format\":\"something\"}", "format"},
      {"noweight.json", noWeight, "behaviours[0].network.layers[0].weight"},
      {"rule.json", badRule, "behaviours[0].action_rule"},
      {"bias.json", shortBias, "behaviours[0].network.layers[0].bias"},
      {"noise.onnx", std::string("\x08\x07\x12\x03xyz\xff\xff", 10), "noise.onnx"},
      {"empty.onnx", "", "robodojo.format"},
  };
  for (const Case& c : cases) {
    writeText(dir / c.name, c.text);
    const ProcessResult r = runRobodojo({"eval", "--model", c.name, "--episodes", "1"}, dir.path());
    EXPECT_EQ(r.exitCode, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.name), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.field), std::string::npos) << c.name << ": " << r.err;
  }
  const ProcessResult missing = runRobodojo({"eval", "--model", "absent.onnx"}, dir.path());
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("absent.onnx"), std::string::npos) << missing.err;
}

TEST(ModelFiles, ShippedModelsPlayInTheirScenes) {
  // Every model in resources/models/ evaluates in the scene it names, with a landing return.
  ScratchDir dir;
  int models = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSource / "resources/models")) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".json" && ext != ".onnx") continue;
    ++models;
    const ProcessResult r = runRobodojo(
        {"eval", "--model", entry.path().string(), "--episodes", "4", "--seed", "100", "--json"}, dir.path());
    ASSERT_EQ(r.exitCode, 0) << entry.path() << ": " << r.err;
    EXPECT_GT(jsonField(r.out, "mean_return"), 100.0) << entry.path() << ": " << r.out;
  }
  EXPECT_GE(models, 2);
}

}  // namespace
}  // namespace dojo::cli_test
