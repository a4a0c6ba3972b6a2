// The fixture of the hardening tests (issue 25), run against the real binary: hardening_test.cpp and
// hardening_commits_test.cpp.
#pragma once

#include "cli_runner.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace symskel::cli::test {

inline const std::filesystem::path kCloud = samplesDir() / "test_animation.off";
inline const std::filesystem::path kSkeleton = samplesDir() / "test_animation.skeleton";
inline const std::filesystem::path kElephant = samplesDir() / "elephant.obj";

/// How long a run may take before it counts as hanging (it takes well under a second).
inline constexpr int kHang = 60;

/// A sanitizer build's binary cannot start under `ulimit -v` (ASan reserves terabytes of shadow address space,
/// TSan too): the runs that need an address-space limit leave it out there.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

/// "ulimit -v KIB", or nothing in a sanitizer build.
[[nodiscard]] inline std::string addressSpaceLimit(int kibibytes) {
  return kSanitized ? std::string() : "ulimit -v " + std::to_string(kibibytes);
}

/// The elephant's vertices repeated with jitter to `count` points, as a binary PLY: large enough that writing its
/// labels takes a while (the window a signal or a concurrent run has to hit).
[[nodiscard]] inline std::filesystem::path largeCloud(const std::filesystem::path& folder, std::size_t count) {
  std::vector<float> vertices;
  std::istringstream obj(readText(kElephant));
  for (std::string line; std::getline(obj, line);) {
    if (line.rfind("v ", 0) != 0) continue;
    std::istringstream values(line.substr(2));
    float x = 0, y = 0, z = 0;
    values >> x >> y >> z;
    vertices.insert(vertices.end(), {x, y, z});
  }
  std::mt19937 random(7);
  std::normal_distribution<float> jitter(0.0f, 0.002f);
  std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(count) +
                      "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  const std::size_t n = vertices.size() / 3;
  for (std::size_t i = 0; i < count; ++i) {
    for (int c = 0; c < 3; ++c) {
      const float value = vertices[3 * (i % n) + static_cast<std::size_t>(c)] + jitter(random);
      bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
    }
  }
  const std::filesystem::path path = folder / "large.ply";
  writeText(path, bytes);
  return path;
}

class CliHardening : public ::testing::Test {
 protected:
  [[nodiscard]] RunResult detect(const std::vector<std::string>& extra, const std::string& setup = {},
                                 const std::filesystem::path& cloud = kCloud) const {
    std::vector<std::string> arguments = {"detect", "--cloud", cloud.string(), "--quiet"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return runSymskelIn(setup, arguments, m_scratch, kHang);
  }

  /// The result file of a run: in the scratch folder, never in the working directory.
  [[nodiscard]] std::string out() const { return (m_scratch / "r.json").string(); }

  /// The mean of the elephant's vertices: skeletons built about it lie inside the cloud they are detected on.
  [[nodiscard]] static std::array<double, 3> elephantCentre() {
    double cx = 0, cy = 0, cz = 0;
    int count = 0;
    std::istringstream obj(readText(kElephant));
    for (std::string line; std::getline(obj, line);) {
      if (line.rfind("v ", 0) != 0) continue;
      std::istringstream values(line.substr(2));
      double x = 0, y = 0, z = 0;
      values >> x >> y >> z;
      cx += x, cy += y, cz += z, ++count;
    }
    return {cx / count, cy / count, cz / count};
  }

  /// A binary tree of `depth` levels about the elephant's centre (2^(depth+1) − 1 nodes), each bone 0.8 times its
  /// parent's, directions along the golden spiral by node number, written as .tgf.
  [[nodiscard]] std::filesystem::path treeSkeleton(int depth) const {
    const auto [cx, cy, cz] = elephantCentre();
    std::vector<std::array<double, 3>> nodes = {{cx, cy, cz}};
    std::string bones;
    std::vector<std::pair<int, double>> level = {{0, 20.0}};  // node, length of its children's bones
    for (int d = 0; d < depth; ++d) {
      std::vector<std::pair<int, double>> next;
      for (const auto& [parent, length] : level) {
        for (int child = 0; child < 2; ++child) {
          const int k = static_cast<int>(nodes.size());
          const double z = std::cos(k * 2.4);
          const double r = std::sqrt(1 - z * z);
          const double phi = k * std::numbers::pi * (3 - std::sqrt(5.0));
          const std::array<double, 3>& p = nodes[parent];
          nodes.push_back({p[0] + length * r * std::cos(phi), p[1] + length * r * std::sin(phi), p[2] + length * z});
          bones += std::to_string(parent + 1) + " " + std::to_string(k + 1) + "\n";
          next.emplace_back(k, 0.8 * length);
        }
      }
      level = std::move(next);
    }
    std::string text;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      text += std::to_string(k + 1) + " " + std::to_string(nodes[k][0]) + " " + std::to_string(nodes[k][1]) + " " +
              std::to_string(nodes[k][2]) + "\n";
    }
    const std::filesystem::path path = m_scratch / ("tree" + std::to_string(depth) + ".tgf");
    writeText(path, text + "#\n" + bones);
    return path;
  }

  /// A star skeleton: a centre at the elephant's middle and `arms` bones of 40 units to points spread evenly
  /// over a sphere (the golden spiral), written as .tgf; `complete` joins every pair of the sphere's points
  /// instead (a complete graph, no centre).
  [[nodiscard]] std::filesystem::path starSkeleton(int arms, bool complete = false) const {
    const auto [cx, cy, cz] = elephantCentre();
    std::string nodes;
    std::string bones;
    int id = 1;
    if (!complete) {
      nodes += "1\t" + std::to_string(cx) + "\t" + std::to_string(cy) + "\t" + std::to_string(cz) + "\n";
      ++id;
    }
    for (int k = 0; k < arms; ++k) {
      const double z = 1 - 2 * (k + 0.5) / arms;
      const double r = std::sqrt(1 - z * z);
      const double phi = k * std::numbers::pi * (3 - std::sqrt(5.0));
      nodes += std::to_string(id++) + "\t" + std::to_string(cx + 40 * r * std::cos(phi)) + "\t" +
               std::to_string(cy + 40 * r * std::sin(phi)) + "\t" + std::to_string(cz + 40 * z) + "\n";
    }
    if (complete) {
      for (int a = 1; a <= arms; ++a) {
        for (int b = a + 1; b <= arms; ++b) bones += std::to_string(a) + "\t" + std::to_string(b) + "\n";
      }
    } else {
      for (int k = 2; k <= arms + 1; ++k) bones += "1\t" + std::to_string(k) + "\n";
    }
    const std::filesystem::path path = m_scratch / ((complete ? "complete" : "star") + std::to_string(arms) + ".tgf");
    writeText(path, nodes + "#\n" + bones);
    return path;
  }

  ScratchDir m_scratch;
};

}  // namespace symskel::cli::test
