// Construction (see the header): every bone carries one tube, a surface of revolution with an elliptic cross
// section and a radius varying linearly along the bone, closed by (possibly squashed) elliptic caps. The surface
// of the shape is the boundary of the union of the tubes: points are drawn uniformly by area on the tubes of
// the symmetric rest pose and kept if they lie at x < 0 and inside no other tube. The kept half is mirrored
// (point i + K is the mirror of point i), then posed by linear blend skinning of forward-kinematics bone
// transforms, blended across each joint over the joint's radius so that bent limbs stay closed.
#include "symskel/testing/synthetic_shapes.h"

#include "symskel/core/error.h"
#include "symskel/core/virtual_scan.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace symskel::testing {

using namespace core;  // the shapes are built of core's types throughout

namespace {

using Mat3 = Eigen::Matrix3d;

constexpr double kPi = std::numbers::pi;

std::uint64_t splitMix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27U)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31U);
}

/// Independent random streams per purpose, so that e.g. adding noise leaves the sampled geometry unchanged.
enum class Stream : std::uint64_t { Sampling = 1, Pose = 2, Noise = 3, Views = 4 };

std::uint64_t streamSeed(std::uint64_t seed, Stream stream) {
  return splitMix(splitMix(seed) ^ static_cast<std::uint64_t>(stream));
}

std::mt19937_64 makeStream(std::uint64_t seed, Stream stream) { return std::mt19937_64(streamSeed(seed, stream)); }

Vec3 mirror(const Vec3& p) { return {-p.x(), p.y(), p.z()}; }

/// The tube of one bone, in the bone's rest frame (origin at the proximal joint, e along the bone).
/// Lengths are absolute; sx, sy scale the cross section along u, v; c0, c1 squash the caps along e.
struct TubeShape {
  double r0 = 0.05;  ///< radius at a0
  double r1 = 0.05;  ///< radius at a1
  double sx = 1;     ///< cross-section scale along u (lateral for bones in the mid-plane)
  double sy = 1;     ///< cross-section scale along v
  double a0 = 0;     ///< start of the straight part, as a fraction of the bone length
  double a1 = 1;     ///< end of the straight part, as a fraction of the bone length
  double c0 = 1;     ///< axial extent of the start cap, as a multiple of r0
  double c1 = 1;     ///< axial extent of the end cap, as a multiple of r1
};

class Tube {
 public:
  Tube(const Vec3& from, const Vec3& to, const TubeShape& shape) : m_origin(from) {
    const double length = (to - from).norm();
    m_e = (to - from) / length;
    Vec3 side = Vec3::UnitX();
    if (std::abs(m_e.dot(side)) > 0.95) side = Vec3::UnitZ();
    m_u = (side - side.dot(m_e) * m_e).normalized();
    m_v = m_e.cross(m_u);
    m_a0 = shape.a0 * length;
    m_a1 = shape.a1 * length;
    m_r0 = shape.r0;
    m_r1 = shape.r1;
    m_sx = shape.sx;
    m_sy = shape.sy;
    m_c0 = shape.c0;
    m_c1 = shape.c1;
    integrate();
  }

  /// The same tube reflected through x = 0 (its frame becomes left-handed, which the formulas allow).
  [[nodiscard]] Tube mirrored() const {
    Tube t = *this;
    t.m_origin = mirror(m_origin);
    t.m_e = mirror(m_e);
    t.m_u = mirror(m_u);
    t.m_v = mirror(m_v);
    return t;
  }

  [[nodiscard]] double area() const { return m_area; }
  [[nodiscard]] double startRadius() const { return m_r0; }

  /// Strictly inside (a relative margin keeps points on a coincident surface outside).
  [[nodiscard]] bool contains(const Vec3& q) const {
    const Vec3 d = q - m_origin;
    const double a = d.dot(m_e);
    if (a <= aMin() || a >= aMax()) return false;
    double r2 = 0;
    double rrp = 0;
    profile(a, r2, rrp);
    const double pu = d.dot(m_u) / m_sx;
    const double pv = d.dot(m_v) / m_sy;
    return pu * pu + pv * pv < r2 * (1 - 1e-6);
  }

