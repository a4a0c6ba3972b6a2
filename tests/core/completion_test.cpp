#include "symskel/core/completion.h"

#include "fixtures.h"
#include "symskel/core/error.h"
#include "symskel/core/hole_finding.h"
#include "symskel/core/pipeline.h"
#include "symskel/core/point_index.h"
#include "symskel/core/skeleton_choice.h"
#include "symskel/core/skeleton_refine.h"
#include "symskel/core/surface_map.h"
#include "symskel/testing/synthetic_shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace symskel::core {
namespace {

using testing::makeHumanoid;
using testing::makeQuadruped;
using testing::SyntheticOptions;
using testing::SyntheticShape;

using testing::makeHumanoid;
using testing::makeQuadruped;
using testing::SyntheticOptions;
using testing::SyntheticShape;

/// A synthetic shape with the points inside a ball cut away; the removed true points are kept.
struct CutShape {
  SyntheticShape full;
  PointCloud holed;
  std::vector<int> surfaceMap;  ///< the holed points' input nodes
  std::vector<Vec3> removed;
  Vec3 centre = Vec3::Zero();
  double radius = 0;
  int foot = -1;  ///< the terminal node of the cut limb
};

/// The lowest terminal node (a foot; a hind foot, z ≤ 0, when `hind`).
int lowestFoot(const Skeleton& skeleton, bool hind) {
  std::vector<int> degree(skeleton.nodes.size(), 0);
  for (const auto& [a, b] : skeleton.edges) ++degree[a], ++degree[b];
  int foot = -1;
  for (int v = 0; v < skeleton.nodeCount(); ++v) {
    const Vec3& p = skeleton.nodes[v];
    if (degree[v] != 1 || (hind && p.z() > 0)) continue;
    if (foot < 0 || p.y() < skeleton.nodes[foot].y()) foot = v;
  }
  return foot;
}

/// Cuts the ball of `radius` about the middle of the bone ending in the lowest terminal node (a foot; a hind foot
/// for the quadruped when `hind`): a limb segment.
CutShape cutLowerLimb(SyntheticShape shape, double radius, bool hind) {
  const Skeleton& skeleton = shape.skeleton;
  const int foot = lowestFoot(skeleton, hind);
  int bone = -1;
  for (std::size_t e = 0; e < skeleton.edges.size(); ++e) {
    if (skeleton.edges[e].second == foot) bone = static_cast<int>(e);
  }
  EXPECT_GE(bone, 0);
  CutShape cut;
  cut.foot = foot;
  cut.centre = 0.5 * (skeleton.nodes[skeleton.edges[bone].first] + skeleton.nodes[foot]);
  cut.radius = radius;
  for (std::size_t i = 0; i < shape.cloud.size(); ++i) {
    const Vec3& p = shape.cloud.points[i];
    if ((p - cut.centre).norm() <= radius) {
      cut.removed.push_back(p);
      EXPECT_EQ(shape.pointBone[i], bone) << "the cut must remove one limb segment only";
      continue;
    }
    cut.holed.points.push_back(p);
    cut.holed.normals.push_back(shape.cloud.normals[i]);
    cut.surfaceMap.push_back(shape.surfaceMap[i]);
  }
  cut.full = std::move(shape);
  return cut;
}

struct Figures {
  double meanToRemoved = 0;  ///< mean distance from the new points to the removed true points, / diagonal
  double covered = 0;        ///< share of removed points with a new point within 2 × mean spacing
  double worst = 0;          ///< largest distance from a new point to the true surface, / diagonal
  double densityRatio = 0;   ///< new points / removed points
};

Figures measure(const CutShape& cut, const CompletionResult& completion) {
  Figures f;
  const double diagonal = boundingBox(cut.full.cloud.points).diagonal();
  const double spacing = testing::meanSpacing(cut.holed.points);
  if (completion.points.empty()) return f;
  const PointIndex removed(cut.removed);
  const PointIndex truth(cut.full.cloud.points);
  const PointIndex added(completion.points);
  double sum = 0;
  for (const Vec3& p : completion.points) {
    sum += (cut.removed[removed.nearest(p)] - p).norm();
    f.worst = std::max(f.worst, (cut.full.cloud.points[truth.nearest(p)] - p).norm());
  }
  f.meanToRemoved = sum / static_cast<double>(completion.points.size()) / diagonal;
  f.worst /= diagonal;
  int covered = 0;
  for (const Vec3& p : cut.removed) covered += (completion.points[added.nearest(p)] - p).norm() <= 2 * spacing;
  f.covered = static_cast<double>(covered) / static_cast<double>(cut.removed.size());
  f.densityRatio = static_cast<double>(completion.points.size()) / static_cast<double>(cut.removed.size());
  return f;
}

DetectionResult detectOn(const CutShape& cut, Stage last = Stage::Vote) {
  Pipeline pipeline;
  auto inputs = std::make_shared<PipelineInputs>();
  inputs->cloud = cut.holed;
  inputs->skeleton = cut.full.skeleton;
  inputs->surfaceMap = cut.surfaceMap;
  pipeline.setInputs(inputs);
  Params params;
  params.sampling.sampleCount = 800;
  pipeline.setParams(params);
  return pipeline.run(nullptr, last);  // completion needs the node pairs; the point map adds mapped pairs
}

void expectPaperFigures(const Figures& f, const char* what) {
  std::cout << what << ": mean distance " << f.meanToRemoved * 100 << "% of the diagonal, covered " << f.covered * 100
            << "%, worst " << f.worst * 100 << "%, new/removed " << f.densityRatio << '\n';
  EXPECT_LE(f.meanToRemoved, 0.01) << what;
  EXPECT_GE(f.covered, 0.90) << what;
  EXPECT_LE(f.worst, 0.03) << what;
  EXPECT_GT(f.densityRatio, 0.5) << what;  // at the cloud's density, neither a sprinkle ...
  EXPECT_LT(f.densityRatio, 1.6) << what;  // ... nor doubled
}

TEST(Completion, OnAMirrorSymmetricYTheTransportIsExactlyTheReflection) {
  // The arms of the Y are mirror images (x → −x) and straight, so only the axis nodes (the stem) fix the mirror
  // plane; mirror, rotation-minimising transport and the plane fit must then compose to the reflection itself.
  const Skeleton y = testfix::ySkeleton();
  const RefinedSkeleton refined = refineSkeleton(y, {.spacingFraction = 0.02});
  const auto mirror = [](const Vec3& p) { return Vec3(-p.x(), p.y(), p.z()); };
  PointCloud cloud;
  const Vec3 centre(0.5, 0.5, 0);
  for (const Vec3& p : testfix::tubeCloud(y, 0.1, 3000, 3)) {
    if (p.x() >= 0) continue;
    for (const Vec3& q : {p, mirror(p)}) {
      if ((q - centre).norm() > 0.15) cloud.points.push_back(q);
    }
  }
  const std::vector<Vec3>& nodes = refined.skeleton.nodes;
  const PointIndex nodeIndex(nodes);
  std::vector<VotedPair> pairs;
  std::vector<int> axis;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
    if (std::abs(nodes[i].x()) < 1e-12) axis.push_back(i);
    if (nodes[i].x() >= -1e-12) continue;
    const int j = nodeIndex.nearest(mirror(nodes[i]));
    ASSERT_LT((nodes[j] - mirror(nodes[i])).norm(), 1e-9);
    pairs.push_back({makePair(i, j), 1.0});
  }
  const std::vector<int> pointToNode = nearestNodeMap(cloud.points, nodes);
  CompletionInputs in;
  in.cloud = &cloud;
  in.skeleton = &refined.skeleton;
  in.pointToNode = &pointToNode;
  in.symmetricPairs = &pairs;
  in.axisNodes = &axis;
  in.spacing = refined.spacing;
  CompletionOptions options;
  options.icp = false;
  const CompletionResult completion = completeHoles(in, {Hole::sphere(centre, 0.15)}, options);
  ASSERT_GT(completion.points.size(), 50u);
  const HoleCompletion& hole = completion.holes[0];
  EXPECT_EQ(std::count(hole.notes.begin(), hole.notes.end(), CompletionNote::PlaneUndetermined), 0);
  for (std::size_t i = 0; i < completion.points.size(); ++i) {
    const Vec3& source = cloud.points[completion.sourcePoint[i]];
    ASSERT_LT((completion.points[i] - mirror(source)).norm(), 1e-9) << "new point " << i;
  }
  // Without the axis nodes the plane is undetermined (every pair lies on the arms' lines) and says so.
  in.axisNodes = nullptr;
  const CompletionResult free = completeHoles(in, {Hole::sphere(centre, 0.15)}, options);
  EXPECT_EQ(std::count(free.holes[0].notes.begin(), free.holes[0].notes.end(), CompletionNote::PlaneUndetermined), 1);
}

