// Session::play of a shipped model file (resources/models/lunar_lander_ppo.json): the policy
// drives its scene through the session's loop with deterministic actions and no learning, writes
// nothing (no run folder, no replay) until recording is turned on, then keeps every episode of
// agent 0 as a replay whose return is the one the episode tally saw.
#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>

#include "core/train/episode_tally.h"
#include "core/train/model_play.h"
#include "core/train/replay_file.h"
#include "tests/core/train/train_test_support.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {

using testing::ScratchDir;
using testing::waitUntil;

const std::filesystem::path kSource = DOJO_SOURCE_DIR;

// The shipped LunarLander PPO model opened for its own scene, as the studio and eval open it.
OpenedModel openLanderModel() {
  return openModelForScene(testing::catalog(), kSource / "resources/models/lunar_lander_ppo.json", "",
                           kSource / "resources/configs");
}

// Collects every finished episode's return, in order.
class ReturnLog final : public SessionCallback {
 public:
  void onEpisode(const EpisodeRecord& record) override {
    std::lock_guard lock(m_mutex);
    m_returns.push_back(record.summary.episodeReturn);
  }
  std::vector<double> returns() const {
    std::lock_guard lock(m_mutex);
    return m_returns;
  }

 private:
  mutable std::mutex m_mutex;
  std::vector<double> m_returns;
};

// Steps a paused session `n` env steps and waits until it has paused again.
void stepAndWait(Session& session, long long n) {
  const long long target = session.state().steps + n;
  session.step(n);
  ASSERT_TRUE(waitUntil(
      [&] { return session.state().steps == target && session.state().phase == SessionState::Phase::Paused; }));
}

// The number of entries in a folder (0 when it does not exist).
long long entriesIn(const std::filesystem::path& dir) {
  std::error_code error;
  if (!std::filesystem::exists(dir, error)) return 0;
  return std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator());
}

TEST(ModelPlay, ShippedModelLandsWithoutLearningOrWritingAnything) {
  ScratchDir dir;
  const OpenedModel opened = openLanderModel();
  const RunConfig config = modelPlayConfig(opened);
  auto session = playModel(testing::catalog(), opened.model, config, dir / "recordings");
  EpisodeTally tally;
  ReturnLog log;
  session->addCallback(&tally);
  session->addCallback(&log);
  session->start(/*paused=*/true);
  EXPECT_TRUE(session->isPlaying());

  // A few steps move the return of the episode under way; 3000 steps finish several landings.
  stepAndWait(*session, 20);
  EXPECT_EQ(tally.state().episodeSteps, 20);
  EXPECT_NE(tally.state().episodeReturn, 0.0);
  stepAndWait(*session, 2980);
  const EpisodeTallyState state = tally.state();
  ASSERT_GE(state.finishedEpisodes, 3);
  ASSERT_TRUE(state.lastReturn.has_value());
  EXPECT_GT(state.meanReturn, 150.0) << "the shipped PPO lander should land";
  EXPECT_EQ(session->state().updates, 0);
  EXPECT_EQ(static_cast<long long>(log.returns().size()), state.finishedEpisodes);
  EXPECT_DOUBLE_EQ(log.returns().back(), *state.lastReturn);
  session->stop();
  session->wait();
  EXPECT_EQ(session->state().status, RunStatus::Interrupted);

  // Nothing at all was written: not the recording folder, not a run folder.
  EXPECT_EQ(entriesIn(dir.path()), 0);
}

TEST(ModelPlay, SameConfigPlaysTheSameEpisodes) {
  const OpenedModel opened = openLanderModel();
  RunConfig config = modelPlayConfig(opened);
  // Without a recording folder even a record rule keeps nothing (nothing lands in the working folder).
  config.trainer.set("record_every_n", 1LL);
  const auto replaysBefore = std::filesystem::exists("replays");
  std::vector<double> first;
  for (int round = 0; round < 2; ++round) {
    auto session = playModel(testing::catalog(), opened.model, config);
    session->submit("trainer", "record_every_n", "1");
    ReturnLog log;
    session->addCallback(&log);
    session->start(true);
    stepAndWait(*session, 1500);
    session->stop();
    session->wait();
    ASSERT_GE(log.returns().size(), 2u);
    if (round == 0)
      first = log.returns();
    else
      EXPECT_EQ(log.returns(), first);
  }
  EXPECT_EQ(std::filesystem::exists("replays"), replaysBefore);
}

TEST(ModelPlay, RecordingKeepsEveryEpisodeOnceTurnedOn) {
  ScratchDir dir;
  const OpenedModel opened = openLanderModel();
  auto session = playModel(testing::catalog(), opened.model, modelPlayConfig(opened), dir / "rec");
  ReturnLog log;
  session->addCallback(&log);
  session->start(true);
  session->submit("trainer", "record_every_n", "1");
  stepAndWait(*session, 2000);
  session->stop();
  session->wait();

  // Turned on before the first step: one replay per episode, each with the logged return; nothing
  // else in the folder.
  const std::vector<double> returns = log.returns();
  ASSERT_GE(returns.size(), 3u);
  std::vector<double> recorded;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "rec" / "replays"))
    if (entry.path().extension() == ".dreplay") recorded.push_back(readReplayFile(entry.path()).header.recordedReturn);
  std::sort(recorded.begin(), recorded.end());
  std::vector<double> expected = returns;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(recorded, expected);
  EXPECT_EQ(entriesIn(dir / "rec"), 1);
}

TEST(ModelPlay, PoliciesThatDoNotMatchTheBehavioursAreRefused) {
  const OpenedModel opened = openLanderModel();
  EXPECT_THROW(Session::play(testing::catalog(), modelPlayConfig(opened), {}), InputError);
}

}  // namespace
}  // namespace dojo::core