  /// A point drawn uniformly by area: position, outward normal and axial coordinate a.
  void sample(std::mt19937_64& rng, Vec3& position, Vec3& normal, double& axial) const {
    std::uniform_real_distribution<double> along(aMin(), aMax());
    std::uniform_real_distribution<double> angle(0, 2 * kPi);
    std::uniform_real_distribution<double> unit(0, 1);
    for (;;) {
      const double a = along(rng);
      const double theta = angle(rng);
      if (unit(rng) * m_maxDensity > density(a, theta)) continue;
      surface(a, theta, position, normal);
      axial = a;
      return;
    }
  }

  /// The surface point at axial coordinate a and angle theta, and its outward unit normal.
  void surface(double a, double theta, Vec3& position, Vec3& normal) const {
    double r2 = 0;
    double rrp = 0;
    profile(a, r2, rrp);
    const double r = std::sqrt(std::max(r2, 0.0));
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    position = m_origin + a * m_e + r * (m_sx * c * m_u + m_sy * s * m_v);
    // Gradient of (u/sx)² + (v/sy)² − r(a)², scaled by sx·sy/2.
    normal = (r * m_sy * c * m_u + r * m_sx * s * m_v - rrp * m_sx * m_sy * m_e).normalized();
  }

 private:
  [[nodiscard]] double aMin() const { return m_a0 - m_c0 * m_r0; }
  [[nodiscard]] double aMax() const { return m_a1 + m_c1 * m_r1; }

  /// r(a)² and r(a)·r'(a) (finite at the cap poles, where r' is not).
  void profile(double a, double& r2, double& rrp) const {
    if (a < m_a0) {
      const double t = (a - m_a0) / m_c0;
      r2 = m_r0 * m_r0 - t * t;
      rrp = -(a - m_a0) / (m_c0 * m_c0);
    } else if (a > m_a1) {
      const double t = (a - m_a1) / m_c1;
      r2 = m_r1 * m_r1 - t * t;
      rrp = -(a - m_a1) / (m_c1 * m_c1);
    } else {
      const double slope = m_a1 > m_a0 ? (m_r1 - m_r0) / (m_a1 - m_a0) : 0.0;
      const double r = m_r0 + slope * (a - m_a0);
      r2 = r * r;
      rrp = r * slope;
    }
  }

  /// Area element |∂P/∂a × ∂P/∂θ|.
  [[nodiscard]] double density(double a, double theta) const {
    double r2 = 0;
    double rrp = 0;
    profile(a, r2, rrp);
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    return std::sqrt(std::max(r2, 0.0) * (m_sy * m_sy * c * c + m_sx * m_sx * s * s) +
                     rrp * rrp * m_sx * m_sx * m_sy * m_sy);
  }

  void integrate() {
    constexpr int kAxial = 512;
    constexpr int kAngular = 64;
    const double da = (aMax() - aMin()) / kAxial;
    const double dt = 2 * kPi / kAngular;
    m_area = 0;
    m_maxDensity = 0;
    for (int i = 0; i <= kAxial; ++i) {
      for (int j = 0; j < kAngular; ++j) {
        const double f = density(aMin() + i * da, j * dt);
        m_maxDensity = std::max(m_maxDensity, f);
        if (i < kAxial) m_area += density(aMin() + (i + 0.5) * da, (j + 0.5) * dt) * da * dt;
      }
    }
    m_maxDensity *= 1.1;  // margin for maxima between the grid points
  }

  Vec3 m_origin;
  Vec3 m_e, m_u, m_v;
  double m_a0 = 0, m_a1 = 0, m_r0 = 0, m_r1 = 0, m_sx = 1, m_sy = 1, m_c0 = 1, m_c1 = 1;
  double m_area = 0;
  double m_maxDensity = 0;
};

/// A joint rotation of the asymmetric pose: the bone turns by 15–40° about its proximal joint towards a target
/// direction (rest-pose coordinates). Side bones give a target per side; mid-plane bones pick one at random.
struct Motion {
  int bone = 0;  ///< half-shape bone
  Vec3 left;     ///< target for the left bone (mid-plane bones: one of the two choices)
  Vec3 right;    ///< target for the right bone, in world coordinates (mid-plane bones: the other choice)
};

/// The left half and the mid-plane of a shape in its symmetric rest pose: nodes with x == 0 lie on the mirror
/// plane, nodes with x < 0 on the left. Bones run from the root outwards and are listed parents first.
struct HalfShape {
  std::vector<Vec3> nodes;
  std::vector<std::pair<int, int>> bones;
  std::vector<TubeShape> tubes;
  std::vector<int> bonePart;           ///< per bone: its limb (index into partNames)
  std::vector<std::string> partNames;  ///< the limbs of the half shape ("arm": the left and the right arm)
  std::vector<Motion> motions;