TEST(Completion, FillsACutShinOfTheHumanoidFromTheOtherLeg) {
  SyntheticOptions options;
  options.points = 6000;
  options.seed = 3;
  options.noise = 0.3;  // independent noise, so that the other leg's points are not exact mirror twins
  const CutShape cut = cutLowerLimb(makeHumanoid(options), 0.1, false);
  ASSERT_GT(cut.removed.size(), 80u);
  const DetectionResult detection = detectOn(cut);
  const CompletionResult completion =
      completeHoles(completionInputs(cut.holed, detection), {Hole::sphere(cut.centre, cut.radius)});
  ASSERT_EQ(completion.status, Status::Ok);
  ASSERT_EQ(completion.holes.size(), 1u);
  const HoleCompletion& hole = completion.holes[0];
  EXPECT_FALSE(hole.pairs.empty());
  EXPECT_EQ(hole.pointsAdded, completion.points.size());
  EXPECT_EQ(completion.normals.size(), completion.points.size());
  // The sources are on the other (right, x > 0) leg.
  // The sources lie on the other leg: nearer the foot's true partner than the foot itself (a wrong node pair
  // would carry a piece of the same leg or of the torso).
  const auto& nodes = detection.skeleton->refined.skeleton.nodes;
  const Vec3 foot = cut.full.skeleton.nodes[cut.foot];
  const Vec3 otherFoot = cut.full.skeleton.nodes[cut.full.trueSkeletonPartner[cut.foot]];
  int onOtherLeg = 0;
  for (const SourceTarget& pair : hole.pairs) {
    onOtherLeg += (nodes[pair.source] - otherFoot).norm() < (nodes[pair.source] - foot).norm() ? 1 : 0;
  }
  EXPECT_GE(onOtherLeg, 0.8 * static_cast<double>(hole.pairs.size()));
  EXPECT_LE(hole.icpResidual, hole.initialResidual);
  expectPaperFigures(measure(cut, completion), "humanoid shin");
}

