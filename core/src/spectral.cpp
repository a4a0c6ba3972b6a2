// §3.6 symmetry extraction through spectral analysis: SFE of the SCM, the cluster count by self-tuning
// spectral clustering (Zelnik-Manor & Perona 2004, "ZP") or the eigengap, and k-means in SFE space.
//
// Decisions beyond the paper (measured on block SCMs, see tests/core/spectral_test.cpp):
// - Eigenpairs are computed per connected component of the matrix's graph and merged. A graph with K
//   components has the eigenvalue 1 K times; Lanczos from one start vector can silently miss copies of a
//   repeated eigenvalue, while per component every leading eigenvalue is simple, the eigenvectors are exact
//   component indicators (which is what the ZP rotation wants to find) and each solve is smaller. The reference
//   path (`dense`) decomposes the SCM whole, as the paper did, and so checks that this split changes no result.
// - Normalised SCM: ψ_k = D^-1/2 v_k, the right eigenvectors of the random walk D^-1 C (as in diffusion maps),
//   constant on a connected component rather than proportional to √degree. The constant ψ_1 of a connected
//   SCM is kept: it adds 0 to every SFD, so dropping it would change no distance, only free one slot of n.
// - λ^t for a negative λ is sign(λ)|λ|^t; the sign of a column changes no distance, so this is a convention.
// - k-means runs on the SFE scaled by one global factor (its RMS), not per column: a per-column std
//   normalisation divides out λ_k^t, i.e. undoes the diffusion time and gives the noise eigenvectors the same
//   weight as the leading ones (it mis-clustered the weakly coupled block SCM of the tests).
// - The ZP objective is minimised by Jacobi sweeps: one Givens rotation at a time applied to the current
//   rotated vectors, its angle found by a grid plus golden-section search. Same objective and quality as ZP's
//   gradient descent over all angles, but O(n·c) per angle and no step size to tune.
#include "symskel/core/spectral.h"

#include "spectral_internal.h"

#include "symskel/core/error.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <string_view>

