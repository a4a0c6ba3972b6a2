// Issue 25's point 7 against the real binary: one run's outputs (the result and its labels) committed as one,
// under SIGTERM, Ctrl-C, a concurrent run on the same outputs and a killed run's temporaries.
#include "hardening.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;  // for posix_spawn

namespace symskel::cli::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

// ---- 7. one run's outputs as one commit -------------------------------------------------------------------

/// Starts `symskel ARGUMENTS...` (output discarded) and returns its pid.
pid_t startSymskel(const std::vector<std::string>& arguments) {
  std::vector<std::string> words = {SYMSKEL_CLI_PATH};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  // The signals the tests send with their default action, as from a terminal: a test runner started in the
  // background (`ctest &`) passes SIGINT on ignored, and SymSkel rightly keeps an ignored signal ignored.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;
  sigemptyset(&defaults);
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&defaults, signal);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, SYMSKEL_CLI_PATH, &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  return failed == 0 ? pid : -1;
}

std::vector<std::string> temporariesIn(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    // Not the probe of the output folder at the start (writeAccessProblem): a temporary of the writing itself.
    if (name.find(".tmp-") != std::string::npos && !name.ends_with("-probe")) names.push_back(name);
  }
  return names;
}

/// The run id the result JSON names, and whether the labels PLY carries the same one.
bool resultAndLabelsAgree(const fs::path& result, const fs::path& labels) {
  const nlohmann::json root = nlohmann::json::parse(readText(result));
  const std::string run = root.at("outputs").at("run").get<std::string>();
  return readText(labels).substr(0, 400).find("comment symskel run " + run + "\n") != std::string::npos;
}

