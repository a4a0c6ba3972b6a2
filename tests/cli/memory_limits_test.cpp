// The memory limits of the process's own cgroup, through the real binary run inside a cgroup made for the test
// (skipped where this process may not make one: not root, no writable cgroup v1 memory hierarchy).
#include "cli_runner.h"

#include "symskel/io/memory_limit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace symskel::cli::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string fileText(const char* path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// A v1 memory cgroup inside this process's own, limited to `bytes`; removed when it goes (once empty).
class MemoryCgroup {
 public:
  explicit MemoryCgroup(std::uint64_t bytes) {
    const auto folders =
        io::memoryCgroupFolders(fileText("/proc/self/cgroup"), fileText("/proc/self/mountinfo"), false);
    if (folders.empty()) return;
    const fs::path folder = fs::path(folders.front()) / ("symskel-test-" + std::to_string(getpid()));
    std::error_code error;
    if (!fs::create_directory(folder, error) || error) return;
    m_folder = folder;
    std::ofstream limit(folder / "memory.limit_in_bytes");
    limit << bytes;
    limit.close();
    if (!limit) {
      fs::remove(folder, error);
      m_folder.reset();
    }
  }
  ~MemoryCgroup() {
    std::error_code error;
    if (m_folder) fs::remove(*m_folder, error);
  }
  MemoryCgroup(const MemoryCgroup&) = delete;
  MemoryCgroup& operator=(const MemoryCgroup&) = delete;

  [[nodiscard]] bool made() const { return m_folder.has_value(); }
  /// The shell command that moves the shell about to run symskel into the group.
  [[nodiscard]] std::string enter() const { return "echo $$ > '" + (*m_folder / "cgroup.procs").string() + "'"; }

 private:
  std::optional<fs::path> m_folder;
};

// A run in a group of 16 MB (the elephant's detection needs about 22 MB) is refused with a message naming the
// room left, not killed by the kernel (exit 137, no message, before the limit was read from the process's own
// group: the hierarchy's root was read, which had none); in a group of 512 MB it runs.
TEST(CliMemoryLimits, TheProcesssOwnCgroupLimitIsHonoured) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "a sanitizer build's binary needs more than 16 MB to start (its shadow memory and allocator)";
#endif
  const ScratchDir scratch;
  const std::vector<std::string> detect = {"detect", "--cloud", (samplesDir() / "elephant.obj").string(), "--out",
                                           (scratch / "r.json").string()};
  {
    const MemoryCgroup group(16u << 20);
    if (!group.made()) GTEST_SKIP() << "no cgroup v1 memory hierarchy this process may add a group to";
    const RunResult tight = runSymskelIn(group.enter(), detect, scratch, 60);
    expectOneLineError(tight, 3, "elephant.obj: 6034 points: the detection needs about");
    EXPECT_THAT(tight.err, HasSubstr("available"));
    EXPECT_FALSE(fs::exists(scratch / "r.json"));
  }
  const MemoryCgroup roomy(512u << 20);
  ASSERT_TRUE(roomy.made());
  const RunResult run = runSymskelIn(roomy.enter(), detect, scratch, 60);
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(fs::exists(scratch / "r.json"));
}

}  // namespace
}  // namespace symskel::cli::test
