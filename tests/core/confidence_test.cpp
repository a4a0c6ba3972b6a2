#include "symskel/core/confidence.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

namespace symskel::core {
namespace {

/// A cloud symmetric under x → −x: `half` random points with x > 0.1 and their mirror images (point i + half).
std::vector<Vec3> mirroredCloud(int half, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<Vec3> points;
  for (int i = 0; i < half; ++i) points.emplace_back(0.1 + uniform(rng), uniform(rng), 0.3 * uniform(rng));
  for (int i = 0; i < half; ++i) points.emplace_back(-points[i].x(), points[i].y(), points[i].z());
  return points;
}

/// Every point a sample; its partner the mirror image.
void mirrorMap(int half, std::vector<int>& samples, std::vector<int>& partners) {
  samples.resize(2 * half);
  std::iota(samples.begin(), samples.end(), 0);
  partners.resize(2 * half);
  for (int i = 0; i < 2 * half; ++i) partners[i] = i < half ? i + half : i - half;
}

TEST(Confidence, TheTrueMirrorMapIsAnIsometry) {
  const std::vector<Vec3> points = mirroredCloud(500, 1);
  std::vector<int> samples;
  std::vector<int> partners;
  mirrorMap(500, samples, partners);
  const MapConfidence confidence = mapConfidence(points, samples, partners);
  EXPECT_NEAR(confidence.distortion, 0.0, 1e-12);
  EXPECT_NEAR(confidence.involution, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(confidence.mappedShare, 1.0);
  EXPECT_DOUBLE_EQ(confidence.score, 1.0);
  EXPECT_FALSE(confidence.poor);
  EXPECT_TRUE(confidenceWarning(confidence, true).empty());
  ASSERT_EQ(confidence.sampleDistortion.size(), samples.size());
  for (const double d : confidence.sampleDistortion) EXPECT_NEAR(d, 0.0, 1e-12);
}

TEST(Confidence, AScrambledMapIsPoorAndSaysWhatToDo) {
  const std::vector<Vec3> points = mirroredCloud(500, 2);
  std::vector<int> samples;
  std::vector<int> partners;
  mirrorMap(500, samples, partners);
  std::mt19937_64 rng(3);
  std::shuffle(partners.begin(), partners.end(), rng);
  const MapConfidence confidence = mapConfidence(points, samples, partners);
  EXPECT_GT(confidence.distortion, 1.0);
  EXPECT_GT(confidence.involution, 1.0);
  EXPECT_DOUBLE_EQ(confidence.score, 0.0);
  EXPECT_TRUE(confidence.poor);
  const std::string warning = confidenceWarning(confidence, true);
  EXPECT_NE(warning.find("unreliable"), std::string::npos) << warning;
  EXPECT_NE(warning.find("skeleton file"), std::string::npos) << warning;
  EXPECT_NE(warning.find("faces"), std::string::npos) << warning;
  // With the mesh's faces already used (or where they cannot be given), they are not suggested.
  EXPECT_EQ(confidenceWarning(confidence, true, false).find("faces"), std::string::npos);
}

// Half the samples keep the mirror map, the other half (x > 0.6 and their mirrors) are sent to random points: the
// whole map's score drops, the intact group keeps a high score and the scrambled group a low one; unmapped samples
// lower the share.
TEST(Confidence, GroupsAndUnmappedSamplesAreScoredApart) {
  const int half = 600;
  const std::vector<Vec3> points = mirroredCloud(half, 4);
  std::vector<int> samples;
  std::vector<int> partners;
  mirrorMap(half, samples, partners);
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> anyPoint(0, 2 * half - 1);
  std::vector<int> intact;
  std::vector<int> scrambled;
  for (int i = 0; i < 2 * half; ++i) {
    if (std::abs(points[i].x()) > 0.6) {
      partners[i] = anyPoint(rng);
      scrambled.push_back(i);
    } else {
      intact.push_back(i);
    }
  }
  const MapConfidence confidence = mapConfidence(points, samples, partners);
  EXPECT_LT(confidence.score, 0.8);
  // The intact group's samples next to the scrambled ones see torn neighbourhoods too: above the whole map's score,
  // far above the scrambled group's.
  EXPECT_GT(groupScore(confidence, intact), confidence.score);
  EXPECT_GT(groupScore(confidence, intact), groupScore(confidence, scrambled) + 0.4);
  EXPECT_DOUBLE_EQ(groupScore(confidence, scrambled), 0.0);

  for (int i = 0; i < half / 2; ++i) partners[intact[i]] = -1;
  const MapConfidence partial = mapConfidence(points, samples, partners);
  EXPECT_LT(partial.mappedShare, 1.0);
  EXPECT_EQ(partial.sampleDistortion[intact[0]], -1.0);
}

// Only distances enter: a rigid motion, a uniform scale and another order of the points give the same figures.
TEST(Confidence, IsTheSameUnderRigidMotionScaleAndOrder) {
  const int half = 400;
  const std::vector<Vec3> points = mirroredCloud(half, 6);
  std::vector<int> samples;
  std::vector<int> partners;
  mirrorMap(half, samples, partners);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> anyPoint(0, 2 * half - 1);
  for (int i = 0; i < 2 * half; i += 7) partners[i] = anyPoint(rng);  // an imperfect map
  const MapConfidence reference = mapConfidence(points, samples, partners);

  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(1.1, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);  // new index k holds old point order[k]
  std::vector<int> newIndex(points.size());
  for (std::size_t k = 0; k < order.size(); ++k) newIndex[order[k]] = static_cast<int>(k);
  std::vector<Vec3> moved(points.size());
  for (std::size_t k = 0; k < order.size(); ++k) moved[k] = 3.5 * (rotation * points[order[k]]) + Vec3(10, -4, 2);
  std::vector<int> movedSamples(samples.size());
  std::vector<int> movedPartners(samples.size());
  for (std::size_t s = 0; s < samples.size(); ++s) {
    movedSamples[s] = newIndex[samples[s]];
    movedPartners[s] = newIndex[partners[s]];
  }
  const MapConfidence movedConfidence = mapConfidence(moved, movedSamples, movedPartners);
  EXPECT_NEAR(movedConfidence.distortion, reference.distortion, 1e-9);
  EXPECT_NEAR(movedConfidence.involution, reference.involution, 1e-9);
  EXPECT_NEAR(movedConfidence.score, reference.score, 1e-9);
}

TEST(Confidence, EmptyOrUnmappedInputScoresZero) {
  const std::vector<Vec3> points = mirroredCloud(50, 8);
  EXPECT_DOUBLE_EQ(mapConfidence(points, {}, {}).score, 0.0);
  const std::vector<int> samples = {0, 1, 2, 3};
  const MapConfidence none = mapConfidence(points, samples, {-1, -1, -1, -1});
  EXPECT_DOUBLE_EQ(none.score, 0.0);
  EXPECT_DOUBLE_EQ(none.mappedShare, 0.0);
  EXPECT_TRUE(none.poor);  // a map that maps nothing is warned about
  EXPECT_FALSE(confidenceWarning(none, true).empty());
  EXPECT_TRUE(mapConfidence(points, {}, {}).poor);
}

TEST(PrincipalFrame, ItsBoxIsTheSameUnderAnyRigidMotion) {
  const std::vector<Vec3> points = mirroredCloud(300, 9);
  const PrincipalFrame frame = principalFrame(points);
  EXPECT_NEAR(frame.axes.determinant(), 1.0, 1e-12);
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(2.3, Vec3(0.3, 1, -1).normalized()).toRotationMatrix();
  std::vector<Vec3> moved;
  for (const Vec3& p : points) moved.push_back(rotation * p + Vec3(-7, 1, 30));
  const PrincipalFrame movedFrame = principalFrame(moved);
  EXPECT_NEAR((movedFrame.extent - frame.extent).norm(), 0.0, 1e-9);
  EXPECT_NEAR(principalDiagonal(moved), principalDiagonal(points), 1e-9);
  EXPECT_NEAR((movedFrame.centre - (rotation * frame.centre + Vec3(-7, 1, 30))).norm(), 0.0, 1e-9);
  // Local coordinates lie in the box, and fromLocal inverts toLocal.
  for (const Vec3& p : moved) {
    const Vec3 local = movedFrame.toLocal(p);
    EXPECT_TRUE((local.cwiseAbs().array() <= 0.5 * movedFrame.extent.array() + 1e-9).all());
    EXPECT_NEAR((movedFrame.fromLocal(local) - p).norm(), 0.0, 1e-9);
  }
  // The axis-aligned box of a turned cloud is larger.
  EXPECT_GT(boundingBox(moved).diagonal(), principalDiagonal(moved));
}

}  // namespace
}  // namespace symskel::core
