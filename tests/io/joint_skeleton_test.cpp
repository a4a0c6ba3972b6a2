#include "symskel/io/joint_skeleton.h"

#include "io_test_support.h"
#include "symskel/core/error.h"
#include "symskel/core/skeleton_graph.h"
#include "symskel/io/skeleton_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

namespace symskel::io {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::inputErrorOf;
using ::testing::Not;
using testing::TempDir;

std::filesystem::path jointData(const std::string& name) {
  return std::filesystem::path(SYMSKEL_TEST_DATA) / "joints" / name;
}

/// The SDK joints of `nodes` (node indices of `s`).
std::vector<int> jointsOf(const JointSkeleton& s, const std::vector<int>& nodes) {
  std::vector<int> joints;
  for (const int node : nodes) joints.push_back(s.jointOfNode[node]);
  std::sort(joints.begin(), joints.end());
  return joints;
}

/// A valid tree (one edge fewer than nodes, connected), with the given junction and terminal joints.
void expectTree(const JointSkeleton& s, int nodes, const std::vector<int>& junctions,
                const std::vector<int>& terminals) {
  EXPECT_EQ(s.skeleton.nodeCount(), nodes);
  EXPECT_EQ(s.skeleton.edges.size(), static_cast<std::size_t>(nodes - 1));
  EXPECT_EQ(s.jointOfNode.size(), static_cast<std::size_t>(nodes));
  EXPECT_NO_THROW(core::validateSkeleton(s.skeleton, "joints"));
  const core::SkeletonTopology topology = core::analyseTopology(s.skeleton);
  EXPECT_EQ(jointsOf(s, topology.junctions), junctions);
  EXPECT_EQ(jointsOf(s, topology.terminals), terminals);
}

// Kinect v1: junctions HIP_CENTER and SHOULDER_CENTER; terminals HEAD, HAND_LEFT, HAND_RIGHT, FOOT_LEFT,
// FOOT_RIGHT.
const std::vector<int> kV1Junctions{0, 2};
const std::vector<int> kV1Terminals{3, 7, 11, 15, 19};
// Kinect v2: SpineBase, WristLeft, WristRight (hand + thumb), SpineShoulder; terminals Head, the feet, the hand
// tips and thumbs.
const std::vector<int> kV2Junctions{0, 6, 10, 20};
const std::vector<int> kV2Terminals{3, 15, 19, 21, 22, 23, 24};
// Azure Kinect: PELVIS, SPINE_CHEST, the wrists, HEAD; terminals the hand tips, thumbs, feet, nose, eyes, ears.
const std::vector<int> kAzureJunctions{0, 2, 7, 14, 26};
const std::vector<int> kAzureTerminals{9, 10, 16, 17, 21, 25, 27, 28, 29, 30, 31};

TEST(JointHierarchy, EachSdkIsOneTreeRootedAtThePelvis) {
  for (const JointSdk sdk : {JointSdk::KinectV1, JointSdk::KinectV2, JointSdk::AzureKinect}) {
    const int n = jointCount(sdk);
    EXPECT_EQ(jointParent(sdk, 0), -1) << sdkId(sdk);
    for (int j = 1; j < n; ++j) {
      int steps = 0;
      for (int a = j; a != 0 && steps <= n; a = jointParent(sdk, a)) {
        ASSERT_GE(jointParent(sdk, a), 0) << sdkId(sdk) << " joint " << jointName(sdk, j);
        ASSERT_LT(jointParent(sdk, a), n);
        ++steps;
      }
      EXPECT_LE(steps, n) << "cycle above " << jointName(sdk, j);
    }
  }
  EXPECT_EQ(jointCount(JointSdk::KinectV1), 20);
  EXPECT_EQ(jointCount(JointSdk::KinectV2), 25);
  EXPECT_EQ(jointCount(JointSdk::AzureKinect), 32);
  EXPECT_EQ(jointName(JointSdk::KinectV1, 19), "FOOT_RIGHT");
  EXPECT_EQ(jointName(JointSdk::KinectV2, 20), "SpineShoulder");
  EXPECT_EQ(jointParent(JointSdk::KinectV2, 2), 20);  // Neck <- SpineShoulder
  EXPECT_EQ(jointName(JointSdk::AzureKinect, 26), "HEAD");
  EXPECT_EQ(jointParent(JointSdk::AzureKinect, 26), 3);  // HEAD <- NECK
}

TEST(ReadJointSkeleton, KinectV1NamedCsv) {
  const JointSkeleton s = readJointSkeleton(jointData("kinect_v1_tpose.joints.csv"));
  EXPECT_EQ(s.sdk, JointSdk::KinectV1);
  expectTree(s, 20, kV1Junctions, kV1Terminals);
  EXPECT_TRUE(s.droppedJoints.empty());
  EXPECT_EQ(s.skeleton.nodes[3], core::Vec3(0, 0.92, 2.48));  // HEAD, in metres as written
}

TEST(ReadJointSkeleton, KinectV1HeaderlessRowsMatchTheNamedFile) {
  const JointSkeleton rows = readJointSkeleton(jointData("kinect_v1_tpose_rows.csv"));
  const JointSkeleton named = readJointSkeleton(jointData("kinect_v1_tpose.joints.csv"));
  EXPECT_EQ(rows.sdk, JointSdk::KinectV1);
  EXPECT_EQ(rows.skeleton.nodes, named.skeleton.nodes);
  EXPECT_EQ(rows.skeleton.edges, named.skeleton.edges);
}

TEST(ReadJointSkeleton, KinectV2NamedJson) {
  const JointSkeleton s = readJointSkeleton(jointData("kinect_v2_tpose.joints.json"));
  EXPECT_EQ(s.sdk, JointSdk::KinectV2);
  expectTree(s, 25, kV2Junctions, kV2Terminals);
}

TEST(ReadJointSkeleton, KinectV2IndexedCsvDropsUntrackedJointsAndReconnects) {
  // SpineMid and the hand tips and thumbs have TrackingState 0; FootLeft is inferred (1) and kept.
  const JointSkeleton s = readJointSkeleton(jointData("kinect_v2_untracked.joints.csv"));
  EXPECT_EQ(s.sdk, JointSdk::KinectV2);
  EXPECT_THAT(s.droppedJoints, ElementsAre(1, 21, 22, 23, 24));
  expectTree(s, 20, {0, 20}, {3, 7, 11, 15, 19});
  // SpineShoulder hangs from SpineBase now.
  const int base = 0;
  const int shoulder =
      static_cast<int>(std::find(s.jointOfNode.begin(), s.jointOfNode.end(), 20) - s.jointOfNode.begin());
  EXPECT_NE(std::find(s.skeleton.edges.begin(), s.skeleton.edges.end(), std::make_pair(base, shoulder)),
            s.skeleton.edges.end());
}

TEST(ReadJointSkeleton, AzureKinectSampleTakesTheFirstBodyOfTheFirstFrameWithOne) {
  const JointSkeleton s = readJointSkeleton(jointData("azure_kinect_tpose.json"));
  EXPECT_EQ(s.sdk, JointSdk::AzureKinect);
  expectTree(s, 32, kAzureJunctions, kAzureTerminals);
  EXPECT_EQ(s.skeleton.nodes[0], core::Vec3(0, -150, 2500));  // body 1, millimetres as written
}

TEST(ReadJointSkeleton, AzureKinectArrayJsonBySdkOrder) {
  const JointSkeleton s = readJointSkeleton(jointData("azure_kinect_tpose_array.joints.json"));
  EXPECT_EQ(s.sdk, JointSdk::AzureKinect);
  expectTree(s, 32, kAzureJunctions, kAzureTerminals);
}

TEST(ReadJointSkeleton, NamesIgnoreCasePrefixesAndSeparators) {
  TempDir dir;
  std::string text = "\"Joint\", X, Y, Z, Confidence\n";
  for (int j = 0; j < 20; ++j) {
    std::string name(jointName(JointSdk::KinectV1, j));
    if (j % 3 == 0) name = "NUI_SKELETON_POSITION_" + name;
    if (j % 3 == 1) name = "jointtype." + name;
    if (j % 3 == 2) std::erase(name, '_');  // SHOULDERCENTER
    text += "\"" + name + "\", " + std::to_string(j) + ", 0, " + std::to_string(j % 7) + ", Tracked\n";
  }
  const JointSkeleton s = readJointSkeleton(dir.write("v1.csv", text));
  EXPECT_EQ(s.sdk, JointSdk::KinectV1);
  expectTree(s, 20, kV1Junctions, kV1Terminals);
  EXPECT_EQ(s.skeleton.nodes[5], core::Vec3(5, 0, 5));
}

TEST(ReadJointSkeleton, NamedRowsWithoutHeaderAndMissingJoints) {
  TempDir dir;
  // The hand tips and thumbs are absent, Neck is nan: Head hangs from SpineShoulder.
  std::string text;
  for (int j = 0; j < 21; ++j) {
    text += std::string("JointType_") + std::string(jointName(JointSdk::KinectV2, j)) + " " + std::to_string(j) +
            (j == 2 ? " nan" : " 1") + " 2\n";
  }
  const JointSkeleton s = readJointSkeleton(dir.write("v2.txt", text));
  EXPECT_EQ(s.sdk, JointSdk::KinectV2);
  EXPECT_THAT(s.droppedJoints, ElementsAre(2, 21, 22, 23, 24));
  expectTree(s, 20, {0, 20}, {3, 7, 11, 15, 19});
}

TEST(ReadJointSkeleton, JsonJointForms) {
  TempDir dir;
  // Named joints without "sdk"; null, confidence 0 and a null coordinate are untracked.
  std::string text = "{\"joints\": {\n";
  for (int j = 0; j < 25; ++j) {
    const std::string name(jointName(JointSdk::KinectV2, j));
    std::string value = "[" + std::to_string(j) + ", 1, 2]";
    if (j == 1) value = "{\"position\": [1, 1, 2], \"confidence\": 2}";
    if (j == 3) value = "{\"x\": 3, \"y\": 1, \"z\": 2, \"tracking_state\": \"Inferred\"}";
    if (j == 21) value = "null";
    if (j == 22) value = "[22, 1, 2, 0]";
    if (j == 23) value = "{\"x\": 23, \"y\": null, \"z\": 2}";
    if (j == 24) value = "{\"position\": [24, 1, 2], \"confidence\": \"NotTracked\"}";
    text += "  \"" + name + "\": " + value + (j < 24 ? ",\n" : "\n");
  }
  text += "}}\n";
  const JointSkeleton s = readJointSkeleton(dir.write("v2.json", text));
  EXPECT_EQ(s.sdk, JointSdk::KinectV2);
  EXPECT_THAT(s.droppedJoints, ElementsAre(21, 22, 23, 24));
  expectTree(s, 21, {0, 20}, {3, 7, 11, 15, 19});
  EXPECT_EQ(s.skeleton.nodes[3], core::Vec3(3, 1, 2));
}

TEST(ReadJointSkeleton, GenericSkeletonReaderDispatchesCsvAndJson) {
  for (const char* name : {"kinect_v1_tpose.joints.csv", "kinect_v2_tpose.joints.json", "azure_kinect_tpose.json"}) {
    const core::Skeleton generic = readSkeleton(jointData(name));
    const JointSkeleton joints = readJointSkeleton(jointData(name));
    EXPECT_EQ(generic.nodes, joints.skeleton.nodes) << name;
    EXPECT_EQ(generic.edges, joints.skeleton.edges) << name;
  }
}

TEST(BuildJointSkeleton, UntrackedRootOrTooFewJointsAreErrors) {
  std::vector<std::optional<core::Vec3>> all(20, core::Vec3(0, 0, 0));
  for (int j = 0; j < 20; ++j) all[j] = core::Vec3(j, 0, 0);
  std::vector<std::optional<core::Vec3>> noRoot = all;
  noRoot[0].reset();
  EXPECT_THAT(inputErrorOf([&] { (void)buildJointSkeleton(JointSdk::KinectV1, noRoot, "s"); }),
              HasSubstr("s: the tracked joints fall apart into 3 pieces: SPINE, HIP_LEFT, HIP_RIGHT have no tracked "
                        "ancestor to join (untracked: HIP_CENTER); expected the Kinect v1's root joint HIP_CENTER"));
  // Without the root and the hips the legs are gone too, but the rest is one tree.
  noRoot[12].reset();
  noRoot[13].reset();
  noRoot[14].reset();
  noRoot[15].reset();
  noRoot[16].reset();
  noRoot[17].reset();
  noRoot[18].reset();
  noRoot[19].reset();
  const JointSkeleton upper = buildJointSkeleton(JointSdk::KinectV1, noRoot, "s");
  EXPECT_EQ(upper.skeleton.nodeCount(), 11);
  EXPECT_NO_THROW(core::validateSkeleton(upper.skeleton, "s"));
  std::vector<std::optional<core::Vec3>> few(20);
  for (int j = 0; j < 4; ++j) few[j] = all[j];
  EXPECT_THAT(inputErrorOf([&] { (void)buildJointSkeleton(JointSdk::KinectV1, few, "s"); }),
              HasSubstr("s: only 4 of the 20 Kinect v1 joints are tracked, expected at least 5"));
}

// ---- one test per class of bad input -----------------------------------------------------------------------

TEST(ReadJointSkeletonRejects, UnknownJointName) {
  TempDir dir;
  EXPECT_THAT(
      inputErrorOf([&] { (void)readJointSkeleton(dir.write("u.csv", "joint,x,y,z\nSpineBase,0,0,0\nElbow,1,0,0\n")); }),
      HasSubstr("u.csv:3: unknown joint 'Elbow': expected a Kinect v1, Kinect v2 or Azure Kinect joint name"));
  EXPECT_THAT(
      inputErrorOf([&] {
        (void)readJointSkeleton(dir.write("u.json", "{\"joints\": {\n\"PELVIS\": [0, 0, 0],\n\"TAIL\": [1, 0, 0]}}"));
      }),
      HasSubstr("u.json:3: joints.TAIL: unknown joint 'TAIL'"));
  // A long or odd key is cut and quoted in the path as well as in the text: the message stays one short line.
  const std::string longKey = "Elbow" + std::string(5000, 'L');
  const std::string message = inputErrorOf(
      [&] { (void)readJointSkeleton(dir.write("k.json", "{\"joints\": {\n\"" + longKey + "\": [1, 2]}}")); });
  EXPECT_THAT(message, HasSubstr("k.json:2: joints.'ElbowLLLL"));
  EXPECT_LT(message.size(), 400U) << message;
  EXPECT_THAT(
      inputErrorOf([&] { (void)readJointSkeleton(dir.write("c.json", "{\"joints\": {\n\"A\\u001bB\": [1, 2]}}")); }),
      AllOf(HasSubstr("c.json:2: joints.A\\u001bB: "), Not(HasSubstr("\x1b"))));
}

TEST(ReadJointSkeletonRejects, DuplicateJoint) {
  TempDir dir;
  EXPECT_THAT(
      inputErrorOf([&] {
        (void)readJointSkeleton(dir.write("d.csv", "joint,x,y,z\nSpineBase,0,0,0\nSpineMid,0,1,0\nspine_base,0,0,1\n"));
      }),
      HasSubstr("d.csv:4: joint SpineBase is given twice (first on line 2)"));
  EXPECT_THAT(
      inputErrorOf([&] {
        (void)readJointSkeleton(dir.write("d.json", "{\"joints\": {\"PELVIS\": [0, 0, 0],\n\"PELVIS\": [1, 0, 0]}}"));
      }),
      HasSubstr("d.json:2: joints.PELVIS: joint PELVIS is given twice (first on line 1)"));
  std::string indexed = "index,x,y,z\n";
  for (int j = 0; j < 20; ++j) indexed += std::to_string(j == 19 ? 4 : j) + ",0,0,0\n";
  EXPECT_THAT(inputErrorOf([&] { (void)readJointSkeleton(dir.write("i.csv", indexed)); }),
              HasSubstr("i.csv:21: joint SHOULDER_LEFT is given twice (first on line 6)"));
}

TEST(ReadJointSkeletonRejects, WrongColumnCount) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf(
                  [&] { (void)readJointSkeleton(dir.write("c.csv", "joint,x,y,z\nSpineBase,0,0,0\nSpineMid,0,1\n")); }),
              HasSubstr("c.csv:3: expected 4 values (joint,x,y,z), found 3: 'SpineMid,0,1'"));
  EXPECT_THAT(inputErrorOf([&] { (void)readJointSkeleton(dir.write("r.csv", "0 0 0\n1 1\n")); }),
              HasSubstr("r.csv:2: expected 3 values (x,y,z), found 2"));
  EXPECT_THAT(inputErrorOf([&] { (void)readJointSkeleton(dir.write("f.csv", "0 0 0 0 0\n")); }),
              HasSubstr("f.csv:1: expected x,y,z or x,y,z,confidence (3 or 4 numbers) per joint"));
  EXPECT_THAT(inputErrorOf([&] { (void)readJointSkeleton(dir.write("h.csv", "joint,x,y,w\n")); }),
              HasSubstr("h.csv:1: unknown column 'w' in the header"));
  EXPECT_THAT(
      inputErrorOf([&] { (void)readJointSkeleton(dir.write("a.json", "{\"joints\": [\n[0, 0],\n[1, 1, 1]]}")); }),
      HasSubstr("a.json:2: joints[0]: expected [x, y, z], [x, y, z, confidence]"));
}

