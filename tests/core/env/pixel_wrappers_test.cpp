// The DeepMind pixel wrappers against hand-made frames: channel order, max-pool and skipping, grey levels,
// area resize on known patterns, frame stack order, no-op counts, sticky-action probability, reward
// sign clipping, snapshots and the composition the pipeline builds.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/env/area_resize_env.h"
#include "core/env/clip_reward_env.h"
#include "core/env/frame_stack_env.h"
#include "core/env/grayscale_env.h"
#include "core/env/max_and_skip_env.h"
#include "core/env/noop_reset_env.h"
#include "core/env/pixel_preprocessing.h"
#include "core/env/sticky_action_env.h"
#include "test_envs.h"
#include "test_pixel_envs.h"

namespace dojo::core {
namespace {

using testing::ScriptedPixelEnv;
using testing::uniformFrames;

Eigen::VectorXf action(int index) { return Eigen::VectorXf::Constant(1, static_cast<float>(index)); }

TEST(PixelEnv, ObservationIsChannelPlanesOfTheFrame) {
  // A 2 × 2 RGB frame: pixel p has (10p + 1, 10p + 2, 10p + 3).
  ScriptedPixelEnv env({2, 2, 3}, [](int, std::vector<std::uint8_t>& px) {
    for (int p = 0; p < 4; ++p)
      for (int c = 0; c < 3; ++c) px[static_cast<std::size_t>(3 * p + c)] = static_cast<std::uint8_t>(10 * p + c + 1);
  });
  EXPECT_EQ(env.observationSpace().shape, (std::vector<int>{3, 2, 2}));
  Eigen::VectorXf obs;
  env.reset(1, obs);
  Eigen::VectorXf expected(12);
  expected << 1, 11, 21, 31, 2, 12, 22, 32, 3, 13, 23, 33;
  EXPECT_EQ(obs, expected);
  EXPECT_TRUE(env.observationSpace().contains(obs));
}

TEST(MaxAndSkipEnv, PoolsTheLastTwoFramesAndSumsRewards) {
  // Frame k draws pixel 0 = 10k and pixel 1 = 100 − 10k, so the max of frames 3 and 4 is (40, 70).
  auto inner = std::make_unique<ScriptedPixelEnv>(
      FrameShape{1, 2, 1},
      [](int k, std::vector<std::uint8_t>& px) {
        px[0] = static_cast<std::uint8_t>(10 * k);
        px[1] = static_cast<std::uint8_t>(100 - 10 * k);
      },
      1000, [](int k) { return static_cast<double>(k); });
  auto* scripted = inner.get();
  MaxAndSkipEnv env(std::move(inner), 4);
  Eigen::VectorXf obs;
  StepResult result;
  env.reset(1, obs);
  EXPECT_EQ(obs, Eigen::Vector2f(0, 100));
  env.step(action(2), result);
  EXPECT_EQ(result.observation, Eigen::Vector2f(40, 70));
  EXPECT_DOUBLE_EQ(result.reward, 1 + 2 + 3 + 4);
  EXPECT_DOUBLE_EQ(result.rewardTerms[0], 10.0);
  EXPECT_EQ(scripted->actions, (std::vector<int>{2, 2, 2, 2}));
  // The second step: frames 5–8, max of 7 and 8 is (80, 30).
  env.step(action(1), result);
  EXPECT_EQ(result.observation, Eigen::Vector2f(80, 30));
  EXPECT_DOUBLE_EQ(result.reward, 5 + 6 + 7 + 8);
}

TEST(MaxAndSkipEnv, StopsAtTheEndOfAnEpisodeAndShowsThatFrame) {
  auto inner = std::make_unique<ScriptedPixelEnv>(
      FrameShape{1, 1, 1}, [](int k, std::vector<std::uint8_t>& px) { px[0] = static_cast<std::uint8_t>(50 - k); }, 6,
      [](int) { return 1.0; });
  auto* scripted = inner.get();
  MaxAndSkipEnv env(std::move(inner), 4);
  Eigen::VectorXf obs;
  StepResult result;
  env.reset(1, obs);
  env.step(action(0), result);
  EXPECT_FALSE(result.terminated);
  EXPECT_EQ(result.observation[0], 47.0f);  // frames 3 and 4 are 47 and 46
  env.step(action(0), result);
  EXPECT_TRUE(result.terminated);
  EXPECT_DOUBLE_EQ(result.reward, 2.0);  // frames 5 and 6 only
  EXPECT_EQ(scripted->framesSinceReset(), 6);
  EXPECT_EQ(result.observation[0], 44.0f);  // frame 6 alone, no pooling with frame 5
}

TEST(MaxAndSkipEnv, SkipOneIsThePlainEnv) {
  MaxAndSkipEnv env(std::make_unique<ScriptedPixelEnv>(FrameShape{1, 1, 1}, uniformFrames()), 1);
  Eigen::VectorXf obs;
  StepResult result;
  env.reset(1, obs);
  for (int k = 1; k <= 3; ++k) {
    env.step(action(0), result);
    EXPECT_EQ(result.observation[0], static_cast<float>(k));
  }
}

TEST(Grayscale, LumaMatchesOpenCvsFixedPointValues) {
  // Hand-computed: round(0.299 R + 0.587 G + 0.114 B) with OpenCV's 14-bit coefficients.
  EXPECT_EQ(lumaOf(144, 72, 17), 87);     // Pong background (spec: 87)
  EXPECT_EQ(lumaOf(92, 186, 92), 147);    // player paddle (spec: about 147)
  EXPECT_EQ(lumaOf(213, 130, 74), 148);   // CPU paddle (spec: about 147)
  EXPECT_EQ(lumaOf(236, 236, 236), 236);  // ball and walls (spec: 236)
  EXPECT_EQ(lumaOf(255, 0, 0), 76);
  EXPECT_EQ(lumaOf(0, 255, 0), 150);
  EXPECT_EQ(lumaOf(0, 0, 255), 29);
  EXPECT_EQ(lumaOf(255, 255, 255), 255);
  EXPECT_EQ(lumaOf(0, 0, 0), 0);
}

TEST(Grayscale, WrapperTurnsRgbFramesIntoOneChannel) {
  GrayscaleEnv env(std::make_unique<ScriptedPixelEnv>(FrameShape{1, 2, 3}, [](int, std::vector<std::uint8_t>& px) {
    const std::uint8_t frame[] = {144, 72, 17, 92, 186, 92};
    std::copy(std::begin(frame), std::end(frame), px.begin());
  }));
  EXPECT_EQ(env.observationSpace().shape, (std::vector<int>{1, 1, 2}));
  Eigen::VectorXf obs;
  env.reset(1, obs);
  EXPECT_EQ(obs, Eigen::Vector2f(87, 147));
  EXPECT_THROW(GrayscaleEnv(std::make_unique<ScriptedPixelEnv>(FrameShape{1, 1, 1}, uniformFrames())), InputError);
}

// Resizes a one-channel `in` of h × w to th × tw.
std::vector<std::uint8_t> resized(const std::vector<std::uint8_t>& in, int h, int w, int th, int tw) {
  AreaResizer resizer({h, w, 1}, th, tw);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(th * tw));
  resizer.resize(in.data(), out.data());
  return out;
}

TEST(AreaResize, IntegerFactorsAverageBlocks) {
  // 4 × 4 → 2 × 2: each output is the mean of a 2 × 2 block (rounded half up).
  const std::vector<std::uint8_t> in = {0, 2, 10, 10, 4, 6, 10, 11, 100, 100, 0, 0, 100, 101, 0, 1};
  EXPECT_EQ(resized(in, 4, 4, 2, 2), (std::vector<std::uint8_t>{3, 10, 100, 0}));
}

TEST(AreaResize, FractionalFootprintsWeighPartlyCoveredPixels) {
  // One row of 3 → 2: out0 = (s0 + s1/2) / 1.5, out1 = (s1/2 + s2) / 1.5.
  EXPECT_EQ(resized({30, 60, 90}, 1, 3, 1, 2), (std::vector<std::uint8_t>{40, 80}));
  // Halves round up: 2 → 1 of (0, 1) is 0.5 → 1, of (1, 2) is 1.5 → 2.
  EXPECT_EQ(resized({0, 1}, 1, 2, 1, 1), (std::vector<std::uint8_t>{1}));
  EXPECT_EQ(resized({1, 2}, 1, 2, 1, 1), (std::vector<std::uint8_t>{2}));
}

TEST(AreaResize, AtariFrameTo84Squared) {
  // 210 × 160 → 84 × 84: rows shrink by 2.5, columns by 160/84 ≈ 1.905.
  // Left half 0, right half 255: column 80 is output column 42's left edge exactly.
  std::vector<std::uint8_t> halves(210 * 160);
  for (int y = 0; y < 210; ++y)
    for (int x = 80; x < 160; ++x) halves[static_cast<std::size_t>(y * 160 + x)] = 255;
  const auto out = resized(halves, 210, 160, 84, 84);
  for (int y = 0; y < 84; ++y)
    for (int x = 0; x < 84; ++x)
      ASSERT_EQ(out[static_cast<std::size_t>(y * 84 + x)], x < 42 ? 0 : 255) << y << "," << x;
  // Only input column 1 lit (210): output column 0 covers [0, 1.905) and holds 0.905 of it:
  // 210 · (76/84) / (160/84) = 99.75 → 100; output column 1 covers [1.905, 3.81), 8/84 of column 1:
  // 210 · 8 / 160 = 10.5 → 11 (half up); output column 2 starts at 3.81: nothing.
  std::vector<std::uint8_t> column(210 * 160);
  for (int y = 0; y < 210; ++y) column[static_cast<std::size_t>(y * 160 + 1)] = 210;
  const auto c = resized(column, 210, 160, 84, 84);
  EXPECT_EQ(c[0], 100);
  EXPECT_EQ(c[1], 11);
  EXPECT_EQ(c[2], 0);
  // Only input row 2 lit (200): output row 0 covers rows [0, 2.5), half of row 2: 200 · 0.5 / 2.5 = 40;
  // output row 1 covers [2.5, 5): the other half, 40 too.
  std::vector<std::uint8_t> row(210 * 160);
  for (int x = 0; x < 160; ++x) row[static_cast<std::size_t>(2 * 160 + x)] = 200;
  const auto r = resized(row, 210, 160, 84, 84);
  EXPECT_EQ(r[0], 40);
  EXPECT_EQ(r[84], 40);
  EXPECT_EQ(r[2 * 84], 0);
}

TEST(AreaResize, KeepsChannelsApart) {
  AreaResizer resizer({1, 2, 3}, 1, 1);
  const std::uint8_t in[] = {10, 100, 0, 20, 200, 255};
  std::uint8_t out[3];
  resizer.resize(in, out);
  EXPECT_EQ(out[0], 15);
  EXPECT_EQ(out[1], 150);
  EXPECT_EQ(out[2], 128);  // 127.5 rounds up
}

TEST(FrameStackEnv, StacksOldestFirstAndStartsFromTheFirstObservation) {
  FrameStackEnv env(std::make_unique<ScriptedPixelEnv>(FrameShape{1, 1, 1}, uniformFrames()), 4);
  EXPECT_EQ(env.observationSpace().shape, (std::vector<int>{4, 1, 1}));
  Eigen::VectorXf obs;
  StepResult result;
  env.reset(1, obs);
  EXPECT_EQ(obs, Eigen::Vector4f(0, 0, 0, 0));
  env.step(action(0), result);
  EXPECT_EQ(result.observation, Eigen::Vector4f(0, 0, 0, 1));
  for (int i = 0; i < 4; ++i) env.step(action(0), result);
  EXPECT_EQ(result.observation, Eigen::Vector4f(2, 3, 4, 5));
  // A reset refills every slot.
  env.reset(std::nullopt, obs);
  EXPECT_EQ(obs, Eigen::Vector4f(0, 0, 0, 0));
}

TEST(FrameStackEnv, StacksVectorObservationsToo) {
  FrameStackEnv env(std::make_unique<testing::CountingEnv>(10), 2);
  EXPECT_EQ(env.observationSpace().shape, (std::vector<int>{4}));
  Eigen::VectorXf obs;
  StepResult result;
  env.reset(3, obs);
  env.step(Eigen::VectorXf::Zero(1), result);
  EXPECT_EQ(result.observation[0], 0.0f);
  EXPECT_EQ(result.observation[2], 1.0f);
  EXPECT_EQ(result.observation[1], result.observation[3]);
}

TEST(NoopResetEnv, PlaysOneToNoopMaxNoopsDrawnFromTheSeed) {
  auto inner = std::make_unique<ScriptedPixelEnv>(FrameShape{1, 1, 1}, uniformFrames());
  auto* scripted = inner.get();
  NoopResetEnv env(std::move(inner), 30);
  std::map<int, int> counts;
  Eigen::VectorXf obs;
  for (std::uint64_t seed = 0; seed < 3000; ++seed) {
    scripted->actions.clear();
    env.reset(seed, obs);
    const int noops = env.lastNoops();
    ASSERT_GE(noops, 1);
    ASSERT_LE(noops, 30);
    // The noops were NOOP frames, and the observation is the frame after them.
    ASSERT_EQ(scripted->framesSinceReset(), noops);
    ASSERT_EQ(scripted->actions, std::vector<int>(static_cast<std::size_t>(noops), 0));
    ASSERT_EQ(obs[0], static_cast<float>(noops));
    ++counts[noops];
  }
  // Every count appears (3000 draws of 30 values: about 100 each).
  EXPECT_EQ(counts.size(), 30u);
  for (const auto& [noops, n] : counts) EXPECT_GT(n, 50) << noops;
  // The same seed gives the same count.
  env.reset(17, obs);
  const int first = env.lastNoops();
  env.reset(17, obs);
  EXPECT_EQ(env.lastNoops(), first);
}

TEST(NoopResetEnv, StartsAgainWhenTheEpisodeEndsDuringTheNoops) {
  auto inner = std::make_unique<ScriptedPixelEnv>(FrameShape{1, 1, 1}, uniformFrames(), 2);
  auto* scripted = inner.get();
  NoopResetEnv env(std::move(inner), 30);
  Eigen::VectorXf obs;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    env.reset(seed, obs);
    EXPECT_LT(scripted->framesSinceReset(), 2);
    EXPECT_EQ(scripted->framesSinceReset(), env.lastNoops() % 2);
  }
}

