#include "symskel/core/memory.h"

#include "symskel/core/error.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace symskel::core {

namespace {

std::uint64_t squared(std::size_t n) { return static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(n); }

// The linear parts of the detection (see the header for where the constants come from).
constexpr std::uint64_t kFixed = 16ull << 20;
constexpr std::uint64_t kPerPoint = 110;

}  // namespace

LanczosSize sfeLanczosSize(std::uint64_t rows, int eigenpairs) {
  LanczosSize size;
  size.wanted = std::min<std::uint64_t>(static_cast<std::uint64_t>(std::max(eigenpairs, 1)) + 4, rows);
  size.subspace = std::min<std::uint64_t>(rows, std::max<std::uint64_t>(2 * size.wanted + 1, 40));
  return size;
}

std::uint64_t estimateExtractionMemory(std::size_t points, std::size_t contracted) {
  return kFixed + kPerPoint * points + kExtractionBytesPerPoint * static_cast<std::uint64_t>(contracted);
}

MemoryEstimate estimateDetectionMemory(std::size_t nodes, std::size_t samples, const Params& params,
                                       std::size_t points) {
  MemoryEstimate estimate;
  // Geodesics (double) and votes (double): 8 N² each; candidates and Similarity survivors: C(N, 2) NodePairs of
  // 8 bytes, 4 N² each at most.
  estimate.skeletonBytes = squared(nodes) * (8 + 8 + 4 + 4);
  std::uint64_t perSamplePair = 0;
  if (params.scm.dense) perSamplePair += 16;       // the dense dissimilarities and the dense SCM
  if (params.spectral.dense) perSamplePair += 24;  // the solver's matrix, its workspace and the eigenvectors
  // The SCM and the spectral analysis cover at most scm.max_samples of them.
  const std::size_t covered = scmSpan(samples, params.scm);
  estimate.sampleBytes = squared(covered) * perSamplePair;
  // The sparse eigensolver (§3.6): restarted Lanczos on `covered` rows (sfeLanczosSize). Its basis and the
  // basis rotated at a restart (2 × rows × subspace), the projected matrix and its QR factor (2 × subspace²),
  // the eigenvectors returned and their copy in the SFE (2 × rows × (n + 4)), doubles.
  if (!params.spectral.dense && covered > 0) {
    const std::uint64_t rows = covered;
    const auto [wanted, subspace] = sfeLanczosSize(rows, params.spectral.eigenpairs);
    estimate.spectralBytes = 8 * (2 * rows * subspace + 2 * subspace * subspace + 2 * rows * wanted);
  }
  // The linear parts (see the header for where the constants come from).
  constexpr std::uint64_t kPerFirstSample = 1500;
  constexpr std::uint64_t kPerFurtherSample = 700;
  constexpr std::size_t kFirstSamples = 100000;
  if (points > 0) {
    estimate.pointBytes = kFixed + kPerPoint * points;
    const std::size_t first = std::min(samples, kFirstSamples);
    estimate.sampledBytes = kPerFirstSample * first + kPerFurtherSample * (samples - first);
  }
  return estimate;
}

void zeroInParallel(void* data, std::size_t bytes) {
  constexpr std::size_t kChunk = 64 * 1024;  // 16 pages: small enough to share, large enough to amortise the loop
  auto* begin = static_cast<unsigned char*>(data);
  const auto chunks = static_cast<std::int64_t>((bytes + kChunk - 1) / kChunk);
#pragma omp parallel for schedule(static) if (chunks > 4)
  for (std::int64_t c = 0; c < chunks; ++c) {
    const std::size_t offset = static_cast<std::size_t>(c) * kChunk;
    std::memset(begin + offset, 0, std::min(kChunk, bytes - offset));
  }
}

void adviseHugePages(const void* data, std::size_t bytes) {
#if defined(__linux__)
  constexpr std::size_t kWorthIt = std::size_t{4} << 20;  // two huge pages: below that there are few faults to save
  if (data == nullptr || bytes < kWorthIt) return;
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / page * page;
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

std::string formatBytes(std::uint64_t bytes) {
  static constexpr std::array<const char*, 5> kUnits = {"bytes", "kB", "MB", "GB", "TB"};
  double value = static_cast<double>(bytes);
  std::size_t unit = 0;
  while (value >= 1024 && unit + 1 < kUnits.size()) {
    value /= 1024;
    ++unit;
  }
  std::array<char, 32> text{};
  if (unit == 0) {
    std::snprintf(text.data(), text.size(), "%llu bytes", static_cast<unsigned long long>(bytes));
  } else {
    std::snprintf(text.data(), text.size(), value < 10 ? "%.1f %s" : "%.0f %s", value, kUnits[unit]);
  }
  return text.data();
}

std::string availableText(std::uint64_t limit) {
  if (limit == kNoMemoryLeft) {
    return "none left under the process's limits (ulimit -v less its size and some 72 MB a thread, the cgroup's "
           "memory.max, $SYMSKEL_MEMORY_LIMIT or the free memory)";
  }
  return formatBytes(limit) + " available";
}

void checkDetectionMemory(const MemoryEstimate& estimate, std::uint64_t limit, std::size_t nodes, bool refined,
                          std::size_t samples, const std::string& skeletonName, std::size_t points,
                          const std::string& cloudName) {
  if (limit == 0 || estimate.total() <= limit) return;
  const std::string need =
      "the detection needs about " + formatBytes(estimate.total()) + " of memory, " + availableText(limit);
  // Named: the skeleton when its N² arrays are the largest part; else the dense reference when it outweighs the
  // linear per-sample part (it is the one to turn off); else the samples or the cloud, whichever costs more.
  const bool skeletonLargest = estimate.skeletonBytes >= std::max({estimate.sampleBytes, estimate.pointBytes,
                                                                   estimate.sampledBytes, estimate.spectralBytes});
  if (skeletonLargest) {
    throw InputError(skeletonName + ": the skeleton has " + std::to_string(nodes) + " nodes" +
                     (refined ? "" : " (refinement only adds more)") + ": " + need +
                     " (N×N geodesic distances, candidate pairs and votes, §3.1–3.4); use a skeleton with fewer "
                     "nodes, refine.decimate=true or a larger refine.spacing (the bundled elephant's has 191 after "
                     "refinement)");
  }
  if (estimate.spectralBytes > std::max({estimate.sampleBytes, estimate.pointBytes, estimate.sampledBytes})) {
    throw ParameterError("spectral.eigenpairs: " + need + " (the sparse eigensolver's subspace, which grows with " +
                         "the eigenpairs times the " + std::to_string(samples) +
                         " samples, §3.6); use fewer eigenpairs or samples");
  }
  if (estimate.sampleBytes == 0 || estimate.sampleBytes < estimate.sampledBytes) {
    if (estimate.sampledBytes >= estimate.pointBytes) {
      throw ParameterError("sampling.count: " + std::to_string(samples) + " samples: " + need +
                           " (the sampling, the point map and the spectral rows grow with it); use fewer samples");
    }
    throw InputError(cloudName + ": " + std::to_string(points) + " points: " + need +
                     " (the cloud, its search trees and per-point maps); use a subsampled cloud");
  }
  throw ParameterError("sampling.count: " + std::to_string(samples) + " samples with the dense reference (" +
                       "scm.dense, spectral.dense): " + need + " (M×M matrices); use fewer samples or the sparse path");
}

}  // namespace symskel::core
