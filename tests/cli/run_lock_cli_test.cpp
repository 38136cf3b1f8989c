// Two processes, one run: a second `robodojo train --resume` on a run that is training is refused
// (exit 2, naming the holder's pid and host) without touching the run; the stale lock a kill -9
// leaves behind, or one naming a dead process, is recognized and taken over with a message.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <thread>

#include "tests/cli/process_runner.h"

namespace dojo::cli_test {
namespace {

std::string run(long long steps) {
  return "scene:\n  id: cartpole\n  params: {max_episode_steps: 50}\n"
         "algorithm:\n  id: ppo\n  params: {n_steps: 32, batch_size: 32, n_epochs: 2}\n"
         "trainer:\n  seed: 5\n  steps: " +
         std::to_string(steps) + "\n  n_envs: 2\n  eval_every: 0\n  checkpoint_every: 500\n  log_every: 0\n";
}

bool waitFor(const std::function<bool()>& done, int seconds = 30) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

std::string hostName() {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return host;
}

// A pid that surely names no process: a child that has exited and been reaped.
pid_t deadPid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return child;
}

TEST(RunLockCli, ASecondResumeOfALiveRunIsRefusedNamingPidAndHost) {
  ScratchDir dir;
  writeText(dir / "long.yaml", run(100000000));
  RobodojoProcess train({"train", "long.yaml", "--out", "run"}, dir.path());
  ASSERT_TRUE(waitFor([&] { return std::filesystem::exists(dir / "run" / "checkpoints" / "step_500.ckpt"); }));
  const std::string eventsBefore = readText(dir / "run" / "events.jsonl");

  // Refused before anything is read or rolled back: exit 2, one line naming the holder.
  const ProcessResult second = runRobodojo({"train", "--resume", "run"}, dir.path());
  EXPECT_EQ(second.exitCode, 2) << second.out << second.err;
  EXPECT_NE(second.err.find("process " + std::to_string(train.pid()) + " on host " + hostName()), std::string::npos)
      << second.err;
  EXPECT_NE(second.err.find("run.lock"), std::string::npos) << second.err;
  EXPECT_EQ(readText(dir / "run" / "events.jsonl").find("resume_from_checkpoint"), std::string::npos);
  EXPECT_EQ(readText(dir / "run" / "events.jsonl").rfind(eventsBefore, 0), 0u);

  // The first process trains on undisturbed and stops cleanly.
  train.kill(SIGINT);
  const ProcessResult stopped = train.wait();
  EXPECT_EQ(stopped.exitCode, 130) << stopped.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "run.lock"));
}

TEST(RunLockCli, TheStaleLockOfAKilledProcessIsTakenOverWithAMessage) {
  ScratchDir dir;
  writeText(dir / "long.yaml", run(100000000));
  RobodojoProcess train({"train", "long.yaml", "--out", "run"}, dir.path());
  ASSERT_TRUE(waitFor([&] { return std::filesystem::exists(dir / "run" / "checkpoints" / "step_500.ckpt"); }));
  const pid_t killedPid = train.pid();
  train.kill(SIGKILL);
  EXPECT_EQ(train.wait().signal, SIGKILL);
  ASSERT_NE(readText(dir / "run" / "run.lock").find(std::to_string(killedPid)), std::string::npos);

  // kill -9 left run.lock behind; the resume sees its process gone and takes the run.
  const ProcessResult resumed = runRobodojo({"train", "--resume", "run", "--steps", "1500"}, dir.path());
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("took over the stale run.lock of process " + std::to_string(killedPid) + " on host " +
                             hostName()),
            std::string::npos)
      << resumed.out;
  EXPECT_NE(readText(dir / "run" / "events.jsonl").find("\"stale_lock\":{\"pid\":" + std::to_string(killedPid)),
            std::string::npos);
  EXPECT_NE(readText(dir / "run" / "summary.json").find("\"status\":\"finished\""), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "run.lock"));

  // A lock file naming a dead process (written by hand, no flock) is taken over the same way.
  const pid_t dead = deadPid();
  writeText(dir / "run" / "run.lock", std::to_string(dead) + "\n" + hostName() + "\n");
  const ProcessResult again = runRobodojo({"train", "--resume", "run", "--steps", "2000"}, dir.path());
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_NE(again.out.find("took over the stale run.lock of process " + std::to_string(dead)), std::string::npos)
      << again.out;
}

}  // namespace
}  // namespace dojo::cli_test