TEST(StickyActionEnv, RepeatsThePreviousActionWithTheGivenProbability) {
  auto inner = std::make_unique<ScriptedPixelEnv>(FrameShape{1, 1, 1}, uniformFrames(), 1000000);
  auto* scripted = inner.get();
  StickyActionEnv env(std::move(inner), 0.25);
  Eigen::VectorXf obs;
  StepResult result;
  env.reset(42, obs);
  // A new action value every frame (the wrapper does not check the space), so every repeat shows: the
  // wrapped env gets either this frame's action or exactly the one it got on the previous frame.
  const int frames = 40000;
  for (int i = 0; i < frames; ++i) env.step(action(1 + i), result);
  int stuck = 0;
  for (int i = 0; i < frames; ++i) {
    const int got = scripted->actions[static_cast<std::size_t>(i)];
    const int previous = i == 0 ? 0 : scripted->actions[static_cast<std::size_t>(i) - 1];
    ASSERT_TRUE(got == 1 + i || got == previous) << i;
    stuck += got != 1 + i;
  }
  // Binomial(40000, 0.25): sd ≈ 87, so ±450 is over 5 sd.
  EXPECT_NEAR(stuck, frames / 4, 450);
  // The same seed gives the same sequence; the first frame after a reset can only stick to NOOP.
  const std::vector<int> first(scripted->actions.begin(), scripted->actions.begin() + 100);
  scripted->actions.clear();
  env.reset(42, obs);
  for (int i = 0; i < 100; ++i) env.step(action(1 + i), result);
  EXPECT_EQ(scripted->actions, first);
  EXPECT_TRUE(first[0] == 0 || first[0] == 1);
}