TEST(Completion, FillsACutHindLegOfTheQuadrupedGivenAsPaintedIndices) {
  SyntheticOptions options;
  options.points = 6000;
  options.seed = 5;
  options.noise = 0.3;
  const CutShape cut = cutLowerLimb(makeQuadruped(options), 0.09, true);
  ASSERT_GT(cut.removed.size(), 60u);
  // A painted rim: the input points within 1.4 radii of the cut's centre.
  std::vector<int> painted;
  for (std::size_t i = 0; i < cut.holed.size(); ++i) {
    if ((cut.holed.points[i] - cut.centre).norm() <= 1.15 * cut.radius) painted.push_back(static_cast<int>(i));
  }
  ASSERT_GT(painted.size(), 10u);
  const DetectionResult detection = detectOn(cut);
  const CompletionResult completion =
      completeHoles(completionInputs(cut.holed, detection), {Hole::fromIndices(painted)});
  ASSERT_EQ(completion.status, Status::Ok);
  EXPECT_FALSE(completion.holes[0].pairs.empty());
  expectPaperFigures(measure(cut, completion), "quadruped hind leg (indices)");
}

/// Cuts a ball centred on the outer surface of the middle of the thigh (the bone above the lowest foot's shin;
/// the hind thigh for the quadruped when `hind`), of `radiusInLimbs` × the thigh's radius: a hole in the limb's
/// flank that leaves the limb whole.
CutShape cutThighFlank(SyntheticShape shape, double radiusInLimbs, bool hind) {
  const Skeleton& skeleton = shape.skeleton;
  const int foot = lowestFoot(skeleton, hind);
  int knee = -1;
  for (const auto& [a, b] : skeleton.edges) {
    if (b == foot) knee = a;
  }
  int thigh = -1;
  for (std::size_t e = 0; e < skeleton.edges.size(); ++e) {
    if (skeleton.edges[e].second == knee) thigh = static_cast<int>(e);
  }
  EXPECT_GE(thigh, 0);
  const Vec3 a = skeleton.nodes[skeleton.edges[thigh].first];
  const Vec3 b = skeleton.nodes[knee];
  const Vec3 axis = (b - a).normalized();
  const Vec3 middle = 0.5 * (a + b);
  // The thigh's radius: the median distance of its points to the axis; the centre: its point farthest out
  // sideways (−x on the left) near the middle.
  std::vector<double> distances;
  int outer = -1;
  for (std::size_t i = 0; i < shape.cloud.size(); ++i) {
    if (shape.pointBone[i] != thigh) continue;
    const Vec3 d = shape.cloud.points[i] - middle;
    const double along = d.dot(axis);
    distances.push_back((d - along * axis).norm());
    if (std::abs(along) > 0.1 * (b - a).norm()) continue;
    const double side = middle.x() < 0 ? -d.x() : d.x();
    if (outer < 0 || side > (middle.x() < 0 ? -1 : 1) * (shape.cloud.points[outer] - middle).x())
      outer = static_cast<int>(i);
  }
  std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
  CutShape cut;
  cut.foot = foot;
  cut.centre = shape.cloud.points[outer];
  cut.radius = radiusInLimbs * distances[distances.size() / 2];
  for (std::size_t i = 0; i < shape.cloud.size(); ++i) {
    const Vec3& p = shape.cloud.points[i];
    if ((p - cut.centre).norm() <= cut.radius) {
      cut.removed.push_back(p);
      continue;
    }
    cut.holed.points.push_back(p);
    cut.holed.normals.push_back(shape.cloud.normals[i]);
    cut.surfaceMap.push_back(shape.surfaceMap[i]);
  }
  cut.full = std::move(shape);
  return cut;
}

