#include "symskel/core/electors.h"

#include "fixtures.h"
#include "symskel/core/error.h"
#include "symskel/core/skeleton_refine.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace symskel::core {
namespace {

TEST(Electors, PairDistanceOfEq2ByHand) {
  const Eigen::MatrixXd d = geodesicDistances(testfix::ySkeleton());
  const double r2 = std::sqrt(2.0);
  // {1,2} vs {1,3}: d(1,1) − d(2,3) = −(√2 + 1.5), d(1,3) − d(2,1) = 1.5 − √2.
  EXPECT_NEAR(pairDistance(d, {1, 2}, {1, 3}, DeviationForm::Absolute), r2 + 1.5, 1e-12);
  EXPECT_NEAR(pairDistance(d, {1, 2}, {1, 3}, DeviationForm::Signed), 1.5 - r2, 1e-12);
  // {1,3} vs {0,3}: d(1,0) − d(3,3) = √2, d(1,3) − d(3,0) = √2.
  EXPECT_NEAR(pairDistance(d, {1, 3}, {0, 3}, DeviationForm::Absolute), r2, 1e-12);
  // Mirror pairs agree exactly.
  EXPECT_NEAR(pairDistance(d, {1, 2}, {0, 0}, DeviationForm::Absolute), 0.0, 1e-12);
}

TEST(Electors, Eq1IsSymmetricInTheSupportingPair) {
  const Eigen::MatrixXd d = geodesicDistances(testfix::ySkeleton());
  EXPECT_TRUE(supportsEachOther(d, {1, 2}, {0, 0}, 1e-9));
  EXPECT_TRUE(supportsEachOther(d, {1, 2}, {3, 3}, 1e-9));
  EXPECT_FALSE(supportsEachOther(d, {1, 2}, {1, 3}, 0.01));
  EXPECT_EQ(supportsEachOther(d, {1, 3}, {0, 2}, 0.01), supportsEachOther(d, {1, 3}, {2, 0}, 0.01));
}

class RefinedY : public ::testing::Test {
 protected:
  void SetUp() override {
    refined = refineSkeleton(testfix::ySkeleton(), RefineOptions{0.05});
    geodesics = geodesicDistances(refined.skeleton);
    topology = analyseTopology(refined.skeleton);
    // Mirror of a node: x → −x.
    const auto& nodes = refined.skeleton.nodes;
    for (int i = 0; i < refined.skeleton.nodeCount(); ++i) {
      for (int j = 0; j < refined.skeleton.nodeCount(); ++j) {
        const Vec3 m(-nodes[j].x(), nodes[j].y(), nodes[j].z());
        if (i < j && (nodes[i] - m).norm() < 1e-9) mirrorPairs.push_back({i, j});
      }
    }
  }
  RefinedSkeleton refined;
  Eigen::MatrixXd geodesics;
  SkeletonTopology topology;
  PairList mirrorPairs;
};

TEST_F(RefinedY, BranchFilterRemovesPairsOnOneBranch) {
  const PairList all = allNodePairs(refined.skeleton.nodeCount());
  EXPECT_EQ(all.size(),
            static_cast<std::size_t>(refined.skeleton.nodeCount() * (refined.skeleton.nodeCount() - 1) / 2));
  const PairList kept = branchFilter(all, topology, BranchOptions{});
  for (const NodePair& pair : kept) EXPECT_FALSE(shareBranch(topology, pair.a, pair.b));
  for (const NodePair& pair : mirrorPairs) EXPECT_NE(std::find(kept.begin(), kept.end(), pair), kept.end());
  EXPECT_EQ(branchFilter(all, topology, BranchOptions{false}).size(), all.size());
}

TEST_F(RefinedY, MirrorPairsSupportEachOtherAndBecomeElectors) {
  ASSERT_GE(mirrorPairs.size(), 10u);
  // Candidates: the mirror pairs plus some arm–stem pairs that are not symmetric.
  PairList candidates = mirrorPairs;
  const int stemTip = 3;
  candidates.push_back(makePair(1, stemTip));
  const ElectorResult result = selectElectors(candidates, geodesics, refined.spacing, SupportOptions{});
  EXPECT_EQ(result.survivors.size(), mirrorPairs.size());
  EXPECT_EQ(std::find(result.survivors.begin(), result.survivors.end(), makePair(1, stemTip)), result.survivors.end());
  for (const Elector& elector : result.electors) {
    EXPECT_EQ(elector.pairs.front(), elector.seed);
    EXPECT_EQ(elector.pairs.size(), mirrorPairs.size());  // seed + every other mirror pair
    // Eq. 2: mean pair distance over all pairs of pairs, which is 0 for exact mirror pairs.
    EXPECT_NEAR(elector.deviation, 0.0, 1e-9);
  }
}

// The supporter lists are what a skeleton far denser than h fills the memory with: over the limit the filter
// stops with a message instead (measured: a 5,000-node skeleton without decimation reached 23 GB and was killed).
TEST_F(RefinedY, SupporterListsOverTheMemoryLimitStopTheFilterWithAMessage) {
  const ElectorResult unlimited = selectElectors(mirrorPairs, geodesics, refined.spacing, SupportOptions{});
  std::size_t entries = 0;
  for (const Elector& elector : unlimited.electors) entries += elector.pairs.size() - 1;
  ASSERT_GT(entries, 10u);
  const std::uint64_t tooSmall = entries * sizeof(NodePair);  // the limit allows half of that (growth slack)
  try {
    (void)selectElectors(mirrorPairs, geodesics, refined.spacing, SupportOptions{}, nullptr, tooSmall);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("Symmetry-Support filter"), std::string::npos) << error.what();
  }
  const ElectorResult enough =
      selectElectors(mirrorPairs, geodesics, refined.spacing, SupportOptions{}, nullptr, 4 * tooSmall);
  EXPECT_EQ(enough.survivors, unlimited.survivors);
}

