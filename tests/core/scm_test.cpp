#include "symskel/core/scm.h"

#include "fixtures.h"

#include <gtest/gtest.h>

namespace symskel::core {
namespace {

class ScmOnAY : public ::testing::Test {
 protected:
  void SetUp() override {
    skeleton = testfix::ySkeleton();
    // Three samples around arm tip 1, three around arm tip 2, two around the stem tip 3.
    for (int k = 0; k < 3; ++k) {
      samples.push_back(skeleton.nodes[1] + Vec3(0.01 * k, 0.02, 0));
      sampleNode.push_back(1);
    }
    for (int k = 0; k < 3; ++k) {
      samples.push_back(skeleton.nodes[2] + Vec3(-0.01 * k, 0.02, 0));
      sampleNode.push_back(2);
    }
    for (int k = 0; k < 2; ++k) {
      samples.push_back(skeleton.nodes[3] + Vec3(0.02 * k, 0, 0.01));
      sampleNode.push_back(3);
    }
    electors.electors.push_back({{1, 2}, {{1, 2}}, 0.5});
    electors.electors.push_back({{1, 2}, {{1, 2}, {0, 3}}, 0.2});
    votes.symmetricPairs.push_back({{1, 2}, 2});
    options.neighbourhood = Neighbourhood::Knn;
    options.k = 3;
    options.axisPairs = false;
  }
  Skeleton skeleton;
  std::vector<Vec3> samples;
  std::vector<int> sampleNode;
  ElectorResult electors;
  VoteResult votes;
  ScmOptions options;
};

TEST_F(ScmOnAY, SymmetricNodePairLinksTheirNeighbourhoodsOnly) {
  const ScmResult scm = buildScm(samples, sampleNode, skeleton, electors, votes, options);
  ASSERT_EQ(scm.matrix.rows(), 8);
  // D_{1,2} is the smaller of the two electors' deviations.
  ASSERT_EQ(scm.nodePairDissimilarity.size(), 1u);
  EXPECT_DOUBLE_EQ(scm.nodePairDissimilarity[0].second, 0.2);
  // Every arm-1 sample pairs with every arm-2 sample: one relevant pair each, so D = 0.2 = D_max and
  // C = exp(−(1/σ)²).
  const double expected = std::exp(-std::pow(1.0 / 0.3, 2));
  for (int i = 0; i < 3; ++i) {
    for (int j = 3; j < 6; ++j) {
      EXPECT_NEAR(scm.matrix.coeff(i, j), expected, 1e-12);
      EXPECT_NEAR(scm.matrix.coeff(j, i), expected, 1e-12);
    }
    EXPECT_EQ(scm.matrix.coeff(i, (i + 1) % 3), 0.0);  // same side: structural zero
    EXPECT_EQ(scm.matrix.coeff(i, 6), 0.0);
  }
  for (int i = 0; i < 8; ++i) EXPECT_EQ(scm.matrix.coeff(i, i), 1.0);
  EXPECT_EQ(scm.nonZeros, 18u);
  EXPECT_EQ(scm.coveredSamples, 6);
  EXPECT_NEAR(scm.maxDissimilarity, 0.2, 1e-6);
}

TEST_F(ScmOnAY, AxisPairsLinkSamplesAroundAnAxisNode) {
  options.axisPairs = true;
  votes.axisNodes = {3};
  const ScmResult scm = buildScm(samples, sampleNode, skeleton, electors, votes, options);
  EXPECT_GT(scm.matrix.coeff(6, 7), 0.0);
  EXPECT_EQ(scm.coveredSamples, 8);
}

TEST_F(ScmOnAY, ElectorPairSourceAddsEveryElectorPair) {
  options.pairSource = ScmPairSource::Electors;
  const ScmResult scm = buildScm(samples, sampleNode, skeleton, electors, votes, options);
  EXPECT_EQ(scm.nodePairDissimilarity.size(), 2u);  // {0,3} and {1,2}
}

TEST_F(ScmOnAY, MappedNeighbourhoodsUseTheSkeletonMap) {
  options.neighbourhood = Neighbourhood::Mapped;
  const ScmResult scm = buildScm(samples, sampleNode, skeleton, electors, votes, options);
  EXPECT_GT(scm.matrix.coeff(0, 3), 0.0);
  EXPECT_EQ(scm.matrix.coeff(0, 6), 0.0);
}

// Beyond the paper (scale): with maxSamples the SCM is the one of the first samples alone.
TEST_F(ScmOnAY, MaxSamplesSpansTheFirstSamplesOnly) {
  options.neighbourhood = Neighbourhood::Mapped;
  options.maxSamples = 5;
  const ScmResult capped = buildScm(samples, sampleNode, skeleton, electors, votes, options);
  ASSERT_EQ(capped.matrix.rows(), 5);
  ASSERT_EQ(capped.matrix.cols(), 5);
  // Arm 1's three samples with the two of arm 2 among the first five, both ways.
  EXPECT_EQ(capped.nonZeros, 12u);
  EXPECT_EQ(capped.coveredSamples, 5);
  options.maxSamples = 0;
  const ScmResult first = buildScm({samples.begin(), samples.begin() + 5}, {sampleNode.begin(), sampleNode.begin() + 5},
                                   skeleton, electors, votes, options);
  EXPECT_EQ(Eigen::MatrixXd(capped.matrix), Eigen::MatrixXd(first.matrix));
  const ScmResult all = buildScm(samples, sampleNode, skeleton, electors, votes, options);
  EXPECT_EQ(all.matrix.rows(), 8);
}

}  // namespace
}  // namespace symskel::core