/// The detection a user without a skeleton gets: the skeleton extracted from the holed cloud.
DetectionResult detectOnExtracted(const CutShape& cut, Stage last = Stage::Vote) {
  Params params;
  params.sampling.sampleCount = 800;
  SkeletonChoice choice = chooseSkeleton(cut.holed, params);
  Pipeline pipeline;
  auto inputs = std::make_shared<PipelineInputs>();
  inputs->cloud = cut.holed;
  inputs->skeleton = std::move(choice.extraction.skeleton);
  inputs->surfaceMap = std::move(choice.extraction.pointToNode);
  pipeline.setInputs(inputs);
  pipeline.setParams(params);
  return pipeline.run(nullptr, last);
}

// Issue 24, item 1: a hole in the flank of a thigh, the limb whole. The point map's partners of the rim's
// samples pick the patch of the other thigh that fills it (the voted node pairs alone leave the rim's nodes
// unpaired on most shapes); with the exact skeleton the fill reaches the paper's figures.
TEST(Completion, FillsAFlankHoleOfTheThighFromTheOtherThigh) {
  for (const bool quadruped : {false, true}) {
    SyntheticOptions options;
    options.points = 6000;
    options.seed = quadruped ? 8 : 3;
    options.noise = 0.3;
    const CutShape cut = cutThighFlank(quadruped ? makeQuadruped(options) : makeHumanoid(options), 1.0, quadruped);
    ASSERT_GT(cut.removed.size(), 30u);
    const DetectionResult detection = detectOn(cut, Stage::PointMap);
    const CompletionResult completion =
        completeHoles(completionInputs(cut.holed, detection), {Hole::sphere(cut.centre, cut.radius)});
    ASSERT_EQ(completion.status, Status::Ok);
    expectPaperFigures(measure(cut, completion), quadruped ? "quadruped thigh flank" : "humanoid thigh flank");
    // The paper's transport (along the skeleton, voted pairs only) is still there.
    CompletionOptions printed = presetParams("paper").completion;
    const CompletionResult skeletonOnly =
        completeHoles(completionInputs(cut.holed, detection), {Hole::sphere(cut.centre, cut.radius)}, printed);
    EXPECT_EQ(skeletonOnly.status, Status::Ok);
    EXPECT_FALSE(skeletonOnly.points.empty());
  }
}