TEST(StickyActionEnv, ProbabilityOneKeepsNoopAndZeroNeverSticks) {
  auto always = std::make_unique<ScriptedPixelEnv>(FrameShape{1, 1, 1}, uniformFrames());
  auto* a = always.get();
  StickyActionEnv stuck(std::move(always), 1.0);
  auto never = std::make_unique<ScriptedPixelEnv>(FrameShape{1, 1, 1}, uniformFrames());
  auto* n = never.get();
  StickyActionEnv free(std::move(never), 0.0);
  Eigen::VectorXf obs;
  StepResult result;
  stuck.reset(1, obs);
  free.reset(1, obs);
  for (int i = 0; i < 50; ++i) {
    stuck.step(action(3), result);
    free.step(action(3), result);
  }
  EXPECT_EQ(a->actions, std::vector<int>(50, 0));
  EXPECT_EQ(n->actions, std::vector<int>(50, 3));
  EXPECT_THROW(StickyActionEnv(std::make_unique<ScriptedPixelEnv>(FrameShape{1, 1, 1}, uniformFrames()), 1.5),
               InputError);
}

TEST(ClipRewardEnv, KeepsTheSignAndLeavesTermsRaw) {
  const std::vector<double> rewards = {3.5, -0.2, 0.0, 1e-9, -7.0};
  ClipRewardEnv env(std::make_unique<ScriptedPixelEnv>(
      FrameShape{1, 1, 1}, uniformFrames(), 1000, [&](int k) { return rewards[static_cast<std::size_t>(k - 1)]; }));
  Eigen::VectorXf obs;
  StepResult result;
  env.reset(1, obs);
  const std::vector<double> expected = {1.0, -1.0, 0.0, 1.0, -1.0};
  for (std::size_t i = 0; i < rewards.size(); ++i) {
    env.step(action(0), result);
    EXPECT_EQ(result.reward, expected[i]) << i;
    EXPECT_EQ(result.rewardTerms[0], rewards[i]) << i;
  }
}