  int node(double x, double y, double z) {
    nodes.emplace_back(x, y, z);
    return static_cast<int>(nodes.size()) - 1;
  }
  int part(const std::string& name) {
    partNames.push_back(name);
    return static_cast<int>(partNames.size()) - 1;
  }
  int bone(int from, int to, const TubeShape& tube, int limb) {
    bones.emplace_back(from, to);
    tubes.push_back(tube);
    bonePart.push_back(limb);
    return static_cast<int>(bones.size()) - 1;
  }
};

/// The full rest-pose rig: the mirrored skeleton, its tubes (one per bone) and the bone hierarchy.
struct Rig {
  Skeleton skeleton;
  std::vector<int> nodePartner;
  std::vector<int> bonePartner;
  std::vector<int> boneHalf;  ///< per bone: the half-shape bone it was made from
  std::vector<int> boneSide;  ///< per bone: 0 on the mirror plane, 1 left, 2 right
  std::vector<Tube> tubes;
  std::vector<int> parentBone;  ///< -1 for bones leaving the root
  std::vector<std::vector<int>> childBones;
  std::vector<int> boneOrder;  ///< parents before children
  std::vector<double> boneLength;
  std::vector<Mat3> localRotation;  ///< per bone, about its proximal joint (rest coordinates)
};

Rig buildRig(const HalfShape& half) {
  Rig rig;
  const int halfNodes = static_cast<int>(half.nodes.size());
  std::vector<int> fullIndex(halfNodes, -1);
  std::vector<int> mirrorIndex(halfNodes, -1);
  for (int i = 0; i < halfNodes; ++i) {
    if (half.nodes[i].x() == 0) {
      fullIndex[i] = mirrorIndex[i] = rig.skeleton.nodeCount();
      rig.skeleton.nodes.push_back(half.nodes[i]);
    }
  }
  for (int i = 0; i < halfNodes; ++i) {
    if (half.nodes[i].x() < 0) {
      fullIndex[i] = rig.skeleton.nodeCount();
      rig.skeleton.nodes.push_back(half.nodes[i]);
    }
  }
  for (int i = 0; i < halfNodes; ++i) {
    if (half.nodes[i].x() < 0) {
      mirrorIndex[i] = rig.skeleton.nodeCount();
      rig.skeleton.nodes.push_back(mirror(half.nodes[i]));
    }
    if (half.nodes[i].x() > 0) throw std::logic_error("synthetic shapes: half-shape nodes must have x <= 0");
  }
  rig.nodePartner.resize(rig.skeleton.nodes.size());
  for (int i = 0; i < halfNodes; ++i) {
    rig.nodePartner[fullIndex[i]] = mirrorIndex[i];
    rig.nodePartner[mirrorIndex[i]] = fullIndex[i];
  }

  // Bones: mid-plane bones, then left bones, then their mirrors (same order).
  std::vector<int> halfToFullBone(half.bones.size(), -1);
  std::vector<int> halfToMirrorBone(half.bones.size(), -1);
  std::vector<TubeShape> shapes;
  auto isMid = [&](std::size_t b) {
    return half.nodes[half.bones[b].first].x() == 0 && half.nodes[half.bones[b].second].x() == 0;
  };
  for (int pass = 0; pass < 3; ++pass) {
    for (std::size_t b = 0; b < half.bones.size(); ++b) {
      if ((pass == 0) != isMid(b)) continue;
      const auto [from, to] = half.bones[b];
      const int index = static_cast<int>(rig.skeleton.edges.size());
      if (pass < 2) {
        rig.skeleton.edges.emplace_back(fullIndex[from], fullIndex[to]);
        halfToFullBone[b] = index;
        if (pass == 0) halfToMirrorBone[b] = index;
      } else {
        rig.skeleton.edges.emplace_back(mirrorIndex[from], mirrorIndex[to]);
        halfToMirrorBone[b] = index;
      }
      shapes.push_back(half.tubes[b]);
      rig.boneHalf.push_back(static_cast<int>(b));
      rig.boneSide.push_back(pass);
    }
  }
  const int boneCount = static_cast<int>(rig.skeleton.edges.size());
  rig.bonePartner.resize(boneCount);
  for (std::size_t b = 0; b < half.bones.size(); ++b) {
    rig.bonePartner[halfToFullBone[b]] = halfToMirrorBone[b];
    rig.bonePartner[halfToMirrorBone[b]] = halfToFullBone[b];
  }

  // Tubes: the right ones are exact reflections of the left ones, so the union is exactly symmetric.
  rig.tubes.reserve(boneCount);
  for (int b = 0; b < boneCount; ++b) {
    const auto [from, to] = rig.skeleton.edges[b];
    const bool right = rig.skeleton.nodes[to].x() > 0;
    if (right) {
      rig.tubes.push_back(rig.tubes[rig.bonePartner[b]].mirrored());
    } else {
      rig.tubes.emplace_back(rig.skeleton.nodes[from], rig.skeleton.nodes[to], shapes[b]);
    }
    rig.boneLength.push_back((rig.skeleton.nodes[to] - rig.skeleton.nodes[from]).norm());
  }

  rig.parentBone.assign(boneCount, -1);
  rig.childBones.assign(boneCount, {});
  for (int b = 0; b < boneCount; ++b) {
    for (int c = 0; c < boneCount; ++c) {
      if (rig.skeleton.edges[c].first == rig.skeleton.edges[b].second) {
        rig.parentBone[c] = b;
        rig.childBones[b].push_back(c);
      }
    }
  }
  std::vector<bool> placed(boneCount, false);
  while (static_cast<int>(rig.boneOrder.size()) < boneCount) {
    const std::size_t before = rig.boneOrder.size();
    for (int b = 0; b < boneCount; ++b) {
      if (!placed[b] && (rig.parentBone[b] < 0 || placed[rig.parentBone[b]])) {
        placed[b] = true;
        rig.boneOrder.push_back(b);
      }
    }
    if (rig.boneOrder.size() == before) throw std::logic_error("synthetic shapes: the bones form a cycle");
  }

  rig.localRotation.assign(boneCount, Mat3::Identity());
  return rig;
}