// Issue 24, item 3: a fill that cannot be placed well is reported, not written. On the humanoid of seed 8 with the
// skeleton extracted from the holed cloud, the flank's patch lands beside the hole (coverage 0.12, mean error 1.3%
// of the diagonal, ICP residual 1.8 spacings); with the exact skeleton it fits (residual about 1 spacing).
TEST(Completion, APatchThatDoesNotFitTheRimIsReportedNotWritten) {
  SyntheticOptions options;
  options.points = 6000;
  options.seed = 8;
  options.noise = 0.3;
  const CutShape cut = cutThighFlank(makeHumanoid(options), 1.0, false);
  const std::vector<Hole> holes = {Hole::sphere(cut.centre, cut.radius)};
  const DetectionResult extracted = detectOnExtracted(cut, Stage::PointMap);
  const CompletionResult refused = completeHoles(completionInputs(cut.holed, extracted), holes);
  ASSERT_EQ(refused.holes.size(), 1u);
  const HoleCompletion& hole = refused.holes[0];
  EXPECT_TRUE(std::count(hole.notes.begin(), hole.notes.end(), CompletionNote::PoorFit) == 1);
  EXPECT_GT(hole.icpResidual, CompletionOptions{}.maxResidual * hole.spacing);
  EXPECT_EQ(hole.pointsAdded, 0u);
  EXPECT_TRUE(refused.points.empty());
  // Without the check (as printed) the misplaced points are written.
  CompletionOptions unchecked;
  unchecked.maxResidual = 0;
  const CompletionResult written = completeHoles(completionInputs(cut.holed, extracted), holes, unchecked);
  EXPECT_FALSE(written.points.empty());
  EXPECT_LT(measure(cut, written).covered, 0.5);
  // The exact skeleton's patch passes.
  const CompletionResult fitted = completeHoles(completionInputs(cut.holed, detectOn(cut, Stage::PointMap)), holes);
  EXPECT_GE(measure(cut, fitted).covered, 0.9);
  EXPECT_TRUE(fitted.holes[0].notes.empty() ||
              std::count(fitted.holes[0].notes.begin(), fitted.holes[0].notes.end(), CompletionNote::PoorFit) == 0);
}

TEST(Completion, NeverMovesOrDropsInputPointsAndFlagsTheNewOnes) {
  SyntheticOptions options;
  options.points = 4000;
  options.seed = 2;
  const CutShape cut = cutLowerLimb(makeHumanoid(options), 0.1, false);
  const DetectionResult detection = detectOn(cut);
  const CompletionResult completion =
      completeHoles(completionInputs(cut.holed, detection), {Hole::sphere(cut.centre, cut.radius)});
  ASSERT_FALSE(completion.points.empty());
  std::vector<std::uint8_t> synthesized;
  const PointCloud completed = completedCloud(cut.holed, completion, &synthesized);
  ASSERT_EQ(completed.size(), cut.holed.size() + completion.points.size());
  ASSERT_EQ(synthesized.size(), completed.size());
  for (std::size_t i = 0; i < cut.holed.size(); ++i) {
    ASSERT_EQ(completed.points[i], cut.holed.points[i]);
    ASSERT_EQ(synthesized[i], 0);
  }
  for (std::size_t i = cut.holed.size(); i < completed.size(); ++i) {
    EXPECT_EQ(synthesized[i], 1);
    EXPECT_LE((completed.points[i] - cut.centre).norm(), cut.radius);  // inside the hole only
  }
}

TEST(Completion, WithoutIcpTheSkeletonTransportAloneIsClose) {
  // The mirror plane and the rotation-minimising transport put the fill near the truth before any ICP.
  SyntheticOptions options;
  options.points = 6000;
  options.seed = 3;
  const CutShape cut = cutLowerLimb(makeHumanoid(options), 0.1, false);
  const DetectionResult detection = detectOn(cut);
  CompletionOptions noIcp;
  noIcp.icp = false;
  const CompletionResult completion =
      completeHoles(completionInputs(cut.holed, detection), {Hole::sphere(cut.centre, cut.radius)}, noIcp);
  const Figures f = measure(cut, completion);
  std::cout << "without ICP: mean " << f.meanToRemoved * 100 << "%, covered " << f.covered * 100 << "%\n";
  EXPECT_LE(f.meanToRemoved, 0.02);
  EXPECT_EQ(completion.holes[0].icpIterations, 0);
}

