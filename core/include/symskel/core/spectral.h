// §3.6 symmetry extraction through spectral analysis: the symmetry factored embedding (SFE) of the SCM
// (Lipman et al. 2010), the number of clusters by self-tuning spectral clustering (Zelnik-Manor & Perona
// 2004), and k-means in SFE space.
#pragma once

#include "symskel/core/progress.h"

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace symskel::core {

enum class ClusterCount {
  SelfTuning,  ///< Zelnik-Manor & Perona: the count whose eigenvector rotation aligns best (paper §3.6)
  Eigengap,    ///< the largest gap among the leading eigenvalues of the affinity matrix
  Manual,      ///< SpectralOptions::clusterCount
};

struct SpectralOptions {
  double diffusionTime = 20;  ///< t of SFE^t (paper §3.6: 20)
  int eigenpairs = 20;        ///< n, the leading eigenpairs of the SCM kept in the SFE (paper: silent)
  /// Embed D^-1/2 C D^-1/2 instead of the raw SCM C (beyond the paper: with the raw SCM the eigengap always
  /// gave K = 2 with 62–85% of the samples in one cluster; normalised K = 4–10, docs/calibration.md).
  bool normalise = true;
  /// Beyond the paper: k-means on the SFE rows scaled to unit length (Ng, Jordan & Weiss 2001), so that
  /// clusters are directions in SFE space; without it small separate orbits, whose normalised eigenvectors
  /// have large entries, take all the clusters and the main body stays one (measured: 70% in one cluster).
  bool rowNormalise = true;
  /// Beyond the paper: samples without any SCM entry (no relevant node pair; paper: in no region) take the
  /// cluster of the sample whose node is nearest along the skeleton (done by the pipeline, see
  /// fillUnlabelled). Measured: 5–8% of a quadruped's samples, which otherwise stay in no region.
  bool fillUncovered = true;
  ClusterCount countMethod = ClusterCount::SelfTuning;
  int clusterCount = 0;  ///< used when countMethod == Manual (≥ 1)
  /// Largest count the automatic methods consider (paper: silent): a safety bound. With the count chosen as the
  /// fewest of the best-aligned (fewestOnTies), the count is the number of separate pieces of the SCM or just above
  /// (measured: 2–10 on the synthetic shapes); the paper preset keeps 10, where taking the most of the best-aligned
  /// counts stops (with 12, K = 12 on 5 of 7 synthetic shapes).
  int maxClusters = 16;
  /// Self-tuning, beyond the paper: when every count considered aligns (to within 0.01) perfectly, take the fewest
  /// counts that align as well as the best (at least one per separate piece of the SCM) rather than the most
  /// (Zelnik-Manor & Perona). At the diffusion time 20 the SFE collapses each piece of the SCM to a few points, the
  /// affinity graph falls apart, and every count up to maxClusters aligns perfectly: the most was always
  /// maxClusters (measured: on every synthetic test shape). The orbits come from the regions stage
  /// (RegionOptions::mergeTouching), which joins pieces that touch, so fewer clusters lose nothing there.
  bool fewestOnTies = true;
  int localScaleNeighbour = 7;  ///< Zelnik-Manor & Perona's local scale σ_i: distance to the 7th neighbour
  int affinityNeighbours = 20;  ///< the self-tuning affinity is kept for this many SFE neighbours per sample
  int kmeansRestarts = 10;      ///< k-means++ restarts; the lowest inertia wins
  std::uint64_t seed = 1;
  /// The reference path (what the paper did): the SCM's eigen-decomposition by the dense symmetric solver
  /// (Eigen::SelfAdjointEigenSolver, O(M³)) on a dense copy of the whole covered SCM (§3.6: "eigendecomposition
  /// over the SCM"), instead of Lanczos (Spectra) per connected component. The two bases differ only by
  /// rotations within repeated eigenvalues (e.g. the eigenvalue 1 of each component), which change no SFE
  /// distance, so both paths give the same SFE distances to rounding and with them the same count scores and,
  /// but for k-means' nearly tied optima, the same clusters. The self-tuning affinity (ARPACK in the paper) is solved
  /// densely per connected component, as its sparse solve is, because ZP's rotation search starts from its
  /// eigenvectors.
  bool dense = false;
  friend bool operator==(const SpectralOptions&, const SpectralOptions&) = default;
};

struct SpectralResult {
  std::vector<double> eigenvalues;  ///< the n leading eigenvalues of the (normalised) SCM, descending
  Eigen::MatrixXd embedding;        ///< #M by n: SFE^t(x_i) = (λ_1^t ψ_1(x_i), …, λ_n^t ψ_n(x_i))
  /// The leading eigenvalues of the self-tuning affinity matrix built on the SFE (for the eigengap plot).
  std::vector<double> affinityEigenvalues;
  /// Per candidate count c = 1 … maxClusters: the criterion of the automatic method (self-tuning: alignment
  /// quality, higher is better; eigengap: λ_c − λ_{c+1}); empty for Manual.
  std::vector<double> countScores;
  int clusterCount = 0;
  std::vector<int> labels;  ///< #M cluster of each sample in 0 … clusterCount−1, -1 for samples
                            ///< with no off-diagonal SCM entry (no symmetry found there)
  Status status = Status::Ok;
};

/// The options the SFE basis depends on; the others (the diffusion time and everything after the embedding)
/// only change what is done with it.
struct SfeBasisOptions {
  int eigenpairs = 20;
  bool normalise = true;
  bool dense = false;
  friend bool operator==(const SfeBasisOptions&, const SfeBasisOptions&) = default;
};

[[nodiscard]] SfeBasisOptions basisOptions(const SpectralOptions& options);

/// §3.6 up to the diffusion time: the covered samples and the leading eigenpairs of the (normalised) SCM, the
/// expensive part of the analysis (at 2,000 samples about half of it). Kept apart so that changing the diffusion
/// time, the cluster count or k-means re-uses it (the pipeline caches it).
struct SfeBasis {
  Eigen::Index sampleCount = 0;       ///< rows of the SCM it was computed from
  SfeBasisOptions options;            ///< what it was computed with
  std::vector<Eigen::Index> covered;  ///< samples with a non-zero off-diagonal SCM entry, ascending
  Eigen::VectorXd invSqrtDegree;      ///< per covered sample: 1 / sqrt(its SCM row sum)
  Eigen::VectorXd eigenvalues;        ///< the n leading eigenvalues, descending (n moved off a degenerate one)
  Eigen::MatrixXd eigenvectors;       ///< #covered by n, orthonormal columns, of the covered (normalised) SCM
  Status status = Status::Ok;
};

[[nodiscard]] SfeBasis sfeBasis(const Eigen::SparseMatrix<double>& scm, const SpectralOptions& options,
                                ProgressSink* sink = nullptr);

/// The whole analysis: sfeBasis, then the embedding, the cluster count and k-means.
[[nodiscard]] SpectralResult spectralAnalysis(const Eigen::SparseMatrix<double>& scm, const SpectralOptions& options,
                                              ProgressSink* sink = nullptr);

/// The analysis from a basis of `scm` computed with the same basis options (InputError otherwise); gives the same
/// result as spectralAnalysis(scm, options).
[[nodiscard]] SpectralResult spectralAnalysis(const Eigen::SparseMatrix<double>& scm, const SfeBasis& basis,
                                              const SpectralOptions& options, ProgressSink* sink = nullptr);

/// How many leading SFE columns belong to the eigenvalue 1 of the normalised SCM (`eigenvalues` descending): one per
/// connected component of the SCM's graph, each constant on every component (an indicator per component from the
/// sparse path, any basis of that eigenspace from the dense reference). 0 for the raw SCM (`normalised` false).
[[nodiscard]] std::size_t componentColumns(const std::vector<double>& eigenvalues, bool normalised);

/// Seeded k-means++ with restarts on the rows of `data`; returns a label per row. Exposed for tests.
[[nodiscard]] std::vector<int> kMeans(const Eigen::MatrixXd& data, int clusters, int restarts, std::uint64_t seed);

/// Zelnik-Manor & Perona's eigenvector alignment: the quality in [0, 1] (1 = every row of the rotated
/// eigenvectors has a single non-zero) of the best rotation of the columns of `vectors`. Exposed for tests.
[[nodiscard]] double rotationAlignmentQuality(const Eigen::MatrixXd& vectors);

}  // namespace symskel::core
