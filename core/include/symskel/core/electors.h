// §3.3 selection of symmetry electors: the cascade Similarity → Branch → Distance-Profile → Symmetry-Support
// (Algorithm 2), and each elector's intrinsic deviation (Eq. 2).
#pragma once

#include "symskel/core/node_features.h"
#include "symskel/core/progress.h"
#include "symskel/core/skeleton_graph.h"
#include "symskel/core/types.h"

#include <Eigen/Core>

#include <vector>

namespace symskel::core {

using PairList = std::vector<NodePair>;

/// Every unordered pair {i, j}, i < j, of N nodes: C(N, 2) candidates.
[[nodiscard]] PairList allNodePairs(int nodeCount);

struct SimilarityOptions {
  bool enabled = true;
  double threshold = 0.05;  ///< §3.3.1: |SDF_i − SDF_j| < threshold · SDFmax (paper: 0.05)
  friend bool operator==(const SimilarityOptions&, const SimilarityOptions&) = default;
};

struct BranchOptions {
  bool enabled = true;  ///< §3.3.2: drop pairs whose two nodes lie on one branch
  friend bool operator==(const BranchOptions&, const BranchOptions&) = default;
};

struct ProfileOptions {
  bool enabled = true;
  double threshold = 0.1;  ///< §3.3.3: ‖profile_i − profile_j‖₂ < threshold · max difference (paper: 0.1)
  friend bool operator==(const ProfileOptions&, const ProfileOptions&) = default;
};

/// Which node pairs a candidate's Symmetry-Support is counted among (§3.3.4 is silent).
enum class SupportDomain {
  Survivors,  ///< the pairs that passed the first three filters (default: measured np 0.93 vs 0.65, see notes)
  AllPairs,   ///< all C(N, 2) node pairs (the paper's literal reading)
};

/// How the pair distance in Eq. 2 is formed.
enum class DeviationForm {
  Absolute,  ///< max{|d_S(p,s) − d_S(q,t)|, |d_S(p,t) − d_S(q,s)|} (default: a deviation must be ≥ 0)
  Signed,    ///< the formula as printed, without absolute values (gives negative deviations)
};

struct SupportOptions {
  bool enabled = true;
  /// §3.3.4: a pair passes with more than fraction · C(N, 2) supporting pairs (paper: p_d = 0.01% = 1e-4).
  double fraction = 1e-4;
  /// ε for the equalities of Eq. 1, in units of the node spacing h (paper: silent). 0.25 h keeps ε "well
  /// under the node spacing", which matters when counting over all pairs (docs/results.md: where SymSkel departs).
  double tolerance = 0.25;
  SupportDomain domain = SupportDomain::Survivors;
  DeviationForm deviation = DeviationForm::Absolute;
  friend bool operator==(const SupportOptions&, const SupportOptions&) = default;
};

[[nodiscard]] PairList similarityFilter(const PairList& pairs, const NodeFeatures& features,
                                        const SimilarityOptions& options);
[[nodiscard]] PairList branchFilter(const PairList& pairs, const SkeletonTopology& topology,
                                    const BranchOptions& options);
[[nodiscard]] PairList profileFilter(const PairList& pairs, const NodeFeatures& features,
                                     const ProfileOptions& options);

/// True if {p,q} and {s,t} satisfy Eq. 1 within `epsilon` (in either orientation of {s,t}, which is the same
/// test).
[[nodiscard]] bool supportsEachOther(const Eigen::MatrixXd& geodesics, NodePair pq, NodePair st, double epsilon);

/// d({p,q},{s,t}) of Eq. 2.
[[nodiscard]] double pairDistance(const Eigen::MatrixXd& geodesics, NodePair pq, NodePair st, DeviationForm form);

struct Elector {
  NodePair seed;                ///< the node pair that passed all four filters
  std::vector<NodePair> pairs;  ///< seed first, then its supporting pairs Σ (E = {seed} ∪ Σ)
  double deviation = 0;         ///< D_E of Eq. 2
};

struct ElectorResult {
  PairList survivors;             ///< pairs that passed the Symmetry-Support filter (the electors' seeds)
  std::vector<Elector> electors;  ///< one per survivor, same order
  std::size_t distinctPairs = 0;  ///< |Π_e|: distinct node pairs over all electors
  double epsilon = 0;             ///< ε of Eq. 1 in coordinate units
  double supportThreshold = 0;    ///< p_d · C(N, 2)
  Status status = Status::Ok;
};

/// The most Eq. 1 tests the Symmetry-Support filter may make (candidates × the pairs support is counted among):
/// a few seconds (docs/cli.md: Limits). Real shapes need at most 2·10⁶; a 61-node star of 60 equal arms (3,001 refined
/// nodes, 356,357 candidates of which every one supports every other) 1.3·10¹¹, hours and tens of GB.
inline constexpr double kMaxSupportTests = 1e9;

/// The most pair distances (Eq. 2) the intrinsic deviations of all electors may take together: each elector
/// takes min(C(|E|, 2), 200,000) of them. The shapes of shared/data need at most a few million.
inline constexpr double kMaxDeviationTerms = 2e8;

/// §3.3.4 and Eq. 2. `candidates` are the pairs that passed the first three filters; `spacing` is h. Throws
/// InputError when the supporter lists would need more than `memoryLimit` bytes (0: no limit; a skeleton much
/// denser than h gives each candidate thousands of supporters), and before any work when the filter would make
/// more than kMaxSupportTests tests, or the electors would take more than kMaxDeviationTerms pair distances.
[[nodiscard]] ElectorResult selectElectors(const PairList& candidates, const Eigen::MatrixXd& geodesics, double spacing,
                                           const SupportOptions& options, ProgressSink* sink = nullptr,
                                           std::uint64_t memoryLimit = 0);

}  // namespace symskel::core