TEST(Completion, AHoleOnExistingSurfaceAddsAlmostNothing) {
  SyntheticOptions options;
  options.points = 4000;
  options.seed = 4;
  const SyntheticShape shape = makeHumanoid(options);
  CutShape whole;
  whole.holed = shape.cloud;
  whole.surfaceMap = shape.surfaceMap;
  whole.full = shape;
  const DetectionResult detection = detectOn(whole);
  // A ball around the left knee, where nothing is missing.
  int knee = 0;
  for (int v = 0; v < shape.skeleton.nodeCount(); ++v) {
    const Vec3& p = shape.skeleton.nodes[v];
    if (p.x() < 0 && std::abs(p.y() - 0.5) < std::abs(shape.skeleton.nodes[knee].y() - 0.5)) knee = v;
  }
  const Vec3 centre = shape.skeleton.nodes[knee];
  const CompletionResult completion =
      completeHoles(completionInputs(whole.holed, detection), {Hole::sphere(centre, 0.1)});
  std::size_t inBall = 0;
  for (const Vec3& p : shape.cloud.points) inBall += (p - centre).norm() <= 0.1 ? 1 : 0;
  ASSERT_GT(inBall, 100u);
  ASSERT_GT(completion.holes[0].transported, inBall / 2);  // there was something to add ...
  // ... but only the gaps of the random sampling wider than keepDistance spacings get a point (a uniform random
  // sample has 17% of its nearest-neighbour distances above 1.5 × the mean; scans and meshes far fewer).
  EXPECT_LE(static_cast<double>(completion.points.size()), 0.12 * static_cast<double>(inBall));
}

TEST(Completion, RejectsMalformedHoles) {
  SyntheticOptions options;
  options.points = 2000;
  const SyntheticShape shape = makeHumanoid(options);
  CutShape whole;
  whole.holed = shape.cloud;
  whole.surfaceMap = shape.surfaceMap;
  whole.full = shape;
  const DetectionResult detection = detectOn(whole);
  const CompletionInputs in = completionInputs(whole.holed, detection);
  EXPECT_THROW((void)completeHoles(in, {Hole::sphere(Vec3::Zero(), 0)}), InputError);
  EXPECT_THROW((void)completeHoles(in, {Hole::sphere(Vec3(NAN, 0, 0), 1)}), InputError);
  EXPECT_THROW((void)completeHoles(in, {Hole::fromIndices({})}), InputError);
  EXPECT_THROW((void)completeHoles(in, {Hole::fromIndices({0, 2000})}), InputError);
  try {
    (void)completeHoles(in, {Hole::sphere(Vec3::Zero(), 0.1), Hole::fromIndices({-1})});
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("hole 2"), std::string::npos) << error.what();
  }
}

TEST(Completion, AHoleAwayFromTheSkeletonSaysSo) {
  SyntheticOptions options;
  options.points = 2000;
  const SyntheticShape shape = makeHumanoid(options);
  CutShape whole;
  whole.holed = shape.cloud;
  whole.surfaceMap = shape.surfaceMap;
  whole.full = shape;
  const DetectionResult detection = detectOn(whole);
  const CompletionResult completion =
      completeHoles(completionInputs(whole.holed, detection), {Hole::sphere(Vec3(10, 10, 10), 0.1)});
  ASSERT_EQ(completion.holes.size(), 1u);
  EXPECT_TRUE(completion.points.empty());
  EXPECT_TRUE(completion.holes[0].pairs.empty());
  EXPECT_EQ(completion.holes[0].notes, std::vector<CompletionNote>{CompletionNote::NoTargetNodes});
}

TEST(Completion, StopsWhenCancelled) {
  class Cancelled : public ProgressSink {
   public:
    void report(double, std::string_view) override {}
    [[nodiscard]] bool cancelled() const override { return true; }
  } sink;
  SyntheticOptions options;
  options.points = 2000;
  const SyntheticShape shape = makeHumanoid(options);
  CutShape whole;
  whole.holed = shape.cloud;
  whole.surfaceMap = shape.surfaceMap;
  whole.full = shape;
  const DetectionResult detection = detectOn(whole);
  const CompletionResult completion =
      completeHoles(completionInputs(whole.holed, detection), {Hole::sphere(Vec3::Zero(), 0.1)}, {}, &sink);
  EXPECT_EQ(completion.status, Status::Cancelled);
  EXPECT_TRUE(completion.points.empty());
}