TEST_F(RefinedY, DeviationIsTheMeanPairDistance) {
  // A sloppy candidate set: mirror pairs shifted by one node on one side support each other only within ε.
  SupportOptions options;
  options.tolerance = 3.0;  // 3 h: lets near-mirror pairs support each other
  PairList candidates = mirrorPairs;
  candidates.push_back(makePair(1, 2));
  const ElectorResult result = selectElectors(candidates, geodesics, refined.spacing, options);
  ASSERT_FALSE(result.electors.empty());
  for (const Elector& elector : result.electors) {
    double sum = 0;
    int terms = 0;
    for (std::size_t i = 0; i < elector.pairs.size(); ++i) {
      for (std::size_t j = i + 1; j < elector.pairs.size(); ++j) {
        sum += pairDistance(geodesics, elector.pairs[i], elector.pairs[j], DeviationForm::Absolute);
        ++terms;
      }
    }
    EXPECT_NEAR(elector.deviation, terms > 0 ? sum / terms : 0.0, 1e-12);
  }
  EXPECT_NEAR(result.epsilon, 3.0 * refined.spacing, 1e-12);
}

TEST_F(RefinedY, SupportThresholdAndSwitch) {
  SupportOptions strict;
  strict.fraction = 0.5;  // needs support from half of all node pairs: nobody has that
  EXPECT_TRUE(selectElectors(mirrorPairs, geodesics, refined.spacing, strict).survivors.empty());
  strict.enabled = false;  // disabled: every candidate becomes an elector
  EXPECT_EQ(selectElectors(mirrorPairs, geodesics, refined.spacing, strict).survivors.size(), mirrorPairs.size());
  SupportOptions all;
  all.domain = SupportDomain::AllPairs;
  const ElectorResult overAll = selectElectors(mirrorPairs, geodesics, refined.spacing, all);
  // Counted over all C(N, 2) pairs the support can only grow (sliding pairs around the junction join in).
  ASSERT_EQ(overAll.electors.size(), mirrorPairs.size());
  EXPECT_GE(overAll.electors.front().pairs.size(), mirrorPairs.size());
}

TEST(Filters, SimilarityAndProfileThresholdsAreRelative) {
  NodeFeatures f;
  f.sdf = {1.0, 1.04, 1.2, 2.0};
  f.sdfMax = 2.0;
  f.profiles = Eigen::MatrixXd(4, 1);
  f.profiles << 0.0, 0.05, 0.5, 1.0;
  f.maxProfileDifference = 1.0;
  const PairList all = allNodePairs(4);
  // |ΔSDF| < 0.05 · 2 = 0.1: {0,1} (0.04) only.
  EXPECT_EQ(similarityFilter(all, f, SimilarityOptions{}), PairList({{0, 1}}));
  EXPECT_EQ(similarityFilter(all, f, SimilarityOptions{true, 0.15}), PairList({{0, 1}, {0, 2}, {1, 2}}));
  EXPECT_EQ(similarityFilter(all, f, SimilarityOptions{false, 0.05}).size(), all.size());
  // ‖Δprofile‖ < 0.1 · 1: {0,1} only.
  EXPECT_EQ(profileFilter(all, f, ProfileOptions{}), PairList({{0, 1}}));
}

}  // namespace
}  // namespace symskel::core