TEST(ReadJointSkeletonRejects, NonNumericOrInfiniteCoordinate) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readJointSkeleton(dir.write("n.csv", "joint,x,y,z\nSpineBase,0,abc,0\n")); }),
              HasSubstr("n.csv:2: expected a number for the y of joint 'SpineBase', found 'abc'"));
  EXPECT_THAT(inputErrorOf([&] { (void)readJointSkeleton(dir.write("i.csv", "index,x,y,z\n0,0,0,inf\n")); }),
              HasSubstr("i.csv:2: expected a finite number (or nan for an untracked joint) for the z of joint 0"));
  EXPECT_THAT(inputErrorOf(
                  [&] { (void)readJointSkeleton(dir.write("n.json", "{\"joints\": {\n\"PELVIS\": [0, \"1\", 0]}}")); }),
              HasSubstr("n.json:2: joints.PELVIS: expected a number for the y of joint 'PELVIS', found '\"1\"'"));
  EXPECT_THAT(
      inputErrorOf([&] { (void)readJointSkeleton(dir.write("s.csv", "joint,x,y,z,state\nHead,0,0,0,maybe\n")); }),
      HasSubstr("s.csv:2: expected a confidence or tracking state"));
}

TEST(ReadJointSkeletonRejects, JointCountThatFitsNoSdk) {
  TempDir dir;
  std::string rows = "# 19 joints\n";
  for (int j = 0; j < 19; ++j) rows += std::to_string(j) + " 0 0\n";
  EXPECT_THAT(inputErrorOf([&] { (void)readJointSkeleton(dir.write("r.csv", rows)); }),
              HasSubstr("r.csv:20: expected 20 (Kinect v1), 25 (Kinect v2) or 32 (Azure Kinect) joints in SDK "
                        "order, found 19"));
  std::string many;
  for (int j = 0; j < 40; ++j) many += "0 0 0\n";
  EXPECT_THAT(inputErrorOf([&] { (void)readJointSkeleton(dir.write("m.csv", many)); }),
              HasSubstr("m.csv:33: expected at most 32 joint rows (one body), found more"));
  EXPECT_THAT(inputErrorOf([&] {
                (void)readJointSkeleton(dir.write("s.json", "{\"sdk\": \"kinect_v2\",\n\"joints\": [[0, 0, 0]]}"));
              }),
              HasSubstr("s.json:2: expected 25 Kinect v2 joints in SDK order, found 1"));
  EXPECT_THAT(inputErrorOf([&] { (void)readJointSkeleton(dir.write("x.csv", "index,x,y,z\n25,0,0,0\n")); }),
              HasSubstr("x.csv:2: expected 20 (Kinect v1), 25 (Kinect v2) or 32 (Azure Kinect) joints (untracked "
                        "ones with confidence 0), found 1"));
}