// A 6 × 8 RGB frame with a moving bright pixel, for the composed pipeline.
ScriptedPixelEnv::Draw movingDot() {
  return [](int k, std::vector<std::uint8_t>& px) {
    std::fill(px.begin(), px.end(), 20);
    const int p = k % 48;
    for (int c = 0; c < 3; ++c) px[static_cast<std::size_t>(3 * p + c)] = 250;
  };
}

TEST(PixelPreprocessing, ComposesInTheDeepMindOrder) {
  PixelPreprocessing settings = PixelPreprocessing::deepMind();
  settings.screenSize = 4;
  settings.repeatActionProbability = 0.25;
  auto env = applyPixelPreprocessing(std::make_unique<ScriptedPixelEnv>(FrameShape{6, 8, 3}, movingDot()), settings);
  EXPECT_EQ(env->observationSpace().shape, (std::vector<int>{4, 4, 4}));
  EXPECT_EQ(env->actionSpace().nvec, std::vector<int>{4});
  // The outermost is the frame stack, then the clip, then the pixel chain from resize down to sticky actions.
  auto* stack = dynamic_cast<FrameStackEnv*>(env.get());
  ASSERT_NE(stack, nullptr);
  auto* clip = dynamic_cast<ClipRewardEnv*>(&stack->inner());
  ASSERT_NE(clip, nullptr);
  auto* resize = dynamic_cast<AreaResizeEnv*>(&clip->inner());
  ASSERT_NE(resize, nullptr);
  auto* gray = dynamic_cast<GrayscaleEnv*>(&resize->inner());
  ASSERT_NE(gray, nullptr);
  auto* skip = dynamic_cast<MaxAndSkipEnv*>(&gray->inner());
  ASSERT_NE(skip, nullptr);
  EXPECT_EQ(skip->skip(), 4);
  auto* noop = dynamic_cast<NoopResetEnv*>(&skip->inner());
  ASSERT_NE(noop, nullptr);
  EXPECT_NE(dynamic_cast<StickyActionEnv*>(&noop->inner()), nullptr);
}