/// Draws the asymmetric pose: a local rotation per moving bone, different on the two sides.
void drawPose(const HalfShape& half, Rig& rig, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(15.0 * kPi / 180.0, 40.0 * kPi / 180.0);
  std::normal_distribution<double> jitter(0.0, 0.15);
  std::bernoulli_distribution coin(0.5);
  auto rotationTowards = [&](int bone, Vec3 target) {
    target = (target.normalized() + Vec3(jitter(rng), jitter(rng), jitter(rng))).normalized();
    const auto [from, to] = rig.skeleton.edges[bone];
    const Vec3 direction = (rig.skeleton.nodes[to] - rig.skeleton.nodes[from]).normalized();
    Vec3 axis = direction.cross(target);
    if (axis.norm() < 1e-6) axis = direction.unitOrthogonal();
    rig.localRotation[bone] = Eigen::AngleAxisd(angle(rng), axis.normalized()).toRotationMatrix();
  };
  // The full index of a half bone: the left (or mid) bone whose edge matches.
  auto fullBone = [&](int halfBone) {
    const Vec3& from = half.nodes[half.bones[halfBone].first];
    const Vec3& to = half.nodes[half.bones[halfBone].second];
    for (int b = 0; b < static_cast<int>(rig.skeleton.edges.size()); ++b) {
      const auto [f, t] = rig.skeleton.edges[b];
      if (rig.skeleton.nodes[f] == from && rig.skeleton.nodes[t] == to) return b;
    }
    throw std::logic_error("synthetic shapes: motion on an unknown bone");
  };
  for (const Motion& motion : half.motions) {
    const int bone = fullBone(motion.bone);
    const int partner = rig.bonePartner[bone];
    if (partner == bone) {
      rotationTowards(bone, coin(rng) ? motion.left : motion.right);
    } else {
      rotationTowards(bone, motion.left);
      rotationTowards(partner, motion.right);
    }
  }
}

/// Odd smoothstep on [−1, 1] (−1 → −1, 0 → 0, 1 → 1, flat at both ends), clamped outside.
double smoothStep(double x) {
  x = std::clamp(x, -1.0, 1.0);
  return 0.5 * x * (3 - x * x);
}

struct RestSample {
  Vec3 position;
  Vec3 normal;
  int bone = 0;
  double axial = 0;  ///< along the bone from its proximal joint
};