TEST(ReadJointSkeletonRejects, EmptyFile) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readJointSkeleton(dir.write("e.joints.csv", "")); }),
              HasSubstr("e.joints.csv: the file is empty"));
  EXPECT_THAT(inputErrorOf([&] { (void)readJointSkeleton(dir.write("c.csv", "# nothing\n\n")); }),
              HasSubstr("c.csv: expected joint rows (joint,x,y,z or x,y,z), found only blank lines and comments"));
  EXPECT_THAT(inputErrorOf([&] { (void)readJointSkeleton(dir.write("h.csv", "joint,x,y,z\n")); }),
              HasSubstr("h.csv:1: expected joint rows, found none"));
  EXPECT_THAT(inputErrorOf([&] { (void)readJointSkeleton(dir.write("e.json", "{\"frames\": [{\"bodies\": []}]}")); }),
              HasSubstr("e.json:1: frames: expected a frame with at least one body, found none in 1 frames"));
}

TEST(ReadJointSkeletonRejects, MixedSdks) {
  TempDir dir;
  EXPECT_THAT(
      inputErrorOf([&] {
        (void)readJointSkeleton(dir.write("m.csv", "joint,x,y,z\nHIP_CENTER,0,0,0\nHEAD,0,1,0\nSpineMid,0,1,0\n"));
      }),
      HasSubstr("m.csv:4: joint 'SpineMid' belongs to Kinect v2, but the joints before it belong to Kinect v1 "
                "(e.g. 'HIP_CENTER' on line 2): expected the names of one SDK"));
  EXPECT_THAT(
      inputErrorOf([&] {
        (void)readJointSkeleton(dir.write("m.json", "{\"sdk\": \"kinect_v2\", \"joints\": {\n\"PELVIS\": [0, 0, 0]}}"));
      }),
      HasSubstr("m.json:2: joints.PELVIS: joint 'PELVIS' belongs to Azure Kinect, but the file declares "
                "\"sdk\": \"kinect_v2\""));
  EXPECT_THAT(inputErrorOf([&] {
                (void)readJointSkeleton(dir.write("a.csv", "joint,x,y,z\nHead,0,0,0\nNeck,0,1,0\nHandLeft,0,1,0\n"));
              }),
              HasSubstr("a.csv:4: cannot tell the SDK from the joint names: they fit Kinect v2 and Azure Kinect"));
}

TEST(ReadJointSkeletonRejects, MalformedJson) {
  TempDir dir;
  EXPECT_THAT(
      inputErrorOf([&] { (void)readJointSkeleton(dir.write("j.json", "{\"joints\": [\n[0, 0, 0],\n[1, 1 1]]}")); }),
      HasSubstr("j.json:3: syntax error"));
  EXPECT_THAT(
      inputErrorOf([&] { (void)readJointSkeleton(dir.write("s.json", "{\n\"sdk\": \"kinect_v3\", \"joints\": []}")); }),
      HasSubstr("s.json:2: sdk: expected \"kinect_v1\", \"kinect_v2\" or \"azure_kinect\", found '\"kinect_v3\"'"));
  EXPECT_THAT(inputErrorOf([&] { (void)readJointSkeleton(dir.write("n.json", "{\"bones\": []}")); }),
              HasSubstr("n.json:1: expected a \"joints\" object or array"));
}

}  // namespace
}  // namespace symskel::io
