// Tests for core/src/spectral.cpp: seeded synthetic SCMs whose clusters are known by construction.
#include "symskel/core/spectral.h"

#include "symskel/core/error.h"

#include <gtest/gtest.h>

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

namespace symskel::core {
namespace {

struct BlockScm {
  Eigen::SparseMatrix<double> scm;
  std::vector<int> block;  // per sample, -1 for an uncovered sample
};

// Blocks of random symmetric entries in [0.2, 1] (≈ `perRow` per row), diagonal 1, samples of a block
// interleaved with the others (so that blocks are not index ranges). `coupling` > 0 adds that many weak
// (0.01) entries between consecutive blocks, making the graph connected. `uncovered` samples get only a
// diagonal entry, or nothing at all for every other one.
BlockScm makeBlockScm(const std::vector<int>& sizes, int perRow, std::uint64_t seed, int coupling = 0,
                      int uncovered = 0) {
  std::mt19937_64 rng(seed);
  BlockScm out;
  for (int b = 0; b < static_cast<int>(sizes.size()); ++b) out.block.insert(out.block.end(), sizes[b], b);
  out.block.insert(out.block.end(), uncovered, -1);
  std::shuffle(out.block.begin(), out.block.end(), rng);
  const int m = static_cast<int>(out.block.size());
  std::vector<std::vector<int>> members(sizes.size());
  for (int i = 0; i < m; ++i)
    if (out.block[i] >= 0) members[out.block[i]].push_back(i);

  std::uniform_real_distribution<double> value(0.2, 1.0);
  std::vector<Eigen::Triplet<double>> triplets;
  int skipped = 0;
  for (int i = 0; i < m; ++i) {
    if (out.block[i] < 0) {
      if (skipped++ % 2 == 0) triplets.emplace_back(i, i, 1.0);
      continue;
    }
    triplets.emplace_back(i, i, 1.0);
    const auto& own = members[out.block[i]];
    std::uniform_int_distribution<std::size_t> pick(0, own.size() - 1);
    for (int e = 0; e < perRow / 2; ++e) {
      const int j = own[pick(rng)];
      if (j == i) continue;
      const double v = value(rng);
      triplets.emplace_back(i, j, v);
      triplets.emplace_back(j, i, v);
    }
  }
  for (std::size_t b = 0; b + 1 < members.size(); ++b) {
    for (int e = 0; e < coupling; ++e) {
      const int i = members[b][e % members[b].size()], j = members[b + 1][(3 * e) % members[b + 1].size()];
      triplets.emplace_back(i, j, 0.01);
      triplets.emplace_back(j, i, 0.01);
    }
  }
  out.scm.resize(m, m);
  out.scm.setFromTriplets(triplets.begin(), triplets.end(), [](double x, double) { return x; });
  return out;
}

// True when the labels are the blocks up to renaming (one label per block, distinct across blocks) and
// uncovered samples are -1.
bool matchesBlocks(const std::vector<int>& labels, const std::vector<int>& block) {
  if (labels.size() != block.size()) return false;
  std::vector<int> labelOfBlock(block.size(), -2), blockOfLabel(block.size() + 1, -2);
  for (std::size_t i = 0; i < block.size(); ++i) {
    if (block[i] < 0) {
      if (labels[i] != -1) return false;
      continue;
    }
    if (labels[i] < 0) return false;
    if (labelOfBlock[block[i]] == -2) labelOfBlock[block[i]] = labels[i];
    if (blockOfLabel[labels[i]] == -2) blockOfLabel[labels[i]] = block[i];
    if (labelOfBlock[block[i]] != labels[i] || blockOfLabel[labels[i]] != block[i]) return false;
  }
  return true;
}

SpectralOptions withMethod(ClusterCount method) {
  SpectralOptions options;
  options.countMethod = method;
  options.maxClusters = 12;
  return options;
}

class AutomaticCount : public testing::TestWithParam<ClusterCount> {};

TEST_P(AutomaticCount, ThreeDisconnectedBlocks) {
  const BlockScm input = makeBlockScm({300, 300, 300}, 40, 11);
  const SpectralResult result = spectralAnalysis(input.scm, withMethod(GetParam()));
  EXPECT_EQ(result.status, Status::Ok);
  EXPECT_EQ(result.clusterCount, 3);
  EXPECT_TRUE(matchesBlocks(result.labels, input.block));
  EXPECT_EQ(result.countScores.size(), 12u);
}

TEST(Spectral, ThreeWeaklyCoupledBlocksSelfTuning) {
  // One connected graph: the leading eigenpairs come from a single Lanczos run, not per component. (The
  // eigengap over-counts here: the affinity keeps a second level of structure inside each block.)
  const BlockScm input = makeBlockScm({400, 400, 400}, 40, 12, 5);
  const SpectralResult result = spectralAnalysis(input.scm, withMethod(ClusterCount::SelfTuning));
  EXPECT_EQ(result.clusterCount, 3);
  EXPECT_TRUE(matchesBlocks(result.labels, input.block));
  ASSERT_GE(result.eigenvalues.size(), 4u);
  EXPECT_NEAR(result.eigenvalues[0], 1.0, 1e-9);  // the random walk's stationary eigenvalue
  EXPECT_GT(result.eigenvalues[2], 0.99);         // weak coupling: three eigenvalues near 1 …
  EXPECT_LT(result.eigenvalues[3], 0.6);          // … then the within-block bulk
}

TEST_P(AutomaticCount, FourBlocksOfDifferentSizes) {
  const BlockScm input = makeBlockScm({40, 130, 350, 800}, 30, 13);
  const SpectralResult result = spectralAnalysis(input.scm, withMethod(GetParam()));
  EXPECT_EQ(result.clusterCount, 4);
  EXPECT_TRUE(matchesBlocks(result.labels, input.block));
}

INSTANTIATE_TEST_SUITE_P(Spectral, AutomaticCount, testing::Values(ClusterCount::SelfTuning, ClusterCount::Eigengap));

TEST(Spectral, CountScoresPeakAtTheTrueCount) {
  const BlockScm input = makeBlockScm({200, 250, 300, 350, 400}, 30, 14);
  const SpectralResult selfTuning = spectralAnalysis(input.scm, withMethod(ClusterCount::SelfTuning));
  ASSERT_EQ(selfTuning.countScores.size(), 12u);
  EXPECT_EQ(selfTuning.countScores[0], 1.0);
  EXPECT_GT(selfTuning.countScores[4], 0.999);         // five exact component indicators align perfectly
  EXPECT_LT(selfTuning.countScores[5], 0.999 - 1e-3);  // a sixth vector splits a block and cannot
  const SpectralResult gap = spectralAnalysis(input.scm, withMethod(ClusterCount::Eigengap));
  ASSERT_EQ(gap.countScores.size(), 12u);
  const auto largest = std::max_element(gap.countScores.begin() + 1, gap.countScores.end());
  EXPECT_EQ(largest - gap.countScores.begin(), 4);
  ASSERT_EQ(gap.affinityEigenvalues.size(), 13u);
  EXPECT_NEAR(gap.countScores[4], gap.affinityEigenvalues[4] - gap.affinityEigenvalues[5], 1e-15);
  EXPECT_TRUE(std::is_sorted(gap.affinityEigenvalues.rbegin(), gap.affinityEigenvalues.rend()));
}

// The reference path decomposes the SCM whole (as the paper did), the sparse path per component. With
// disconnected blocks the eigenvalue 1 is repeated, so the two bases of that eigenspace differ; the SFE distances,
// the count scores and the clusters must not. The second case has one dominant block (the connected body), where
// the count search starts above the number of components, which is read off the SCM's graph in both paths.
TEST(Spectral, TheWholeDenseDecompositionGivesTheClustersOfThePerComponentOne) {
  for (const std::vector<int>& sizes : {std::vector<int>{40, 130, 350, 800}, std::vector<int>{900, 50, 40}}) {
    const BlockScm input = makeBlockScm(sizes, 30, 21);
    SpectralOptions options = withMethod(ClusterCount::SelfTuning);
    const SpectralResult sparse = spectralAnalysis(input.scm, options);
    options.dense = true;
    const SpectralResult dense = spectralAnalysis(input.scm, options);
    ASSERT_EQ(sparse.eigenvalues.size(), dense.eigenvalues.size());
    for (std::size_t k = 0; k < sizes.size(); ++k) {
      EXPECT_NEAR(sparse.eigenvalues[k], 1.0, 1e-9);
      EXPECT_NEAR(dense.eigenvalues[k], 1.0, 1e-9);
    }
    for (std::size_t k = 0; k < sparse.eigenvalues.size(); ++k)
      EXPECT_NEAR(sparse.eigenvalues[k], dense.eigenvalues[k], 1e-9) << "eigenvalue " << k;
    double largest = 0;
    double error = 0;
    for (Eigen::Index i = 0; i < sparse.embedding.rows(); ++i)
      for (Eigen::Index j = i + 1; j < sparse.embedding.rows(); ++j) {
        const double ds = (sparse.embedding.row(i) - sparse.embedding.row(j)).norm();
        largest = std::max(largest, ds);
        error = std::max(error, std::abs(ds - (dense.embedding.row(i) - dense.embedding.row(j)).norm()));
      }
    EXPECT_GT(largest, 0.0);
    EXPECT_LT(error, 1e-8 * largest);
    ASSERT_EQ(sparse.countScores.size(), dense.countScores.size());
    for (std::size_t c = 0; c < sparse.countScores.size(); ++c)
      EXPECT_NEAR(sparse.countScores[c], dense.countScores[c], 1e-6) << "count " << c + 1;
    EXPECT_EQ(sparse.clusterCount, dense.clusterCount);
    if (sizes.size() == 4) {
      // Only a test of the count search if the dense basis mixes the blocks: some eigenvalue-1 column then spans
      // more than 3/4 of the samples, the share above which a component counts as dominant (no block here does).
      Eigen::Index widest = 0;
      for (Eigen::Index k = 0; k < 4; ++k) {
        const auto column = dense.embedding.col(k).cwiseAbs();
        widest = std::max<Eigen::Index>(widest, (column.array() > 1e-9 * column.maxCoeff()).count());
      }
      EXPECT_GT(static_cast<double>(widest), 0.75 * static_cast<double>(dense.embedding.rows()))
          << "the dense solver returned the blocks' own indicators: choose another seed";
      EXPECT_TRUE(matchesBlocks(sparse.labels, input.block));
      EXPECT_TRUE(matchesBlocks(dense.labels, input.block));
    } else {
      EXPECT_GT(sparse.clusterCount, 3);  // the dominant block is split further
    }
  }
}

TEST(Spectral, UncoveredSamplesGetMinusOne) {
  const BlockScm input = makeBlockScm({150, 200}, 30, 15, 0, 37);
  const SpectralResult result = spectralAnalysis(input.scm, SpectralOptions{});
  ASSERT_EQ(result.labels.size(), input.block.size());
  ASSERT_EQ(result.embedding.rows(), static_cast<Eigen::Index>(input.block.size()));
  EXPECT_EQ(result.clusterCount, 2);
  EXPECT_TRUE(matchesBlocks(result.labels, input.block));
  for (std::size_t i = 0; i < input.block.size(); ++i) {
    if (input.block[i] < 0)
      EXPECT_EQ(result.embedding.row(static_cast<Eigen::Index>(i)).squaredNorm(), 0.0) << i;
    else
      EXPECT_GT(result.embedding.row(static_cast<Eigen::Index>(i)).squaredNorm(), 0.0) << i;
  }
}

TEST(Spectral, DegenerateInputs) {
  const SpectralResult empty = spectralAnalysis(Eigen::SparseMatrix<double>(0, 0), SpectralOptions{});
  EXPECT_EQ(empty.status, Status::Ok);
  EXPECT_EQ(empty.clusterCount, 0);
  EXPECT_TRUE(empty.labels.empty());

  Eigen::SparseMatrix<double> diagonal(5, 5);
  diagonal.setIdentity();
  const SpectralResult none = spectralAnalysis(diagonal, SpectralOptions{});
  EXPECT_EQ(none.clusterCount, 0);
  EXPECT_EQ(none.labels, std::vector<int>(5, -1));

  // One symmetric pair among uncovered samples: one orbit.
  Eigen::SparseMatrix<double> pair(4, 4);
  pair.setIdentity();
  pair.coeffRef(1, 3) = 0.8;
  pair.coeffRef(3, 1) = 0.8;
  const SpectralResult one = spectralAnalysis(pair, SpectralOptions{});
  EXPECT_EQ(one.clusterCount, 1);
  EXPECT_EQ(one.labels, (std::vector<int>{-1, 0, -1, 0}));
  EXPECT_EQ(one.eigenvalues.size(), 1u);

  EXPECT_THROW((void)spectralAnalysis(Eigen::SparseMatrix<double>(3, 4), SpectralOptions{}), InputError);
}

// The basis computed once serves every diffusion time and clustering option: the same result, bit for bit, as
// the whole analysis with those options; a basis of other basis options or another SCM is refused.
TEST(Spectral, ABasisServesEveryLaterOptionLikeTheWholeAnalysis) {
  const BlockScm input = makeBlockScm({150, 200, 120}, 30, 21, 2, 11);
  const SpectralOptions base;
  const SfeBasis basis = sfeBasis(input.scm, base);
  ASSERT_EQ(basis.status, Status::Ok);
  EXPECT_EQ(basis.covered.size(), static_cast<std::size_t>(input.scm.rows()) - 11);
  SpectralOptions manual = withMethod(ClusterCount::Manual);
  manual.clusterCount = 4;
  SpectralOptions later = base;
  later.diffusionTime = 7;
  later.kmeansRestarts = 3;
  later.rowNormalise = false;
  for (const SpectralOptions& options : {base, later, withMethod(ClusterCount::Eigengap), manual}) {
    const SpectralResult whole = spectralAnalysis(input.scm, options);
    const SpectralResult fromBasis = spectralAnalysis(input.scm, basis, options);
    EXPECT_EQ(fromBasis.eigenvalues, whole.eigenvalues);
    EXPECT_EQ(fromBasis.embedding, whole.embedding);
    EXPECT_EQ(fromBasis.affinityEigenvalues, whole.affinityEigenvalues);
    EXPECT_EQ(fromBasis.countScores, whole.countScores);
    EXPECT_EQ(fromBasis.labels, whole.labels);
    EXPECT_EQ(fromBasis.clusterCount, whole.clusterCount);
  }
  EXPECT_NE(spectralAnalysis(input.scm, basis, later).embedding, spectralAnalysis(input.scm, basis, base).embedding);

  SpectralOptions fewer = base;
  fewer.eigenpairs = 5;
  EXPECT_THROW((void)spectralAnalysis(input.scm, basis, fewer), InputError);
  SpectralOptions raw = base;
  raw.normalise = false;
  EXPECT_THROW((void)spectralAnalysis(input.scm, basis, raw), InputError);
  const BlockScm other = makeBlockScm({100, 100}, 30, 22);
  EXPECT_THROW((void)spectralAnalysis(other.scm, basis, base), InputError);
  const BlockScm sameSize = makeBlockScm({150, 200, 120}, 30, 23, 2, 11);  // other entries, same size
  ASSERT_EQ(sameSize.scm.rows(), input.scm.rows());
  EXPECT_THROW((void)spectralAnalysis(sameSize.scm, basis, base), InputError);
}

TEST(Spectral, ManualCountIsHonoured) {
  const BlockScm input = makeBlockScm({200, 200, 200}, 30, 16);
  SpectralOptions options = withMethod(ClusterCount::Manual);
  options.clusterCount = 2;
  const SpectralResult two = spectralAnalysis(input.scm, options);
  EXPECT_EQ(two.clusterCount, 2);
  EXPECT_TRUE(two.countScores.empty());
  // Two clusters for three blocks: each block stays whole, two blocks share a cluster.
  std::vector<std::set<int>> labelsOfBlock(3);
  for (std::size_t i = 0; i < input.block.size(); ++i) labelsOfBlock[input.block[i]].insert(two.labels[i]);
  for (const auto& labels : labelsOfBlock) EXPECT_EQ(labels.size(), 1u);
  EXPECT_EQ(*std::max_element(two.labels.begin(), two.labels.end()), 1);

  options.clusterCount = 3;
  EXPECT_TRUE(matchesBlocks(spectralAnalysis(input.scm, options).labels, input.block));
  options.clusterCount = 5;
  EXPECT_EQ(spectralAnalysis(input.scm, options).clusterCount, 5);
  options.clusterCount = 0;
  EXPECT_THROW((void)spectralAnalysis(input.scm, options), ParameterError);
}

TEST(Spectral, EigenvaluesDescendingAndEmbeddingScaledByLambdaToTheT) {
  // Weak coupling makes the leading eigenvalues distinct, so λ^t differs visibly between columns.
  const BlockScm input = makeBlockScm({120, 150, 180}, 20, 17, 30);
  for (const bool normalise : {true, false}) {
    SpectralOptions options;
    options.normalise = normalise;
    options.diffusionTime = 3;
    options.eigenpairs = 6;
    const SpectralResult result = spectralAnalysis(input.scm, options);
    ASSERT_EQ(result.eigenvalues.size(), 6u);
    ASSERT_EQ(result.embedding.cols(), 6);
    EXPECT_TRUE(std::is_sorted(result.eigenvalues.rbegin(), result.eigenvalues.rend()));
    const Eigen::MatrixXd c(input.scm);
    const Eigen::VectorXd degree = c.rowwise().sum();
    for (int k = 0; k < 6; ++k) {
      const double lambda = result.eigenvalues[k];
      const Eigen::VectorXd e = result.embedding.col(k);
      // Normalised: e = λ^t ψ with D^-1 C ψ = λ ψ and ψᵀ D ψ = 1 (ψ = D^-1/2 v, |v| = 1).
      // Raw: e = λ^t v with C v = λ v and |v| = 1.
      const Eigen::VectorXd image =
          normalise ? Eigen::VectorXd(degree.cwiseInverse().asDiagonal() * (c * e)) : Eigen::VectorXd(c * e);
      EXPECT_LT((image - lambda * e).norm(), 1e-7 * e.norm()) << "column " << k;
      const double squaredNorm = normalise ? e.dot(degree.asDiagonal() * e) : e.squaredNorm();
      EXPECT_NEAR(std::sqrt(squaredNorm), std::pow(std::abs(lambda), 3.0), 1e-9 * std::pow(std::abs(lambda), 3.0))
          << "column " << k;
    }
    if (normalise) {
      EXPECT_NEAR(result.eigenvalues[0], 1.0, 1e-9);
      EXPECT_LT(result.eigenvalues[3], 0.95);
    }
  }
}

TEST(Spectral, Deterministic) {
  const BlockScm input = makeBlockScm({100, 300, 500}, 30, 18, 3);
  const SpectralResult first = spectralAnalysis(input.scm, SpectralOptions{});
  const SpectralResult second = spectralAnalysis(input.scm, SpectralOptions{});
  EXPECT_EQ(first.labels, second.labels);
  EXPECT_EQ(first.countScores, second.countScores);
  EXPECT_TRUE(first.embedding == second.embedding);
}

class Sink : public ProgressSink {
 public:
  explicit Sink(int cancelAfter) : m_cancelAfter(cancelAfter) {}
  void report(double fraction, std::string_view stage) override {
    m_fractions.push_back(fraction);
    EXPECT_EQ(stage, "spectral");
  }
  [[nodiscard]] bool cancelled() const override {
    return m_cancelAfter >= 0 && static_cast<int>(m_fractions.size()) >= m_cancelAfter;
  }
  std::vector<double> m_fractions;

