// The memory helpers: the estimate's refusal message is covered by the CLI tests; here what they compute.
#include "symskel/core/memory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace symskel::core {
namespace {

TEST(Memory, ZeroInParallelClearsExactlyTheRangeAtAnyLengthAndOffset) {
  // Lengths around the 64 kB chunk the threads share, and below the size the threads start at; an odd offset.
  for (const std::size_t bytes : {std::size_t{0}, std::size_t{1}, std::size_t{65535}, std::size_t{65537},
                                  std::size_t{5 * 65536 + 3}, std::size_t{3 * 1024 * 1024 + 7}}) {
    std::vector<unsigned char> buffer(bytes + 2, 0xAB);
    zeroInParallel(buffer.data() + 1, bytes);
    EXPECT_EQ(buffer.front(), 0xAB) << bytes;
    EXPECT_EQ(buffer.back(), 0xAB) << bytes;
    EXPECT_TRUE(std::all_of(buffer.begin() + 1, buffer.end() - 1, [](unsigned char b) { return b == 0; })) << bytes;
  }
}

TEST(Memory, FormatBytesUsesPowersOf1024AndOneDecimalBelowTen) {
  EXPECT_EQ(formatBytes(512), "512 bytes");
  EXPECT_EQ(formatBytes(1536), "1.5 kB");
  EXPECT_EQ(formatBytes(820ull * 1024 * 1024), "820 MB");
  EXPECT_EQ(formatBytes(3ull * 1024 * 1024 * 1024 / 2), "1.5 GB");
}

}  // namespace
}  // namespace symskel::core