TEST(PixelPreprocessing, NeutralSettingsLeaveTheEnvAloneAndFrameSettingsNeedFrames) {
  auto plain = std::make_unique<testing::CountingEnv>(5);
  auto* raw = plain.get();
  auto same = applyPixelPreprocessing(std::move(plain), PixelPreprocessing{});
  EXPECT_EQ(same.get(), raw);
  PixelPreprocessing skip;
  skip.frameSkip = 4;
  try {
    applyPixelPreprocessing(std::make_unique<testing::CountingEnv>(5), skip);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "frame_skip");
  }
  // Frame stacking and clipping work on any env.
  PixelPreprocessing stack;
  stack.frameStack = 3;
  stack.clipRewardSign = true;
  EXPECT_EQ(applyPixelPreprocessing(std::make_unique<testing::CountingEnv>(5), stack)->observationSpace().flatSize(),
            6);
}

TEST(PixelPreprocessing, ReadsItsKeysFromSceneParameters) {
  EXPECT_FALSE(pixelPreprocessingOf(ParamSet(testing::CountingEnv::specs())).has_value());
  ParamSet params(paramSpecsOf<PixelPreprocessing>());
  params.set("frame_skip", 3LL);
  params.set("grayscale", true);
  const auto settings = pixelPreprocessingOf(params);
  ASSERT_TRUE(settings.has_value());
  EXPECT_EQ(settings->frameSkip, 3);
  EXPECT_TRUE(settings->grayscale);
  EXPECT_EQ(settings->frameStack, 1);
  // Out-of-range values are refused with the key.
  EXPECT_THROW(params.set("frame_skip", 0LL), InputError);
  EXPECT_THROW(params.set("repeat_action_probability", 1.5), InputError);
}