namespace symskel::core {

using namespace spectral_detail;

namespace {

constexpr std::string_view kStage = "spectral";
constexpr double kCountTolerance = 1e-3;   // ZP: the largest count whose quality is within this of the best
constexpr Eigen::Index kTieLookahead = 4;  // extra eigenpairs computed to move the SFE's cut off a degenerate one
constexpr double kTieTolerance = 1e-8;     // eigenvalues closer than this (relative) count as one eigenvalue

// The number of leading eigenvalues to keep: `wanted`, or the nearest count that does not split a group of
// eigenvalues equal to within kTieTolerance (`values` descending): the last gap before `wanted`, else the first
// one after it.
Index degeneracyFreeCut(const Eigen::VectorXd& values, Index wanted) {
  const Index available = values.size();
  if (wanted >= available) return available;
  const auto gapAfter = [&](Index k) {
    return values[k - 1] - values[k] > kTieTolerance * std::max(1.0, std::abs(values[k - 1]));
  };
  if (gapAfter(wanted)) return wanted;
  for (Index k = wanted - 1; k >= 1; --k)
    if (gapAfter(k)) return k;
  for (Index k = wanted + 1; k < available; ++k)
    if (gapAfter(k)) return k;
  return wanted;
}

double signedPower(double value, double exponent) {
  return value < 0 ? -std::pow(-value, exponent) : std::pow(value, exponent);
}

void validate(const SpectralOptions& o) {
  const auto fail = [](const std::string& what) { throw ParameterError("spectral analysis: " + what); };
  if (!std::isfinite(o.diffusionTime) || o.diffusionTime < 0) fail("the diffusion time must be ≥ 0");
  if (o.eigenpairs < 1) fail("at least one eigenpair is needed");
  if (o.countMethod == ClusterCount::Manual && o.clusterCount < 1) fail("a manual cluster count must be ≥ 1");
  if (o.maxClusters < 1) fail("the largest cluster count must be ≥ 1");
  if (o.localScaleNeighbour < 1) fail("the local-scale neighbour must be ≥ 1");
  if (o.affinityNeighbours < 1) fail("the affinity needs at least one neighbour");
  if (o.kmeansRestarts < 1) fail("k-means needs at least one restart");
}

// 1. The covered samples (a non-zero off-diagonal SCM entry in their row), ascending; `local` receives each
// sample's position among them (-1: not covered). Throws InputError for a negative or non-finite entry.
std::vector<Index> coveredSamples(const SparseMatrix& scm, std::vector<Index>& local) {
  const Index m = scm.rows();
  std::vector<char> covered(static_cast<std::size_t>(m), 0);
  for (Index j = 0; j < m; ++j) {
    for (SparseMatrix::InnerIterator it(scm, j); it; ++it) {
      if (!std::isfinite(it.value()) || it.value() < 0)
        throw InputError("spectral analysis: SCM entries must be finite and non-negative");
      if (it.row() != j && it.value() != 0) covered[it.row()] = 1;
    }
  }
  std::vector<Index> samples;
  local.assign(static_cast<std::size_t>(m), -1);
  for (Index i = 0; i < m; ++i)
    if (covered[i]) local[i] = static_cast<Index>(samples.size()), samples.push_back(i);
  return samples;
}

// The row sums of the covered sub-matrix of the SCM (`samples`, `local` from coveredSamples), in the order the
// normalisation has always summed them: column by column, each column's rows ascending.
Eigen::VectorXd coveredDegrees(const SparseMatrix& scm, const std::vector<Index>& samples,
                               const std::vector<Index>& local) {
  Eigen::VectorXd degree = Eigen::VectorXd::Zero(static_cast<Index>(samples.size()));
  for (const Index j : samples)
    for (SparseMatrix::InnerIterator it(scm, j); it; ++it)
      if (local[it.row()] >= 0 && it.value() != 0) degree[local[it.row()]] += it.value();
  return degree;
}

// D^-1/2 by SCM sample (0 for the samples not covered), the scale of the normalised covered sub-matrix.
Eigen::VectorXd scaleBySample(const Eigen::VectorXd& invSqrtDegree, const std::vector<Index>& samples, Index m) {
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(m);
  for (std::size_t i = 0; i < samples.size(); ++i) scale[samples[i]] = invSqrtDegree[static_cast<Index>(i)];
  return scale;
}

// The covered samples' sub-matrix of the SCM as a SubMatrix, its stored zeros left out (`samples`, `local` from
// coveredSamples); with `scale` (scaleBySample) normalised, its entries D^-1/2 C D^-1/2 (2.).
SubMatrix coveredSubMatrix(const SparseMatrix& scm, const std::vector<Index>& samples, const std::vector<Index>& local,
                           const Eigen::VectorXd* scale) {
  return {&scm, samples, nullptr, 0, &local, scale, SubMatrix::Zeros::StoredDropped};
}

SpectralResult cancelledResult() {
  SpectralResult out;
  out.status = Status::Cancelled;
  return out;
}

}  // namespace

// Every option sfeBasis reads, and only those: what it reads and this list must change together.
SfeBasisOptions basisOptions(const SpectralOptions& options) {
  return {options.eigenpairs, options.normalise, options.dense};
}

SfeBasis sfeBasis(const Eigen::SparseMatrix<double>& scm, const SpectralOptions& options, ProgressSink* sink) {
  validate(options);
  if (scm.rows() != scm.cols()) throw InputError("spectral analysis: the SCM must be square");
  SfeBasis basis;
  basis.sampleCount = scm.rows();
  basis.options = basisOptions(options);
  report(sink, 0.0, kStage);
  if (isCancelled(sink)) {
    basis.status = Status::Cancelled;
    return basis;
  }
  std::vector<Index> local;
  basis.covered = coveredSamples(scm, local);
  const auto mc = static_cast<Index>(basis.covered.size());
  if (mc < 2) return basis;
  basis.invSqrtDegree = coveredDegrees(scm, basis.covered, local).cwiseSqrt().cwiseInverse();
  const Eigen::VectorXd scale =
      options.normalise ? scaleBySample(basis.invSqrtDegree, basis.covered, scm.rows()) : Eigen::VectorXd();
  const SubMatrix a = coveredSubMatrix(scm, basis.covered, local, options.normalise ? &scale : nullptr);
  report(sink, 0.1, kStage);
  if (isCancelled(sink)) {
    basis.status = Status::Cancelled;
    return basis;
  }

  // 3. The leading eigenpairs of the (normalised) SCM.
  // n is moved off a degenerate eigenvalue: an eigenspace cut in two leaves the SFE depending on which basis the
  // solver returned (the humanoid at 2K: λ_20 = λ_21 = λ_22 to 1e-10, and the dense and sparse solvers' SFE
  // distances differed by 83%). The cut moves before the group of eigenvalues tied with the n-th, not after
  // it: Lanczos from one start vector finds an exactly repeated eigenvalue's copies only through rounding and
  // returned one of the three there. kTieLookahead more eigenpairs tell whether the n-th is tied with the next.
  const Index wanted = std::min<Index>(options.eigenpairs, mc - 1);
  const Index computed = std::min<Index>(wanted + kTieLookahead, mc - 1);
  const Eigenpairs sfe =
      options.dense
          ? wholeDenseLeading(a, computed)
          : leadingEigenpairs(a, computed, false, options.normalise ? 1.0 : std::numeric_limits<double>::quiet_NaN());
  const Index n = degeneracyFreeCut(sfe.values, wanted);
  basis.eigenvalues = sfe.values.head(n);
  basis.eigenvectors = sfe.vectors.leftCols(n);
  report(sink, 0.5, kStage);
  return basis;
}

SpectralResult spectralAnalysis(const Eigen::SparseMatrix<double>& scm, const SpectralOptions& options,
                                ProgressSink* sink) {
  const SfeBasis basis = sfeBasis(scm, options, sink);
  return spectralAnalysis(scm, basis, options, sink);
}

SpectralResult spectralAnalysis(const Eigen::SparseMatrix<double>& scm, const SfeBasis& basis,
                                const SpectralOptions& options, ProgressSink* sink) {
  validate(options);
  const auto mismatch = [] {
    return InputError("spectral analysis: the SFE basis was computed from another SCM or with other options");
  };
  if (scm.rows() != scm.cols() || basis.sampleCount != scm.rows() || !(basis.options == basisOptions(options)) ||
      (!basis.covered.empty() && basis.covered.back() >= scm.rows()))
    throw mismatch();
  if (basis.status == Status::Cancelled || isCancelled(sink)) return cancelledResult();

  const Index m = scm.rows();
  const std::vector<Index>& samples = basis.covered;
  const auto mc = static_cast<Index>(samples.size());
  SpectralResult result;
  result.labels.assign(static_cast<std::size_t>(m), -1);
  result.embedding = Eigen::MatrixXd::Zero(m, 0);
  if (mc < 2) {
    if (mc == 1) result.labels[samples[0]] = 0, result.clusterCount = 1;
    report(sink, 1.0, kStage);
    return result;
  }
  // The covered sub-matrix again, read in place: the self-tuning affinity's candidate neighbours are its
  // non-zeros.
  std::vector<Index> local(static_cast<std::size_t>(m), -1);
  for (Index i = 0; i < mc; ++i) local[samples[i]] = i;
  // The same arithmetic as in sfeBasis: a basis of another SCM with the same covered samples differs here.
  if (coveredDegrees(scm, samples, local).cwiseSqrt().cwiseInverse() != basis.invSqrtDegree) throw mismatch();
  const Eigen::VectorXd scale = options.normalise ? scaleBySample(basis.invSqrtDegree, samples, m) : Eigen::VectorXd();
  const SubMatrix a = coveredSubMatrix(scm, samples, local, options.normalise ? &scale : nullptr);

  // 4. SFE^t(x_i) = (λ_1^t ψ_1(x_i), …, λ_n^t ψ_n(x_i)) (§3.6; the printed SFE has a stray "b" and the SFD
  // sum lacks the square on |ψ_k(x_i) − ψ_k(x_j)|: SFD is the Euclidean distance in SFE space).
  const Eigen::VectorXd& eigenvalues = basis.eigenvalues;
  const Eigen::MatrixXd& eigenvectors = basis.eigenvectors;
  const Eigen::VectorXd& invSqrtDegree = basis.invSqrtDegree;
  const Index n = eigenvalues.size();
  result.eigenvalues.assign(eigenvalues.data(), eigenvalues.data() + n);
  result.embedding = Eigen::MatrixXd::Zero(m, n);
  RowMatrix points(mc, n);
  for (Index k = 0; k < n; ++k) {
    const double weight = signedPower(eigenvalues[k], options.diffusionTime);
    for (Index i = 0; i < mc; ++i) {
      const double psi = eigenvectors(i, k) * (options.normalise ? invSqrtDegree[i] : 1.0);
      points(i, k) = weight * psi;
      result.embedding(samples[i], k) = points(i, k);
    }
  }
  report(sink, 0.55, kStage);
  if (isCancelled(sink)) return cancelledResult();

  // λ^20 leaves coordinates of order 1e-10 and below; one global factor (no effect on kNN ranks, on the
  // self-tuning affinity or on k-means) keeps the arithmetic away from subnormals.
  const double rms = std::sqrt(points.squaredNorm() / static_cast<double>(points.size() > 0 ? points.size() : 1));
  if (rms > 0) points /= rms;

  // 5. Cluster count. The affinity spectrum is computed in every mode: it is what one looks at to pick a manual
  // count.
  int count = 1;
  const Index maxCount = std::min<Index>(options.maxClusters, mc - 1);  // c = M' would trivially align
  if (n > 0) {
    SparseMatrix affinity = selfTuningAffinity(a, points, options.affinityNeighbours, options.localScaleNeighbour);
    report(sink, 0.6, kStage);
    if (isCancelled(sink)) return cancelledResult();
    std::vector<Index> identity(static_cast<std::size_t>(mc));
    std::iota(identity.begin(), identity.end(), Index{0});
    const Eigenpairs spectrum = leadingEigenpairs(SubMatrix::whole(affinity, identity),
                                                  std::min<Index>(options.maxClusters + 1, mc), options.dense, 1.0);
    result.affinityEigenvalues.assign(spectrum.values.data(), spectrum.values.data() + spectrum.values.size());
    report(sink, 0.75, kStage);
    if (isCancelled(sink)) return cancelledResult();

    if (options.countMethod == ClusterCount::SelfTuning) {
      const Index candidates = std::min<Index>(maxCount, spectrum.vectors.cols());
      result.countScores.assign(static_cast<std::size_t>(candidates), 1.0);  // c = 1: one column aligns trivially
      // ZP's recursion: the rotated c − 1 vectors plus the next eigenvector start the search for c.
      RowMatrix rotated = spectrum.vectors.leftCols(1);
      double best = -1;
      for (Index c = 2; c <= candidates; ++c) {
        RowMatrix start(mc, c);
        start.leftCols(c - 1) = rotated;
        start.col(c - 1) = spectrum.vectors.col(c - 1);
        Alignment alignment = alignRotation(std::move(start));
        rotated = std::move(alignment.rotated);
        result.countScores[c - 1] = alignment.quality;
        best = std::max(best, alignment.quality);
        report(sink, 0.75 + 0.15 * static_cast<double>(c) / static_cast<double>(candidates), kStage);
        if (isCancelled(sink)) return cancelledResult();
      }
      // Each exactly separate component of the SCM graph (eigenvalue 1 of the normalised SCM) aligns
      // perfectly on its own, so up to their number every count scores 1 and the alignment says nothing about
      // how to split a component that holds the connected body. Beyond the paper: then the components are
      // taken as given and the alignment chooses among the larger counts (measured: K = 2 with 84% of a
      // humanoid in one cluster otherwise).
      const auto components = static_cast<Index>(componentColumns(result.eigenvalues, options.normalise));
      // Only when one component holds most of the samples (the connected body) is it split further; separate
      // blocks of similar size are the clusters. The component sizes come from the SCM's graph, not from the
      // supports of the eigenvectors of eigenvalue 1: the reference path's whole-matrix solver returns any basis
      // of that eigenspace, not the components' indicators.
      const Index largestComponent = components > 0 ? largestComponentSize(a) : 0;
      constexpr double kDominantShare = 0.75;
      const bool dominant = static_cast<double>(largestComponent) >= kDominantShare * static_cast<double>(mc);
      // Fewer clusters than separate components would join blocks that share no symmetry.
      const Index separate = std::clamp<Index>(components, 2, std::max<Index>(candidates, 2));
      const Index smallest = dominant && components >= 2 && components < candidates ? components + 1
                             : options.fewestOnTies                                 ? separate
                                                                                    : 2;
      constexpr double kFlatAlignment = 0.01;  // every count aligns to within this of perfectly
      double bestAllowed = -1;
      for (Index c = smallest; c <= candidates; ++c) bestAllowed = std::max(bestAllowed, result.countScores[c - 1]);
      if (smallest > 2) best = bestAllowed;
      // Among the counts that align as well as the best: the most (Zelnik-Manor & Perona), or, where every count
      // aligns (almost) perfectly (the affinity graph falls apart into more pieces than any count considered, so
      // the criterion says nothing), the fewest.
      bool uninformative = options.fewestOnTies && candidates >= smallest;
      for (Index c = smallest; c <= candidates && uninformative; ++c)
        uninformative = result.countScores[c - 1] >= 1.0 - kFlatAlignment;
      for (Index k = 0; k <= candidates - smallest; ++k) {
        const Index c = uninformative ? smallest + k : candidates - k;
        if (result.countScores[c - 1] >= best - kCountTolerance) {
          count = static_cast<int>(c);
          break;
        }
      }
    } else if (options.countMethod == ClusterCount::Eigengap) {
      const Index candidates = std::min<Index>(maxCount, spectrum.values.size() - 1);
      double best = -std::numeric_limits<double>::infinity();
      for (Index c = 1; c <= candidates; ++c) {
        result.countScores.push_back(spectrum.values[c - 1] - spectrum.values[c]);
        if (c >= 2 && result.countScores.back() > best) best = result.countScores.back(), count = static_cast<int>(c);
      }
    } else {
      count = static_cast<int>(std::min<Index>(options.clusterCount, mc));
    }
  }
  report(sink, 0.9, kStage);
  if (isCancelled(sink)) return cancelledResult();

  // 6. "Standard K-means clustering in the space of SFE" (§3.6), optionally on unit rows.
  if (options.rowNormalise) {
    for (Index i = 0; i < mc; ++i) {
      const double norm = points.row(i).norm();
      if (norm > 0) points.row(i) /= norm;
    }
  }
  std::vector<int> labels;
  if (!kMeansRows(points, count, options.kmeansRestarts, options.seed, sink, labels)) return cancelledResult();
  for (Index i = 0; i < mc; ++i) result.labels[samples[i]] = labels[i];
  result.clusterCount = relabelByFirstSample(result.labels);
  report(sink, 1.0, kStage);
  return result;
}

std::size_t componentColumns(const std::vector<double>& eigenvalues, bool normalised) {
  if (!normalised) return 0;
  std::size_t count = 0;
  while (count < eigenvalues.size() && eigenvalues[count] >= 1.0 - 1e-9) ++count;
  return count;
}

std::vector<int> kMeans(const Eigen::MatrixXd& data, int clusters, int restarts, std::uint64_t seed) {
  if (clusters < 1) throw ParameterError("k-means: the cluster count must be ≥ 1");
  if (restarts < 1) throw ParameterError("k-means: at least one restart is needed");
  std::vector<int> labels;
  kMeansRows(RowMatrix(data), clusters, restarts, seed, nullptr, labels);
  return labels;
}

double rotationAlignmentQuality(const Eigen::MatrixXd& vectors) { return alignRotation(RowMatrix(vectors)).quality; }

}  // namespace symskel::core