 private:
  int m_cancelAfter;
};

TEST(Spectral, ProgressAndCancellation) {
  const BlockScm input = makeBlockScm({200, 200, 200}, 30, 19);
  Sink never(-1);
  const SpectralResult done = spectralAnalysis(input.scm, SpectralOptions{}, &never);
  EXPECT_EQ(done.status, Status::Ok);
  ASSERT_GE(never.m_fractions.size(), 5u);
  EXPECT_TRUE(std::is_sorted(never.m_fractions.begin(), never.m_fractions.end()));
  EXPECT_EQ(never.m_fractions.front(), 0.0);
  EXPECT_EQ(never.m_fractions.back(), 1.0);

  for (const int after : {0, 1, 3, static_cast<int>(never.m_fractions.size()) - 1}) {
    Sink sink(after);
    const SpectralResult stopped = spectralAnalysis(input.scm, SpectralOptions{}, &sink);
    EXPECT_EQ(stopped.status, Status::Cancelled) << "cancelled after " << after << " reports";
    EXPECT_LE(static_cast<int>(sink.m_fractions.size()), std::max(after, 1)) << "kept working after the cancel";
  }
}

Eigen::MatrixXd randomOrthogonal(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd g(n, n);
  for (int i = 0; i < g.size(); ++i) g.data()[i] = normal(rng);
  return Eigen::HouseholderQR<Eigen::MatrixXd>(g).householderQ();
}

TEST(RotationAlignment, IndicatorsAlignAndNoiseDoesNot) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> magnitude(0.5, 2.0);
  constexpr int kRows = 400, kColumns = 5;
  Eigen::MatrixXd indicators = Eigen::MatrixXd::Zero(kRows, kColumns);
  for (int i = 0; i < kRows; ++i) indicators(i, (i * 7) % kColumns) = magnitude(rng);
  EXPECT_NEAR(rotationAlignmentQuality(indicators), 1.0, 1e-12);
  const Eigen::MatrixXd mixed = indicators * randomOrthogonal(kColumns, rng);
  EXPECT_LT(
      1.0 - (mixed.rowwise().squaredNorm().array() / mixed.cwiseAbs2().rowwise().maxCoeff().array()).mean() / kColumns,
      0.8);                                            // the input itself is far from aligned …
  EXPECT_GT(rotationAlignmentQuality(mixed), 0.9999);  // … but a rotation aligns it