/// K points on the part of the rest surface with x < 0, uniform by area.
std::vector<RestSample> sampleLeftHalf(const Rig& rig, int count, std::mt19937_64& rng) {
  std::vector<double> areas;
  for (const Tube& tube : rig.tubes) areas.push_back(tube.area());
  std::discrete_distribution<int> pickTube(areas.begin(), areas.end());
  std::vector<RestSample> samples;
  samples.reserve(count);
  const long long maxAttempts = 1000LL * std::max(count, 1);
  for (long long attempt = 0; static_cast<int>(samples.size()) < count; ++attempt) {
    if (attempt > maxAttempts) throw std::logic_error("synthetic shapes: the surface sampling does not converge");
    RestSample s;
    s.bone = pickTube(rng);
    rig.tubes[s.bone].sample(rng, s.position, s.normal, s.axial);
    if (!(s.position.x() < 0)) continue;
    bool hidden = false;
    for (std::size_t t = 0; t < rig.tubes.size() && !hidden; ++t) {
      hidden = static_cast<int>(t) != s.bone && rig.tubes[t].contains(s.position);
    }
    if (!hidden) samples.push_back(s);
  }
  return samples;
}

/// One point exactly on the mirror plane (its own partner), on the outer surface of a mid-plane tube.
RestSample samplePlanePoint(const Rig& rig, std::mt19937_64& rng) {
  std::vector<double> areas;
  for (std::size_t b = 0; b < rig.tubes.size(); ++b) {
    areas.push_back(rig.bonePartner[b] == static_cast<int>(b) ? rig.tubes[b].area() : 0.0);
  }
  std::discrete_distribution<int> pickTube(areas.begin(), areas.end());
  std::bernoulli_distribution side(0.5);
  for (int attempt = 0; attempt < 100000; ++attempt) {
    RestSample s;
    s.bone = pickTube(rng);
    Vec3 unused;
    rig.tubes[s.bone].sample(rng, unused, s.normal, s.axial);
    // Mid-plane tubes have u = x, so θ = ±π/2 lies on the plane.
    rig.tubes[s.bone].surface(s.axial, side(rng) ? kPi / 2 : -kPi / 2, s.position, s.normal);
    s.position.x() = 0;
    s.normal.x() = 0;
    s.normal.normalize();
    bool hidden = false;
    for (std::size_t t = 0; t < rig.tubes.size() && !hidden; ++t) {
      hidden = static_cast<int>(t) != s.bone && rig.tubes[t].contains(s.position);
    }
    if (!hidden) return s;
  }
  throw std::logic_error("synthetic shapes: no point on the mirror plane");
}

struct Affine {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();
};

/// Forward kinematics: the world transform of every bone.
std::vector<Affine> boneTransforms(const Rig& rig) {
  std::vector<Affine> world(rig.tubes.size());
  for (const int b : rig.boneOrder) {
    const Vec3& joint = rig.skeleton.nodes[rig.skeleton.edges[b].first];
    const Mat3& local = rig.localRotation[b];
    const Affine parent = rig.parentBone[b] < 0 ? Affine{} : world[rig.parentBone[b]];
    world[b].rotation = parent.rotation * local;
    world[b].translation = parent.rotation * (joint - local * joint) + parent.translation;
  }
  return world;
}

/// Linear blend skinning of the cloud and rigid posing of the skeleton.
void applyPose(const Rig& rig, SyntheticShape& shape, const std::vector<double>& axial) {
  const std::vector<Affine> world = boneTransforms(rig);
  for (std::size_t i = 0; i < shape.cloud.points.size(); ++i) {
    const int b = shape.pointBone[i];
    const double a = axial[i];
    double weightParent = 0;
    double weightChild = 0;
    const int parent = rig.parentBone[b];
    if (parent >= 0) weightParent = 0.5 * (1 - smoothStep(a / rig.tubes[b].startRadius()));
    const int child = rig.childBones[b].size() == 1 ? rig.childBones[b].front() : -1;
    if (child >= 0) weightChild = 0.5 * (1 - smoothStep((rig.boneLength[b] - a) / rig.tubes[child].startRadius()));
    if (weightParent + weightChild > 1) {
      const double sum = weightParent + weightChild;
      weightParent /= sum;
      weightChild /= sum;
    }
    const double weightSelf = 1 - weightParent - weightChild;
    Mat3 rotation = weightSelf * world[b].rotation;
    Vec3 translation = weightSelf * world[b].translation;
    if (weightParent > 0) {
      rotation += weightParent * world[parent].rotation;
      translation += weightParent * world[parent].translation;
    }
    if (weightChild > 0) {
      rotation += weightChild * world[child].rotation;
      translation += weightChild * world[child].translation;
    }
    shape.cloud.points[i] = rotation * shape.cloud.points[i] + translation;
    shape.cloud.normals[i] = (rotation * shape.cloud.normals[i]).normalized();
  }
  for (int b = 0; b < static_cast<int>(world.size()); ++b) {
    const int to = rig.skeleton.edges[b].second;
    shape.skeleton.nodes[to] = world[b].rotation * rig.skeleton.nodes[to] + world[b].translation;
  }
}

