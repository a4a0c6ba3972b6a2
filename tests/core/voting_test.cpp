#include "symskel/core/voting.h"

#include "fixtures.h"
#include "symskel/core/skeleton_refine.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace symskel::core {
namespace {

TEST(Voting, EveryElectorVotesForEachOfItsPairs) {
  const Eigen::MatrixXd d = geodesicDistances(testfix::ySkeleton());
  ElectorResult electors;
  electors.electors.push_back({{1, 2}, {{1, 2}, {0, 3}}, 0.0});
  electors.electors.push_back({{0, 3}, {{0, 3}, {1, 2}}, 0.0});
  electors.electors.push_back({{1, 3}, {{1, 3}}, 0.0});
  VoteOptions options;
  options.detectAxis = false;
  options.rowRatio = 0;
  options.consistencyShare = 0;
  const VoteResult votes = voteNodePairs(electors, d, 0.1, options);
  EXPECT_EQ(votes.votes(1, 2), 2);
  EXPECT_EQ(votes.votes(2, 1), 2);
  EXPECT_EQ(votes.votes(0, 3), 2);
  EXPECT_EQ(votes.votes(1, 3), 1);
  EXPECT_EQ(votes.maxVotes, 2);
  // > 0.5 · 2 = 1: {1,3} with exactly one vote is out.
  ASSERT_EQ(votes.symmetricPairs.size(), 2u);
  EXPECT_EQ(votes.symmetricPairs[0].pair, NodePair({0, 3}));
  options.threshold = 0.1;  // the paper's threshold keeps it
  EXPECT_EQ(voteNodePairs(electors, d, 0.1, options).symmetricPairs.size(), 3u);
}

TEST(Voting, RowRatioAndConsistencyDropLocallyStrongButWrongPairs) {
  const Eigen::MatrixXd d = geodesicDistances(testfix::stickFigure());
  // Hands {3,4} and feet {5,6} are true pairs and support each other; {3,6} (left hand, right foot) is voted
  // as often but agrees with neither; {2,3} is weaker than node 3's best pair.
  ElectorResult electors;
  for (int k = 0; k < 4; ++k) electors.electors.push_back({{3, 4}, {{3, 4}, {5, 6}}, 0.0});
  for (int k = 0; k < 4; ++k) electors.electors.push_back({{3, 6}, {{3, 6}}, 0.0});
  for (int k = 0; k < 3; ++k) electors.electors.push_back({{2, 3}, {{2, 3}}, 0.0});
  VoteOptions options;
  options.detectAxis = false;
  options.consistencyShare = 0;
  options.rowRatio = 0;
  EXPECT_EQ(voteNodePairs(electors, d, 0.05, options).symmetricPairs.size(), 4u);
  options.rowRatio = 0.9;  // {2,3} has 3 votes, node 3's best has 4
  EXPECT_EQ(voteNodePairs(electors, d, 0.05, options).symmetricPairs.size(), 3u);
  options.consistencyShare = 0.5;  // {3,6} satisfies Eq. 1 with neither {3,4} nor {5,6}
  const VoteResult votes = voteNodePairs(electors, d, 0.05, options);
  ASSERT_EQ(votes.symmetricPairs.size(), 2u);
  EXPECT_EQ(votes.symmetricPairs[0].pair, NodePair({3, 4}));
  EXPECT_EQ(votes.symmetricPairs[1].pair, NodePair({5, 6}));
}

TEST(Voting, KeepsEachLimbsPairsWhenTheLimbsDisagree) {
  // A tree: junction 0; arms 1-2-3 and 4-5-6 at distances 1, 2, 3 from it; legs 7-8 at 1, 2 and 9-10 at 1.5,
  // 2.5 (an off-centre junction, as extracted skeletons have). The arm pairs agree among themselves, the leg
  // pairs among themselves, not across (|d(1,7) − d(4,9)| = 0.5). {1,8} agrees with nothing.
  const std::vector<double> along = {0, 1, 2, 3, 1, 2, 3, 1, 2, 1.5, 2.5};
  const std::vector<int> branch = {0, 1, 1, 1, 2, 2, 2, 3, 3, 4, 4};
  Eigen::MatrixXd d(11, 11);
  for (int i = 0; i < 11; ++i) {
    for (int j = 0; j < 11; ++j) {
      d(i, j) = branch[i] == branch[j] ? std::abs(along[i] - along[j]) : along[i] + along[j];
    }
  }
  ElectorResult electors;
  for (const NodePair pair :
       {NodePair{1, 4}, NodePair{2, 5}, NodePair{3, 6}, NodePair{7, 9}, NodePair{8, 10}, NodePair{1, 8}}) {
    electors.electors.push_back({pair, {pair}, 0.0});
  }
  VoteOptions options;
  options.detectAxis = false;
  options.rowRatio = 0;
  options.consistencyShare = 0.5;
  const VoteResult votes = voteNodePairs(electors, d, 0.1, options);  // Eq. 1 within 2 × 0.1
  std::vector<NodePair> kept;
  for (const VotedPair& pair : votes.symmetricPairs) kept.push_back(pair.pair);
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(kept, (std::vector<NodePair>{{1, 4}, {2, 5}, {3, 6}, {7, 9}, {8, 10}}));
}

TEST(Voting, AxisNodesAreEquidistantFromSymmetricPairs) {
  const RefinedSkeleton refined = refineSkeleton(testfix::ySkeleton(), RefineOptions{0.05});
  const Eigen::MatrixXd d = geodesicDistances(refined.skeleton);
  const auto& nodes = refined.skeleton.nodes;
  ElectorResult electors;
  Elector elector;
  for (int i = 0; i < refined.skeleton.nodeCount(); ++i) {
    for (int j = i + 1; j < refined.skeleton.nodeCount(); ++j) {
      if ((nodes[i] - Vec3(-nodes[j].x(), nodes[j].y(), nodes[j].z())).norm() < 1e-9) elector.pairs.push_back({i, j});
    }
  }
  elector.seed = elector.pairs.front();
  electors.electors = {elector};
  const VoteOptions options;
  const VoteResult votes = voteNodePairs(electors, d, refined.spacing, options);
  ASSERT_FALSE(votes.axisNodes.empty());
  // Every stem node (x = 0) is on the axis; an arm node only within axisTolerance / 2 spacings of the junction,
  // where |d(v, L_i) − d(v, R_i)| = 2·d(v, junction) ≤ axisTolerance · h.
  for (int v = 0; v < refined.skeleton.nodeCount(); ++v) {
    const bool onAxis = std::find(votes.axisNodes.begin(), votes.axisNodes.end(), v) != votes.axisNodes.end();
    if (std::abs(nodes[v].x()) < 1e-9) EXPECT_TRUE(onAxis) << v;
    if (onAxis && std::abs(nodes[v].x()) > 1e-9)
      EXPECT_LE(d(v, 0), 0.5 * options.axisTolerance * refined.spacing * 1.01) << v;
  }
  const auto partners = nodePartners(votes, refined.skeleton.nodeCount());
  EXPECT_EQ(partners[votes.axisNodes.front()].back(), votes.axisNodes.front());
}

}  // namespace
}  // namespace symskel::core
