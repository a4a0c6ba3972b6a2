// §3.5 the symmetry correspondence matrix (SCM): node-pair dissimilarities transferred to the samples
// through the neighbourhoods η_p and Eq. 3, then a Gaussian kernel. Stored sparse: a point pair with no
// relevant node pair has infinite dissimilarity, i.e. C_ij = 0, a structural zero.
#pragma once

#include "symskel/core/electors.h"
#include "symskel/core/progress.h"
#include "symskel/core/types.h"
#include "symskel/core/voting.h"

#include <Eigen/Sparse>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace symskel::core {

/// How the neighbourhood η_p of a skeleton node is formed (§3.5: "k sample points using kNN search").
enum class Neighbourhood {
  Mapped,  ///< samples whose associated node is p or a skeleton neighbour of p (default: covers every
           ///< sample; measured pr 0.60 vs 0.35 for kNN, docs/calibration.md)
  Knn,     ///< the k samples nearest to node p (the paper's literal reading)
};

/// Which node pairs Γ_ij is drawn from.
enum class ScmPairSource {
  Symmetric,  ///< the voted symmetric node pairs P_node (Algorithm 1: BuildSymCorrMat(P_node)); default
  Electors,   ///< all elector node pairs Π_e (the definition of Γ_ij in §3.5)
};

/// How Eq. 3 blends the dissimilarities of the relevant node pairs.
enum class Blending {
  NormalisedMean,  ///< Σ w·D / Σ w, w = (1 − d̃ / (2·d̃max))² (default; see scm.cpp)
  Paper,           ///< Σ w·D with w = (1 − d̃/d̃max)² as printed (the farthest pair gets weight 0)
};

struct ScmOptions {
  Neighbourhood neighbourhood = Neighbourhood::Mapped;
  int k = 10;  ///< k of the kNN neighbourhood (paper: silent; 10 measured best of 5–40)
  ScmPairSource pairSource = ScmPairSource::Symmetric;
  Blending blending = Blending::NormalisedMean;
  /// Gaussian kernel width as a fraction of D_max (paper: σ = 0.01). With the normalised blending 0.01 zeroes
  /// every entry; 0.3 measured to work (docs/calibration.md).
  double sigma = 0.3;
  /// Beyond the paper: add {n, n} for the axis nodes found by voting, so self-symmetric regions can form.
  bool axisPairs = true;
  /// The reference path (what the paper did): evaluate Eq. 3 for every one of the M² point pairs into a dense
  /// #M by #M matrix, then keep its non-zeros. Same entries as the sparse assembly (tests/core/
  /// dense_reference_test.cpp), O(M²) time and 8·M² bytes; for `symskel bench`'s side-by-side comparison.
  bool dense = false;
  /// Beyond the paper (scale): the SCM, and so the spectral analysis, covers only the first `maxSamples` samples
  /// (farthest point samples are kept in pick order, so these are themselves a farthest point sampling of that
  /// many); every later sample takes the cluster and SFE row of its nearest core sample on its own or an adjacent
  /// node (nearestCoreSamples, regions.h; applied by the pipeline's spectral stage).
  /// 0: all samples, as the paper. 10,000: the SCM has O(M²/N) non-zeros and its eigenproblem grows faster
  /// still, so that a few tens of thousands of samples of a large cloud already cost minutes and gigabytes
  /// (docs/cli.md: Large inputs), while below the bound nothing changes.
  int maxSamples = 10000;
  friend bool operator==(const ScmOptions&, const ScmOptions&) = default;
};

/// The samples the SCM spans among `samples`: min(samples, maxSamples), or all of them if maxSamples is 0.
[[nodiscard]] inline std::size_t scmSpan(std::size_t samples, const ScmOptions& options) {
  return options.maxSamples > 0 ? std::min(samples, static_cast<std::size_t>(options.maxSamples)) : samples;
}

/// An Eigen::SparseMatrix<double> that moves. Eigen 3.4's has neither a move constructor nor a move assignment,
/// so moving one copies it, and the pipeline's `make_shared<ScmResult>(buildScm(...))` copied every SCM once more.
class MovableSparseMatrix : public Eigen::SparseMatrix<double> {
 public:
  using Base = Eigen::SparseMatrix<double>;
  using Base::Base;
  MovableSparseMatrix() = default;
  MovableSparseMatrix(const MovableSparseMatrix&) = default;
  /// Not noexcept: the empty matrix it starts from allocates its one outer index (Eigen).
  MovableSparseMatrix(MovableSparseMatrix&& other) { swap(other); }
  ~MovableSparseMatrix() = default;
  MovableSparseMatrix& operator=(const MovableSparseMatrix&) = default;
  MovableSparseMatrix& operator=(MovableSparseMatrix&& other) noexcept {
    swap(other);
    return *this;
  }
  /// Any sparse expression, as Eigen::SparseMatrix's own assignment.
  template <class Other>
  MovableSparseMatrix& operator=(const Other& other) {
    Base::operator=(other);
    return *this;
  }
};

struct ScmResult {
  /// #K by #K symmetric, C_ij in (0, 1]; diagonal stored as 1. K = min(M, maxSamples), or M if maxSamples is 0.
  MovableSparseMatrix matrix;
  /// Node-pair dissimilarity D_{n_p,n_q} = min over electors containing the pair of D_E, for every node pair
  /// used (axis pairs: the median over the symmetric pairs).
  std::vector<std::pair<NodePair, double>> nodePairDissimilarity;
  double maxDissimilarity = 0;  ///< D_max over the point pairs
  std::size_t nonZeros = 0;     ///< off-diagonal stored entries
  int coveredSamples = 0;       ///< samples with at least one off-diagonal entry
  Status status = Status::Ok;
};

/// The most (node pair, sample, sample) visits the SCM may make: Σ |η_p|·|η_q| over the symmetric node pairs and
/// axis nodes (§3.5), counted before it is built. Default neighbourhoods visit a few 10⁴ to 10⁶; a kNN
/// neighbourhood as large as all the samples (scm.k = 100000 on 6,034 samples) 1.3·10⁹, a minute and gigabytes.
inline constexpr double kMaxScmVisits = 2e8;

/// `samples`: #M sample positions; `sampleNode`: #M each sample's associated node; `skeleton`: the refined
/// skeleton the node indices refer to. Throws ParameterError naming scm.k when the visits would exceed
/// kMaxScmVisits, or when the entries they may make (at most the visits, and M(M−1)/2) would need more than
/// `memoryLimit` bytes (0: no limit).
[[nodiscard]] ScmResult buildScm(const std::vector<Vec3>& samples, const std::vector<int>& sampleNode,
                                 const Skeleton& skeleton, const ElectorResult& electors, const VoteResult& votes,
                                 const ScmOptions& options, ProgressSink* sink = nullptr,
                                 std::uint64_t memoryLimit = 0);

}  // namespace symskel::core