SyntheticShape makeShape(const HalfShape& half, const SyntheticOptions& options) {
  if (options.points < 2)
    throw ParameterError("synthetic shapes: need at least two points, got " + std::to_string(options.points));
  if (options.noise < 0) throw ParameterError("synthetic shapes: the noise must be >= 0");
  if (options.views < 0) throw ParameterError("synthetic shapes: the view count must be >= 0");
  Rig rig = buildRig(half);

  std::mt19937_64 samplingRng = makeStream(options.seed, Stream::Sampling);
  const int halfCount = options.points / 2;
  std::vector<RestSample> rest = sampleLeftHalf(rig, halfCount, samplingRng);
  const bool planePoint = options.points % 2 == 1;

  SyntheticShape shape;
  // Limbs: one part per half-shape limb on the mirror plane, a left and a right part for the others; each
  // limb's parts form one orbit.
  std::map<std::pair<int, int>, int> partOf;  // (half limb, side) → part
  std::vector<int> bonePartIndex(rig.skeleton.edges.size());
  for (std::size_t b = 0; b < rig.skeleton.edges.size(); ++b) {
    const int limb = half.bonePart[static_cast<std::size_t>(rig.boneHalf[b])];
    const int side = rig.boneSide[b];
    const auto [it, added] = partOf.emplace(std::make_pair(limb, side), static_cast<int>(shape.partNames.size()));
    if (added) {
      static const char* const prefix[] = {"", "left ", "right "};
      shape.partNames.push_back(prefix[side] + half.partNames[static_cast<std::size_t>(limb)]);
      shape.partOrbit.push_back(limb);
    }
    bonePartIndex[b] = it->second;
  }
  shape.skeleton = rig.skeleton;
  shape.trueSkeletonPartner = rig.nodePartner;
  shape.trueBonePartner = rig.bonePartner;
  const std::size_t total = static_cast<std::size_t>(options.points);
  shape.cloud.points.resize(total);
  shape.cloud.normals.resize(total);
  shape.truePartner.resize(total);
  shape.pointBone.resize(total);
  shape.pointPart.resize(total);
  shape.surfaceMap.resize(total);
  std::vector<double> axial(total);
  auto store = [&](std::size_t index, const RestSample& s, bool mirrored, int partner) {
    const int bone = mirrored ? rig.bonePartner[s.bone] : s.bone;
    shape.cloud.points[index] = mirrored ? mirror(s.position) : s.position;
    shape.cloud.normals[index] = mirrored ? mirror(s.normal) : s.normal;
    shape.truePartner[index] = partner;
    shape.pointBone[index] = bone;
    shape.pointPart[index] = bonePartIndex[static_cast<std::size_t>(bone)];
    const auto [from, to] = rig.skeleton.edges[bone];
    shape.surfaceMap[index] = s.axial < 0.5 * rig.boneLength[bone] ? from : to;
    axial[index] = s.axial;
  };
  for (int i = 0; i < halfCount; ++i) {
    store(i, rest[i], false, i + halfCount);
    store(i + halfCount, rest[i], true, i);
  }
  if (planePoint) store(total - 1, samplePlanePoint(rig, samplingRng), false, static_cast<int>(total) - 1);

  if (options.asymmetricPose) {
    std::mt19937_64 poseRng = makeStream(options.poseSeed.value_or(options.seed), Stream::Pose);
    drawPose(half, rig, poseRng);
    applyPose(rig, shape, axial);
  }

  const double spacing = meanSpacing(shape.cloud.points);
  const double sigma = options.noise * spacing;
  if (sigma > 0) {
    std::mt19937_64 noiseRng = makeStream(options.seed, Stream::Noise);
    std::normal_distribution<double> gauss(0.0, sigma);
    for (Vec3& p : shape.cloud.points) p += Vec3(gauss(noiseRng), gauss(noiseRng), gauss(noiseRng));
  }

  if (options.views > 0) {
    VirtualScanOptions scan;
    scan.views = options.views;
    scan.seed = streamSeed(options.seed, Stream::Views);
    scan.elevation = 20;
    scan.up = Vec3::UnitY();
    scan.cellSize = spacing;
    scan.noiseSigma = sigma;
    const std::vector<bool> keep = virtualScan(shape.cloud.points, shape.cloud.normals, scan).visible;
    std::vector<int> newIndex(total, -1);
    int kept = 0;
    for (std::size_t i = 0; i < total; ++i) {
      if (keep[i]) newIndex[i] = kept++;
    }
    SyntheticShape partial;
    partial.skeleton = std::move(shape.skeleton);
    partial.trueSkeletonPartner = std::move(shape.trueSkeletonPartner);
    partial.trueBonePartner = std::move(shape.trueBonePartner);
    partial.partNames = std::move(shape.partNames);
    partial.partOrbit = std::move(shape.partOrbit);
    for (std::size_t i = 0; i < total; ++i) {
      if (!keep[i]) continue;
      partial.cloud.points.push_back(shape.cloud.points[i]);
      partial.cloud.normals.push_back(shape.cloud.normals[i]);
      partial.truePartner.push_back(newIndex[shape.truePartner[i]]);
      partial.pointBone.push_back(shape.pointBone[i]);
      partial.pointPart.push_back(shape.pointPart[i]);
      partial.surfaceMap.push_back(shape.surfaceMap[i]);
    }
    return partial;
  }
  return shape;
}

}  // namespace