// Issue 24, item 4: the holes a scan's symmetry reveals. Cuts: a severed shin and a hole in a thigh's flank, on
// humanoids and quadrupeds; the uncut shapes as well. Seeds 3 and 8 were looked at while choosing the defaults, 11
// and 12 were not.
struct FindingCase {
  std::string what;
  CutShape cut;
};

std::vector<FindingCase> findingCases(std::uint64_t seed) {
  std::vector<FindingCase> cases;
  for (const bool quadruped : {false, true}) {
    SyntheticOptions options;
    options.points = 6000;
    options.seed = seed;
    options.noise = 0.3;
    const auto shape = [&] { return quadruped ? makeQuadruped(options) : makeHumanoid(options); };
    const std::string name = std::string(quadruped ? "quadruped" : "humanoid") + " seed " + std::to_string(seed);
    cases.push_back({name + " shin", cutLowerLimb(shape(), quadruped ? 0.09 : 0.1, quadruped)});
    cases.push_back({name + " thigh flank", cutThighFlank(shape(), 1.0, quadruped)});
    CutShape whole;
    whole.full = shape();
    whole.holed = whole.full.cloud;
    whole.surfaceMap = whole.full.surfaceMap;
    cases.push_back({name + " uncut", std::move(whole)});
  }
  return cases;
}

struct FindingTally {
  int cuts = 0;
  int found = 0;          ///< cuts with a found ball that holds the cut's centre
  int spurious = 0;       ///< found balls that hold no cut's centre
  int worstSpurious = 0;  ///< the most on one case
};

void tally(FindingTally& t, const FindingCase& c, const DetectionResult& detection) {
  const std::vector<FoundHole> holes = findHoles(c.cut.holed, detection);
  int matching = 0;
  for (const FoundHole& hole : holes) {
    const bool match = c.cut.radius > 0 && (hole.centre - c.cut.centre).norm() <= hole.radius;
    matching += match;
    // The ball names every input point whose mirror image is missing; none of them is inside the cut.
    for (const int w : hole.witnesses) ASSERT_LT(w, static_cast<int>(c.cut.holed.size()));
  }
  const int spurious = static_cast<int>(holes.size()) - matching;
  std::cout << c.what << ": " << holes.size() << " found, " << spurious << " spurious\n";
  if (c.cut.radius > 0) {
    ++t.cuts;
    t.found += matching > 0;
  }
  t.spurious += spurious;
  t.worstSpurious = std::max(t.worstSpurious, spurious);
}

// With a good map (the exact skeleton): measured 14 of 16 cuts found (the two missed are the held-out quadrupeds'
// small flank holes, 21 and 48 points), nothing spurious on any of the 24 cases.
TEST(HoleFinding, FindsTheCutsWithTheExactSkeletonAndNothingElse) {
  FindingTally t;
  for (const std::uint64_t seed : {3u, 8u, 11u, 12u}) {
    for (const FindingCase& c : findingCases(seed)) tally(t, c, detectOn(c.cut, Stage::Regions));
  }
  EXPECT_GE(t.found, t.cuts - 2) << t.found << " of " << t.cuts;
  EXPECT_EQ(t.spurious, 0);
}

// With a skeleton extracted from the holed cloud the reflections are too rough to place the missing surface
// (measured: none of the 8 cuts found); what must hold is that the map's errors do not flood the list (3 spurious
// balls over 12 cases, at most one on any).
TEST(HoleFinding, AnExtractedSkeletonsRoughMapAddsAtMostOneHolePerShape) {
  FindingTally t;
  for (const std::uint64_t seed : {3u, 8u}) {
    for (const FindingCase& c : findingCases(seed)) tally(t, c, detectOnExtracted(c.cut, Stage::Regions));
  }
  EXPECT_LE(t.worstSpurious, 1);
}

TEST(HoleFinding, NeedsThePointMap) {
  SyntheticOptions options;
  options.points = 1500;
  CutShape whole;
  whole.full = makeHumanoid(options);
  whole.holed = whole.full.cloud;
  whole.surfaceMap = whole.full.surfaceMap;
  EXPECT_THROW((void)findHoles(whole.holed, detectOn(whole, Stage::Vote)), InputError);
  PointCloud other = whole.holed;
  other.points.pop_back();
  EXPECT_THROW((void)findHoles(other, detectOn(whole, Stage::Regions)), InputError);
}

}  // namespace
}  // namespace symskel::core
