// io/memory_limit.h: the memory available to the process and the readers' size check.
#include "symskel/io/memory_limit.h"

#include "io_test_support.h"
#include "symskel/core/error.h"
#include "symskel/io/cloud_io.h"
#include "symskel/testing/scoped_environment.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace symskel::io {
namespace {

constexpr std::uint64_t kKiB = 1024;

TEST(MemoryLimit, ParsesSizesWithUnits) {
  EXPECT_EQ(parseMemorySize("1000", "x"), 1000u);
  EXPECT_EQ(parseMemorySize("64k", "x"), 64 * kKiB);
  EXPECT_EQ(parseMemorySize("512M", "x"), 512 * kKiB * kKiB);
  EXPECT_EQ(parseMemorySize("4G", "x"), 4 * kKiB * kKiB * kKiB);
  EXPECT_EQ(parseMemorySize("1.5G", "x"), 3 * kKiB * kKiB * kKiB / 2);
  EXPECT_EQ(parseMemorySize(" 2GiB ", "x"), 2 * kKiB * kKiB * kKiB);
  EXPECT_EQ(parseMemorySize("3gb", "x"), 3 * kKiB * kKiB * kKiB);
  EXPECT_EQ(parseMemorySize("1T", "x"), kKiB * kKiB * kKiB * kKiB);
  for (const char* bad : {"", "G", "x", "-1G", "1X", "0", "nan", "1 G B"}) {
    try {
      (void)parseMemorySize(bad, "SYMSKEL_MEMORY_LIMIT");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const ParameterError& error) {
      EXPECT_EQ(std::string(error.what()).rfind("SYMSKEL_MEMORY_LIMIT: expected a memory size", 0), 0u) << error.what();
    }
  }
  // A size no machine has is said to be that, not a malformed size.
  try {
    (void)parseMemorySize("1e30", "SYMSKEL_MEMORY_LIMIT");
    ADD_FAILURE() << "accepted 1e30";
  } catch (const ParameterError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("SYMSKEL_MEMORY_LIMIT: 1e30 is more memory than any machine has", 0), 0u)
        << error.what();
  }
}

using symskel::testing::ScopedEnvironment;

TEST(MemoryLimit, AvailableMemoryIsKnownAndLoweredByTheEnvironment) {
  const std::uint64_t available = availableMemory();
  EXPECT_GT(available, 16 * kKiB * kKiB);  // Linux: MemAvailable
  {
    const ScopedEnvironment limit("SYMSKEL_MEMORY_LIMIT", "3M");
    EXPECT_EQ(availableMemory(), 3 * kKiB * kKiB);
  }
  {
    const ScopedEnvironment limit("SYMSKEL_MEMORY_LIMIT", "lots");
    EXPECT_THROW((void)availableMemory(), ParameterError);
  }
}

TEST(MemoryLimit, AFileTooLargeForTheLimitIsRefusedBeforeItIsRead) {
  testing::TempDir dir;
  std::string text;
  for (int i = 0; i < 1000; ++i) text += std::to_string(i) + " 0.5 0.25\n";
  const auto path = dir.write("line.xyz", text);
  CloudReadOptions options;
  options.memoryLimit = 4 * kKiB;  // the file is 12,890 bytes
  try {
    (void)readPointCloud(path, options);
    FAIL() << "no error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message, path.string() + ": loading this 13 kB file needs about 38 kB of memory, 4.0 kB available");
  }
  options.memoryLimit = 64 * kKiB;
  EXPECT_EQ(readPointCloud(path, options).size(), 1000u);
}

// The process's own memory cgroup and its ancestors, under the hierarchy's mount (this machine's layout: cgroup v1
// at /sys/fs/cgroup/memory, a group two levels down), and a container's namespaced v2 group mounted at its root.
TEST(MemoryLimit, FindsTheProcesssOwnCgroupAndItsAncestors) {
  const std::string groups = "9:name=systemd:/\n4:memory:/process_api/2a2a/symtest\n1:cpu:/\n0::/\n";
  const std::string mounts =
      "25 24 0:22 / /sys/fs/cgroup rw,nosuid - tmpfs tmpfs ro,mode=755\n"
      "30 25 0:27 / /sys/fs/cgroup/memory rw,relatime - cgroup cgroup rw,memory\n"
      "31 25 0:28 / /sys/fs/cgroup/cpu rw,relatime - cgroup cgroup rw,cpu\n"
      "33 25 0:30 / /sys/fs/cgroup/unified rw,relatime shared:9 - cgroup2 cgroup2 rw\n";
  EXPECT_EQ(memoryCgroupFolders(groups, mounts, false),
            (std::vector<std::string>{"/sys/fs/cgroup/memory/process_api/2a2a/symtest",
                                      "/sys/fs/cgroup/memory/process_api/2a2a", "/sys/fs/cgroup/memory/process_api",
                                      "/sys/fs/cgroup/memory"}));
  EXPECT_EQ(memoryCgroupFolders(groups, mounts, true), (std::vector<std::string>{"/sys/fs/cgroup/unified"}));
  // A v1 mount of a part of the hierarchy (its root field): the path below that part.
  const std::string bound = "40 25 0:27 /process_api /sys/fs/cgroup/memory rw - cgroup cgroup rw,memory,nosuid\n";
  EXPECT_EQ(memoryCgroupFolders(groups, bound, false),
            (std::vector<std::string>{"/sys/fs/cgroup/memory/2a2a/symtest", "/sys/fs/cgroup/memory/2a2a",
                                      "/sys/fs/cgroup/memory"}));
  // cgroup v2 only, the group a container's own: /proc/self/cgroup says "0::/" and the mount is its root.
  const std::string v2 = "29 23 0:26 / /sys/fs/cgroup rw,nosuid shared:4 - cgroup2 cgroup2 rw,nsdelegate\n";
  EXPECT_EQ(memoryCgroupFolders("0::/\n", v2, true), (std::vector<std::string>{"/sys/fs/cgroup"}));
  EXPECT_EQ(memoryCgroupFolders("0::/user.slice/app\n", v2, true),
            (std::vector<std::string>{"/sys/fs/cgroup/user.slice/app", "/sys/fs/cgroup/user.slice", "/sys/fs/cgroup"}));
  // mountinfo writes a space in a path as \040 (/proc/self/cgroup as it is).
  const std::string spaced = "41 25 0:27 /job\\04042 /mnt/cg\\040mem rw - cgroup cgroup rw,memory\n";
  EXPECT_EQ(memoryCgroupFolders("4:memory:/job 42/step\n", spaced, false),
            (std::vector<std::string>{"/mnt/cg mem/step", "/mnt/cg mem"}));
  // Nothing to find: no memory controller, no mount of it, an unreadable file.
  EXPECT_TRUE(memoryCgroupFolders("1:cpu:/\n", mounts, false).empty());
  EXPECT_TRUE(memoryCgroupFolders(groups, "", false).empty());
  EXPECT_TRUE(memoryCgroupFolders("", mounts, true).empty());
}

}  // namespace
}  // namespace symskel::io