SyntheticShape makeHumanoid(const SyntheticOptions& options) {
  // Metres, y up, z forward, left at x < 0: 1.75 tall, arms (0.56) clearly shorter and thinner than legs (0.84).
  HalfShape h;
  const int spine = h.node(0, 1.15, 0);  // the root
  const int pelvis = h.node(0, 0.95, 0);
  const int chest = h.node(0, 1.38, 0);
  const int neck = h.node(0, 1.52, 0);
  const int head = h.node(0, 1.74, 0);
  const int hip = h.node(-0.09, 0.92, 0);
  const int knee = h.node(-0.10, 0.50, 0.01);
  const int foot = h.node(-0.10, 0.08, 0);
  const double down = 50.0 * kPi / 180.0;  // A-pose: arms 50° below the horizontal
  const Vec3 armDirection(-std::cos(down), -std::sin(down), 0);
  const Vec3 shoulderAt(-0.19, 1.40, 0);
  const Vec3 elbowAt = shoulderAt + 0.29 * armDirection;
  const Vec3 handAt = elbowAt + 0.27 * armDirection;
  const int shoulder = h.node(shoulderAt.x(), shoulderAt.y(), shoulderAt.z());
  const int elbow = h.node(elbowAt.x(), elbowAt.y(), elbowAt.z());
  const int hand = h.node(handAt.x(), handAt.y(), handAt.z());

  const int trunk = h.part("trunk");
  const int headLimb = h.part("head");
  const int arm = h.part("arm");
  const int leg = h.part("leg");
  h.bone(spine, pelvis, {.r0 = 0.13, .r1 = 0.16, .sy = 0.62, .c1 = 0.7}, trunk);  // abdomen and hips
  h.bone(spine, chest, {.r0 = 0.13, .r1 = 0.18, .sy = 0.6, .c1 = 0.6}, trunk);    // chest, flat shoulders
  h.bone(chest, neck, {.r0 = 0.05, .r1 = 0.05}, headLimb);
  h.bone(neck, head, {.r0 = 0.105, .r1 = 0.105, .a0 = 0.55, .a1 = 0.55}, headLimb);  // a sphere
  h.bone(pelvis, hip, {.r0 = 0.07, .r1 = 0.07}, leg);
  const int thigh = h.bone(hip, knee, {.r0 = 0.085, .r1 = 0.06}, leg);
  const int shin = h.bone(knee, foot, {.r0 = 0.06, .r1 = 0.045}, leg);
  h.bone(chest, shoulder, {.r0 = 0.055, .r1 = 0.055}, arm);
  const int upperArm = h.bone(shoulder, elbow, {.r0 = 0.05, .r1 = 0.04}, arm);
  const int forearm = h.bone(elbow, hand, {.r0 = 0.04, .r1 = 0.032}, arm);

  // Walking: the left thigh swings forward, the right one back; the left arm is raised sideways, the right
  // one forward; knees and elbows flex.
  h.motions = {
      {thigh, Vec3(0, 0, 1), Vec3(0, 0, -1)},
      {shin, Vec3(0, 0, -1), Vec3(0, 0, -1)},
      {upperArm, Vec3(-1, 1, 0), Vec3(0, 0, 1)},
      {forearm, Vec3(0, 0.5, 1), Vec3(0, 0.5, 1)},
  };
  return makeShape(h, options);
}