  std::normal_distribution<double> normal;
  Eigen::MatrixXd noise(kRows, kColumns);
  for (int i = 0; i < noise.size(); ++i) noise.data()[i] = normal(rng);
  const double noiseQuality = rotationAlignmentQuality(noise);
  EXPECT_LT(noiseQuality, 0.9);
  EXPECT_GT(noiseQuality, 1.0 / kColumns);

  EXPECT_EQ(rotationAlignmentQuality(Eigen::MatrixXd::Random(10, 1)), 1.0);
}

TEST(KMeans, RecoversSeparatedBlobsDeterministically) {
  std::mt19937_64 rng(31);
  std::normal_distribution<double> normal(0.0, 0.3);
  const std::vector<Eigen::Vector3d> centres = {{0, 0, 0}, {5, 0, 0}, {0, 5, 0}, {0, 0, 5}};
  constexpr int kPerBlob = 150;
  Eigen::MatrixXd points(kPerBlob * 4, 3);
  std::vector<int> blob(kPerBlob * 4);
  for (int i = 0; i < points.rows(); ++i) {
    blob[i] = (i * 3) % 4;  // blobs interleaved, blob of the first point is 0, then 3, 2, 1
    points.row(i) = centres[blob[i]] + Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  }
  const std::vector<int> labels = kMeans(points, 4, 10, 7);
  EXPECT_TRUE(matchesBlocks(labels, blob));
  // Labels are numbered by first sample: 0 for the first point's cluster, then in order of appearance.
  ASSERT_EQ(labels.size(), blob.size());
  EXPECT_EQ(labels[0], 0);
  EXPECT_EQ(labels[1], 1);
  EXPECT_EQ(labels[2], 2);
  EXPECT_EQ(labels[3], 3);
  EXPECT_EQ(kMeans(points, 4, 10, 7), labels);
  EXPECT_EQ(kMeans(points, 4, 10, 12345), labels);  // another seed, same (relabelled) partition
  EXPECT_EQ(kMeans(points, 1, 3, 7), std::vector<int>(blob.size(), 0));
  EXPECT_THROW((void)kMeans(points, 0, 3, 7), ParameterError);
}

TEST(KMeans, MoreClustersThanDistinctPoints) {
  Eigen::MatrixXd points(6, 2);
  points << 0, 0, 0, 0, 1, 1, 1, 1, 0, 0, 1, 1;
  const std::vector<int> labels = kMeans(points, 4, 5, 3);
  EXPECT_EQ(labels, (std::vector<int>{0, 0, 1, 1, 0, 1}));
}

}  // namespace
}  // namespace symskel::core
