// What the detection's largest arrays cost, so that an input too large for the machine is refused with a message
// before the allocation (on Linux an allocation larger than the free memory usually succeeds and the process is
// killed later, when the pages are touched, without a word).
#pragma once

#include "symskel/core/params.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace symskel::core {

/// The most samples the dense reference (`scm.dense`, `spectral.dense`) may cover: its eigensolver grows with the
/// cube of the count and runs for minutes beyond this whatever memory there is (docs/cli.md: Limits). The pipeline
/// refuses more with a ParameterError.
inline constexpr std::size_t kMaxDenseSamples = 4000;

/// What the completion (§4.6) needs besides the detection, per point of the cloud, at most: every point carried
/// over (a hole that covers the shape), the ICP's moved copy and correspondences, and the completed cloud written.
/// Measured 122 bytes a point on 1M points with every point carried (docs/cli.md: Large inputs and memory).
inline constexpr std::uint64_t kCompletionBytesPerPoint = 130;

/// What the skeleton extraction needs per point it contracts (at most skeleton.max_points of the cloud): the
/// 1-rings, the Laplacian's normal matrix and its LDLᵀ factor, the thinning, and the candidates' detections on
/// those points; besides 16 MB and 110 bytes a point of the cloud. The factor fills in faster than the points
/// grow: measured 1.8 kB a point at 6,000 points, 2.0 at 10,000, 2.4 at 20,000 and 3.2 at 30,000 (the default
/// skeleton.max_points; docs/cli.md: Large inputs and memory).
inline constexpr std::uint64_t kExtractionBytesPerPoint = 3300;

/// The most work the sparse eigensolver of the SFE (§3.6) may be given: the samples the SCM covers times the
/// square of its Lanczos subspace, max(2 (spectral.eigenpairs + 4) + 1, 40). A restart costs about that many
/// operations: at the default 20 eigenpairs any sample count up to 10⁶ stays below it, 500 eigenpairs of 2,000
/// samples are 2·10⁹ (under a second), of 6,000 samples 6·10⁹ (minutes). The pipeline refuses more with a
/// ParameterError naming spectral.eigenpairs.
inline constexpr double kMaxEigenWork = 3e9;

struct MemoryEstimate {
  std::uint64_t skeletonBytes = 0;  ///< the arrays over node pairs (grow with N²)
  std::uint64_t sampleBytes = 0;    ///< the arrays over sample pairs of the dense reference (grow with M²)
  std::uint64_t pointBytes = 0;     ///< what grows with the cloud's point count: the cloud, kd-trees, per-point maps
  std::uint64_t sampledBytes = 0;   ///< what grows with the sample count: sampling, point map, SFE rows, result
  std::uint64_t spectralBytes = 0;  ///< the sparse eigensolver's subspace (grows with samples × eigenpairs)
  [[nodiscard]] std::uint64_t total() const {
    return skeletonBytes + sampleBytes + pointBytes + sampledBytes + spectralBytes;
  }
};

/// The detection's N×N and M×M arrays for a refined skeleton of `nodes` nodes and `samples` samples, in bytes:
/// the geodesic distances between nodes (§3.1, 8 N²), the candidate node pairs and the Similarity filter's
/// survivors (§3.3, up to 4 N² each: C(N, 2) pairs of two ints), the vote matrix (§3.4, 8 N²), and with the dense
/// reference (`scm.dense`, `spectral.dense`) the M×M dissimilarities and SCM (16 M²) and the dense eigensolver's
/// copy and eigenvectors (24 M²). Besides, what grows linearly, for a cloud of `points` points, from the peak
/// resident size of `symskel detect` over clouds of 0.25–1 M points and 2,000 samples up to every point a
/// sample (docs/results.md): a fixed part, bytes per point (the cloud, its kd-tree, the point -> node map and the
/// per-point labels) and bytes per sample, more for the first 100,000 (the SCM's neighbourhoods, the spectral
/// rows and the result JSON) than for the rest. An upper bound on those runs, by at most a third. And the sparse
/// eigensolver's Lanczos subspace, which with the default 20 eigenpairs is small but grows with the eigenpairs
/// asked (`spectral.eigenpairs`, up to 500) times the samples the SCM covers.
[[nodiscard]] MemoryEstimate estimateDetectionMemory(std::size_t nodes, std::size_t samples, const Params& params,
                                                     std::size_t points = 0);

/// Sets `bytes` bytes at `data` to zero, the threads sharing the work. For an array just allocated that is its
/// first touch, whose page faults are expensive on virtual machines; an array that one thread then fills at random
/// (the SCM's transposed half) would pay them serially.
void zeroInParallel(void* data, std::size_t bytes);

/// The sparse SFE eigensolver's sizes (§3.6, as core/src/spectral.cpp calls Spectra): over `rows` covered
/// samples, `wanted` = min(eigenpairs + 4, rows) eigenpairs (the tie look-ahead) in a Lanczos subspace of
/// min(rows, max(2 wanted + 1, 40)) vectors.
struct LanczosSize {
  std::uint64_t wanted = 0;
  std::uint64_t subspace = 0;
};
[[nodiscard]] LanczosSize sfeLanczosSize(std::uint64_t rows, int eigenpairs);

/// The skeleton extraction's memory for a cloud of `points` points of which it contracts `contracted`: the
/// detection's fixed and per-point parts (estimateDetectionMemory) and kExtractionBytesPerPoint a contracted point.
[[nodiscard]] std::uint64_t estimateExtractionMemory(std::size_t points, std::size_t contracted);

/// Asks the kernel to back the `bytes` bytes at `data` with huge pages (Linux: madvise MADV_HUGEPAGE on the whole
/// pages inside; elsewhere, or below 4 MB, nothing). Call it on an array of many MB after reserving it and before
/// its first touch: on virtual machines a page fault costs microseconds, and 4 kB pages made the faults most of
/// the time of reading a large cloud. A hint only: the memory is the same and failures are ignored.
void adviseHugePages(const void* data, std::size_t bytes);

/// "1.5 GB", "820 MB", "12 kB" (powers of 1024, one decimal below 10), for messages.
[[nodiscard]] std::string formatBytes(std::uint64_t bytes);

/// The memory limit that stands for "none left" (a limit of 0 means no limit): what a process gets whose limits
/// leave it nothing, e.g. `ulimit -v` below its own size and its threads' reserves, or a full cgroup.
inline constexpr std::uint64_t kNoMemoryLeft = 1;

/// "820 MB available", or for kNoMemoryLeft "none left under the process's limits (...)", for messages.
[[nodiscard]] std::string availableText(std::uint64_t limit);

/// Throws when `estimate` exceeds `limit` bytes (0: no limit). The message names what is too large and what
/// to change: the skeleton's node count (InputError, prefixed with `skeletonName`) when the N² arrays are the
/// largest part, the cloud's point count (InputError, prefixed with `cloudName`) when the per-point part is, the
/// eigenpairs when the eigensolver's subspace is, otherwise the sample count or the dense reference
/// (ParameterError). `refined`: `nodes` is the refined
/// skeleton's count (false: the input's, a lower bound).
void checkDetectionMemory(const MemoryEstimate& estimate, std::uint64_t limit, std::size_t nodes, bool refined,
                          std::size_t samples, const std::string& skeletonName, std::size_t points = 0,
                          const std::string& cloudName = "cloud");

}  // namespace symskel::core