SyntheticShape makeQuadruped(const SyntheticOptions& options) {
  // A dog of 1.6 units nose to tail tip, z forward: hind legs (0.65 from the hip) longer than front legs (0.50).
  HalfShape q;
  const int spine = q.node(0, 0.64, 0);  // the root
  const int pelvis = q.node(0, 0.62, -0.36);
  const int chest = q.node(0, 0.64, 0.34);
  const int tailMid = q.node(0, 0.66, -0.62);
  const int tailTip = q.node(0, 0.58, -0.85);
  const int neck = q.node(0, 0.84, 0.50);
  const int nose = q.node(0, 0.80, 0.74);
  const int hip = q.node(-0.09, 0.60, -0.36);
  const int knee = q.node(-0.10, 0.34, -0.24);
  const int hindFoot = q.node(-0.10, 0.02, -0.40);
  const int shoulder = q.node(-0.09, 0.52, 0.34);
  const int elbow = q.node(-0.10, 0.28, 0.36);
  const int frontFoot = q.node(-0.10, 0.02, 0.34);

  const int trunk = q.part("trunk");
  const int tail = q.part("tail");
  const int headLimb = q.part("head");
  const int frontLeg = q.part("front leg");
  const int hindLeg = q.part("hind leg");
  q.bone(spine, pelvis, {.r0 = 0.15, .r1 = 0.13, .sx = 0.8, .c1 = 0.8}, trunk);
  q.bone(spine, chest, {.r0 = 0.15, .r1 = 0.15, .sx = 0.8, .c1 = 0.9}, trunk);
  const int tailBase = q.bone(pelvis, tailMid, {.r0 = 0.035, .r1 = 0.028}, tail);
  q.bone(tailMid, tailTip, {.r0 = 0.028, .r1 = 0.015}, tail);
  q.bone(chest, neck, {.r0 = 0.07, .r1 = 0.06}, headLimb);
  q.bone(neck, nose, {.r0 = 0.09, .r1 = 0.04, .a0 = 0.25, .a1 = 0.85}, headLimb);  // skull blob tapering to a snout
  q.bone(pelvis, hip, {.r0 = 0.07, .r1 = 0.07}, hindLeg);
  const int thigh = q.bone(hip, knee, {.r0 = 0.065, .r1 = 0.045}, hindLeg);
  const int hindShin = q.bone(knee, hindFoot, {.r0 = 0.04, .r1 = 0.03}, hindLeg);
  q.bone(chest, shoulder, {.r0 = 0.06, .r1 = 0.06}, frontLeg);
  const int upperLeg = q.bone(shoulder, elbow, {.r0 = 0.055, .r1 = 0.042}, frontLeg);
  const int foreleg = q.bone(elbow, frontFoot, {.r0 = 0.038, .r1 = 0.03}, frontLeg);

  // Trotting: both left legs swing forward and both right legs back (so front and hind legs never meet);
  // the lower legs flex against the swing, keeping the feet below the body; the tail wags to a random side.
  q.motions = {
      {thigh, Vec3(0, 0, 1), Vec3(0, 0, -1)},        {hindShin, Vec3(0, 0, -1), Vec3(0, 0, 1)},
      {upperLeg, Vec3(0, 0, 1), Vec3(0, 0, -1)},     {foreleg, Vec3(0, 0, -1), Vec3(0, 0, 1)},
      {tailBase, Vec3(-1, 0.3, 0), Vec3(1, 0.3, 0)},
  };
  return makeShape(q, options);
}

}  // namespace symskel::testing