TEST(PixelPreprocessing, SnapshotRestoreReproducesTheComposedEnv) {
  PixelPreprocessing settings = PixelPreprocessing::deepMind();
  settings.screenSize = 4;
  settings.repeatActionProbability = 0.25;
  auto make = [&] {
    return applyPixelPreprocessing(std::make_unique<ScriptedPixelEnv>(FrameShape{6, 8, 3}, movingDot(), 37), settings);
  };
  auto env = make();
  Eigen::VectorXf obs;
  StepResult result;
  env->reset(5, obs);
  for (int i = 0; i < 3; ++i) env->step(action(i % 4), result);
  const std::string snapshot = env->snapshot();
  auto record = [&](Env& e) {
    std::vector<Eigen::VectorXf> out;
    Eigen::VectorXf o;
    StepResult r;
    for (int i = 0; i < 30; ++i) {
      e.step(action(i % 4), r);
      out.push_back(r.observation);
      if (r.terminated) {
        e.reset(std::nullopt, o);
        out.push_back(o);
      }
    }
    return out;
  };
  const auto original = record(*env);
  auto fresh = make();
  fresh->restore(snapshot);
  EXPECT_EQ(record(*fresh), original);
  EXPECT_THROW(fresh->restore(snapshot + "x"), InputError);
  EXPECT_THROW(fresh->restore(snapshot.substr(0, snapshot.size() / 2)), InputError);
  EXPECT_THROW(fresh->restore(""), InputError);
}

}  // namespace
}  // namespace dojo::core
