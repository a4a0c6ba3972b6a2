#include "symskel/core/voting.h"

#include "fixtures.h"
#include "symskel/core/skeleton_refine.h"

#include <gtest/gtest.h>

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
  const VoteResult votes = voteNodePairs(electors, d, refined.spacing, VoteOptions{});
  ASSERT_FALSE(votes.axisNodes.empty());
  for (int v : votes.axisNodes) EXPECT_NEAR(nodes[v].x(), 0.0, 1e-9) << v;  // the stem and the junction
  int stemNodes = 0;
  for (const Vec3& p : nodes) stemNodes += std::abs(p.x()) < 1e-9 ? 1 : 0;
  EXPECT_EQ(static_cast<int>(votes.axisNodes.size()), stemNodes);
  const auto partners = nodePartners(votes, refined.skeleton.nodeCount());
  EXPECT_EQ(partners[votes.axisNodes.front()].back(), votes.axisNodes.front());
}

}  // namespace
}  // namespace symskel::core