/// Sends `signal` to detect runs while they write their outputs, and checks what is left: either the old outputs or
/// all new ones, never a mix, never a temporary, and the run ended by the signal (not a success that ignored it).
void interruptWhileWriting(const ScratchDir& scratch, int signal) {
  const fs::path cloud = largeCloud(scratch.path(), 300000);
  const fs::path result = scratch / "r.json";
  const fs::path labels = scratch / "l.ply";
  const std::vector<std::string> arguments = {
      "detect", "--cloud",       cloud.string(), "--skeleton",    (samplesDir() / "elephant.tgf").string(),
      "--out",  result.string(), "--labels",     labels.string(), "--quiet"};
  ASSERT_EQ(runSymskel(arguments, scratch).exitCode, 0);
  ASSERT_TRUE(resultAndLabelsAgree(result, labels));
  // The signal while the labels are written (any temporary), or once the result JSON is staged too (its
  // temporary: the commit follows at once, and the signal may land in it, which then waits for its end).
  int caught = 0;
  for (int attempt = 0; attempt < 8 && caught < 5; ++attempt) {
    const bool atCommit = attempt % 2 == 1;
    const pid_t pid = startSymskel(arguments);
    ASSERT_GT(pid, 0);
    int status = 0;
    bool signalled = false;
    bool mustEndBySignal = false;
    while (::waitpid(pid, &status, WNOHANG) == 0) {
      const std::vector<std::string> names = temporariesIn(scratch.path());
      const bool resultStaged = std::any_of(names.begin(), names.end(),
                                            [](const std::string& name) { return name.starts_with(".r.json.tmp-"); });
      if (atCommit ? resultStaged : !names.empty()) {
        ::kill(pid, signal);
        signalled = true;
        // With only the labels staged, the result JSON is still to be written: the run cannot have ended first.
        mustEndBySignal = !resultStaged;
        ::waitpid(pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    EXPECT_TRUE(temporariesIn(scratch.path()).empty()) << "attempt " << attempt;
    EXPECT_TRUE(resultAndLabelsAgree(result, labels)) << "attempt " << attempt;
    if (!signalled) continue;
    const bool bySignal = WIFSIGNALED(status) && WTERMSIG(status) == signal;
    if (bySignal) ++caught;
    if (mustEndBySignal) {
      EXPECT_TRUE(bySignal) << "attempt " << attempt << ": the run ended with status " << status
                            << " instead of by the signal";
    }
  }
  EXPECT_GE(caught, 1) << "no run was caught while writing its outputs";
}

TEST_F(CliHardening, SigtermWhileWritingLeavesTheOldOutputsAndNoTemporaries) {
  interruptWhileWriting(m_scratch, SIGTERM);
}

TEST_F(CliHardening, CtrlCWhileWritingEndsTheRunLikeSigterm) {
  // Ctrl-C while computing cancels (exit 130); once the outputs are being written it was a flag no one read, and
  // the run went on to exit 0.
  interruptWhileWriting(m_scratch, SIGINT);
}

TEST_F(CliHardening, ConcurrentRunsOnTheSameOutputsEndWithOneRunsFiles) {
  const fs::path cloud = largeCloud(m_scratch.path(), 200000);
  const fs::path result = m_scratch / "r.json";
  const fs::path labels = m_scratch / "l.ply";
  const std::vector<std::string> arguments = {
      "detect", "--cloud",       cloud.string(), "--skeleton",    (samplesDir() / "elephant.tgf").string(),
      "--out",  result.string(), "--labels",     labels.string(), "--quiet"};
  for (int round = 0; round < 3; ++round) {
    const pid_t a = startSymskel(arguments);
    const pid_t b = startSymskel(arguments);
    ASSERT_GT(a, 0);
    ASSERT_GT(b, 0);
    int status = 0;
    ::waitpid(a, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    ::waitpid(b, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    EXPECT_TRUE(resultAndLabelsAgree(result, labels)) << "round " << round;
  }
  EXPECT_TRUE(temporariesIn(m_scratch.path()).empty());
}

TEST_F(CliHardening, TemporariesOfAKilledRunAreRemovedByTheNextWrite) {
  // A pid that no longer runs: a child that has exited and been waited for.
  const pid_t gone = startSymskel({"version"});
  ASSERT_GT(gone, 0);
  int status = 0;
  ::waitpid(gone, &status, 0);
  const fs::path stale = m_scratch / (".r.json.tmp-" + std::to_string(gone) + "-12345");
  const fs::path fresh = m_scratch / (".r.json.tmp-" + std::to_string(gone) + "-67890");
  const fs::path alive = m_scratch / (".r.json.tmp-" + std::to_string(::getpid()) + "-1");
  const fs::path other = m_scratch / ".r.json.tmp-notmine";
  for (const fs::path& file : {stale, fresh, alive, other}) writeText(file, "partial");
  const auto hourAgo = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (const fs::path& file : {stale, alive, other}) fs::last_write_time(file, hourAgo);
  ASSERT_EQ(detect({"--skeleton", kSkeleton.string(), "--out", out()}).exitCode, 0);
  EXPECT_FALSE(fs::exists(stale)) << "a dead run's old temporary is removed";
  EXPECT_TRUE(fs::exists(fresh)) << "one written in the last minute is kept";
  EXPECT_TRUE(fs::exists(alive)) << "a running process's is kept";
  EXPECT_TRUE(fs::exists(other)) << "a file SymSkel did not name is kept";
}

TEST_F(CliHardening, TheResultNamesItsLabelsAndLabelsMustBePly) {
  const fs::path labels = m_scratch / "l.ply";
  ASSERT_EQ(detect({"--skeleton", kSkeleton.string(), "--out", out(), "--labels", labels.string()}).exitCode, 0);
  const nlohmann::json root = nlohmann::json::parse(readText(m_scratch / "r.json"));
  EXPECT_EQ(root.at("outputs").at("labels"), labels.string());
  EXPECT_TRUE(resultAndLabelsAgree(m_scratch / "r.json", labels));
  fs::remove(m_scratch / "r.json");
  const RunResult xyz =
      detect({"--skeleton", kSkeleton.string(), "--out", out(), "--labels", (m_scratch / "l.xyz").string()});
  expectOneLineError(xyz, 2, "l.xyz: the labelled cloud is a PLY");
  EXPECT_FALSE(fs::exists(m_scratch / "r.json"));
}

}  // namespace
}  // namespace symskel::cli::test
