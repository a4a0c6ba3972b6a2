// The dense reference path (scm.dense: Eq. 3 over all M² point pairs into a dense matrix; spectral.dense: the
// dense symmetric eigensolver) against the sparse path, on a small seeded synthetic humanoid: the same SCM entry
// by entry, the same eigenvalues, SFE distances and cluster count, and through the whole pipeline the same symmetric
// node pairs and point map.
#include "symskel/core/pipeline.h"
#include "symskel/core/scm.h"
#include "symskel/core/spectral.h"
#include "symskel/testing/synthetic_shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace symskel::core {
namespace {

using testing::makeHumanoid;
using testing::SyntheticOptions;
using testing::SyntheticShape;

PipelineInputs humanoidInputs() {
  SyntheticOptions options;
  options.points = 2000;
  options.seed = 3;
  SyntheticShape shape = makeHumanoid(options);
  PipelineInputs inputs;
  inputs.cloud = std::move(shape.cloud);
  inputs.skeleton = std::move(shape.skeleton);
  inputs.surfaceMap = std::move(shape.surfaceMap);
  return inputs;
}

Params smallParams() {
  Params params;
  params.sampling.sampleCount = 400;
  return params;
}

/// The sparse run's stages, computed once for all tests.
const DetectionResult& sparseRun() {
  static const DetectionResult result = detectSymmetry(humanoidInputs(), smallParams());
  return result;
}

void expectSameMatrix(const ScmResult& sparse, const ScmResult& dense) {
  ASSERT_EQ(sparse.matrix.rows(), dense.matrix.rows());
  EXPECT_EQ(sparse.nonZeros, dense.nonZeros);
  EXPECT_EQ(sparse.coveredSamples, dense.coveredSamples);
  EXPECT_NEAR(sparse.maxDissimilarity, dense.maxDissimilarity, 1e-12 * sparse.maxDissimilarity);
  const Eigen::MatrixXd a(sparse.matrix);
  const Eigen::MatrixXd b(dense.matrix);
  int patternDifferences = 0;
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i) patternDifferences += (a(i, j) != 0) != (b(i, j) != 0) ? 1 : 0;
  EXPECT_EQ(patternDifferences, 0);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9);
}

class DenseScm : public ::testing::TestWithParam<std::tuple<Neighbourhood, ScmPairSource, Blending, bool>> {};

TEST_P(DenseScm, HasTheEntriesOfTheSparseAssembly) {
  const DetectionResult& run = sparseRun();
  ASSERT_TRUE(run.complete);
  ScmOptions options;
  std::tie(options.neighbourhood, options.pairSource, options.blending, options.axisPairs) = GetParam();
  const auto build = [&](bool dense) {
    ScmOptions o = options;
    o.dense = dense;
    return buildScm(run.sampling->positions, run.sampling->sampleNode, run.skeleton->refined.skeleton, *run.electors,
                    *run.votes, o);
  };
  const ScmResult sparse = build(false);
  ASSERT_GT(sparse.nonZeros, 1000u);  // a real SCM, not a trivial one
  expectSameMatrix(sparse, build(true));
}

INSTANTIATE_TEST_SUITE_P(
    Options, DenseScm,
    ::testing::Values(std::make_tuple(Neighbourhood::Mapped, ScmPairSource::Symmetric, Blending::NormalisedMean, true),
                      std::make_tuple(Neighbourhood::Knn, ScmPairSource::Electors, Blending::Paper, false),
                      std::make_tuple(Neighbourhood::Knn, ScmPairSource::Symmetric, Blending::NormalisedMean, true)));

TEST(DenseSpectral, GivesTheEigenvaluesAndClustersOfLanczos) {
  const DetectionResult& run = sparseRun();
  ASSERT_TRUE(run.scm);
  SpectralOptions options = smallParams().spectral;
  const SpectralResult sparse = spectralAnalysis(run.scm->matrix, options);
  options.dense = true;
  const SpectralResult dense = spectralAnalysis(run.scm->matrix, options);
  ASSERT_EQ(sparse.eigenvalues.size(), dense.eigenvalues.size());
  ASSERT_GE(sparse.eigenvalues.size(), 10u);
  for (std::size_t k = 0; k < sparse.eigenvalues.size(); ++k)
    EXPECT_NEAR(sparse.eigenvalues[k], dense.eigenvalues[k], 1e-6) << "eigenvalue " << k;
  // The embeddings are isometric (eigenvector signs and bases of repeated eigenvalues may differ): SFE distances
  // agree to rounding.
  ASSERT_EQ(sparse.embedding.rows(), dense.embedding.rows());
  double largest = 0;
  double error = 0;
  for (Eigen::Index i = 0; i < sparse.embedding.rows(); ++i)
    for (Eigen::Index j = i + 1; j < sparse.embedding.rows(); ++j) {
      const double ds = (sparse.embedding.row(i) - sparse.embedding.row(j)).norm();
      const double dd = (dense.embedding.row(i) - dense.embedding.row(j)).norm();
      largest = std::max(largest, ds);
      error = std::max(error, std::abs(ds - dd));
    }
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(error, 1e-8 * largest);
  EXPECT_GE(sparse.clusterCount, 2);
  EXPECT_EQ(sparse.clusterCount, dense.clusterCount);
  ASSERT_EQ(sparse.countScores.size(), dense.countScores.size());
  for (std::size_t c = 0; c < sparse.countScores.size(); ++c)
    EXPECT_NEAR(sparse.countScores[c], dense.countScores[c], 1e-6) << "count " << c + 1;
  // The labels themselves are not compared: k-means on a mirror-symmetric shape has nearly tied optima, and
  // embeddings equal to 1e-11 (even one exactly rotated) can end in different ones (measured: 278 of 400
  // samples relabelled, inertia 229.6 against 231.9).
}

TEST(DensePipeline, AgreesWithTheSparsePipeline) {
  const DetectionResult& sparse = sparseRun();
  Params params = smallParams();
  params.scm.dense = true;
  params.spectral.dense = true;
  const DetectionResult dense = detectSymmetry(humanoidInputs(), params);
  ASSERT_TRUE(dense.complete);
  // The symmetric node pairs come before the SCM: identical by construction.
  ASSERT_EQ(sparse.votes->symmetricPairs.size(), dense.votes->symmetricPairs.size());
  for (std::size_t k = 0; k < sparse.votes->symmetricPairs.size(); ++k)
    EXPECT_EQ(sparse.votes->symmetricPairs[k].pair, dense.votes->symmetricPairs[k].pair);
  EXPECT_EQ(sparse.stats.scmNonZeros, dense.stats.scmNonZeros);
  const auto& a = sparse.pointMap->partnerPoint;
  const auto& b = dense.pointMap->partnerPoint;
  ASSERT_EQ(a.size(), b.size());
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += a[i] == b[i] ? 1 : 0;
  EXPECT_GE(static_cast<double>(same), 0.99 * static_cast<double>(a.size()));
  EXPECT_EQ(sparse.stats.clusterCount, dense.stats.clusterCount);
}

}  // namespace
}  // namespace symskel::core
