#include "symskel/core/evaluation.h"

#include "disjoint_sets.h"
#include "symskel/core/error.h"
#include "symskel/core/point_index.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <string>
#include <utility>

namespace symskel::core {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Normalised distances within this of a threshold count as within it (an exact shift must not miss its step
/// by a rounding error).
constexpr double kTolerance = 1e-9;

[[noreturn]] void fail(const std::string& what) { throw InputError("evaluation: " + what); }

void checkIndex(int index, std::size_t count, bool allowNone, const std::string& what) {
  if ((allowNone && index == -1) || (index >= 0 && static_cast<std::size_t>(index) < count)) return;
  fail(what + " " + std::to_string(index) + " is out of range for " + std::to_string(count) + " points");
}

void validate(const std::vector<Vec3>& points, const EvaluatedDetection& detection,
              const std::vector<std::vector<int>>& truePartners, const std::vector<std::array<int, 3>>& triangles,
              const EvaluationOptions& options) {
  const std::size_t n = points.size();
  const std::size_t m = detection.samples.size();
  if (!(options.thresholdStep > 0) || !(options.maxThreshold > 0)) {
    fail("the threshold step and the largest threshold must be > 0");
  }
  if (truePartners.size() != n) {
    fail("the ground truth has " + std::to_string(truePartners.size()) + " entries for " + std::to_string(n) +
         " points");
  }
  if (detection.detectedPartner.size() != m) fail("one detected partner per sample expected");
  if (detection.sampleRegion.empty() != detection.sampleOrbit.empty()) {
    fail("sample regions and sample orbits: give both or neither");
  }
  if (!detection.sampleRegion.empty() && (detection.sampleRegion.size() != m || detection.sampleOrbit.size() != m)) {
    fail("one region and one orbit per sample expected");
  }
  for (std::size_t s = 0; s < m; ++s) {
    checkIndex(detection.samples[s], n, false, "sample");
    checkIndex(detection.detectedPartner[s], n, true, "detected partner");
    if (!detection.sampleRegion.empty()) {
      const int region = detection.sampleRegion[s];
      if (region < -1 || region >= static_cast<int>(detection.regionCounterpart.size())) {
        fail("region " + std::to_string(region) + " of sample " + std::to_string(s) + " has no counterpart entry");
      }
    }
  }
  for (const auto& partners : truePartners) {
    for (const int p : partners) checkIndex(p, n, false, "true partner");
  }
  for (const auto& triangle : triangles) {
    for (const int v : triangle) checkIndex(v, n, false, "triangle vertex");
  }
  if (options.distance == EvaluationDistance::MeshGeodesic && triangles.empty()) {
    fail("a mesh geodesic distance needs a mesh (triangles)");
  }
}

double totalArea(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles) {
  double area = 0;
  for (const auto& t : triangles) area += 0.5 * (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]).norm();
  return area;
}

/// Shortest paths along mesh edges from one vertex to the nearest of a set of targets, searched no farther than a
/// cutoff. Distances are reset through the touched list so that repeated queries cost only what they visit.
class EdgeDijkstra {
 public:
  EdgeDijkstra(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles)
      : m_points(points),
        m_neighbours(points.size()),
        m_distance(points.size(), kInfinity),
        m_target(points.size(), false) {
    for (const auto& t : triangles) {
      for (int k = 0; k < 3; ++k) {
        m_neighbours[t[k]].push_back(t[(k + 1) % 3]);
        m_neighbours[t[(k + 1) % 3]].push_back(t[k]);
      }
    }
    for (auto& list : m_neighbours) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
  }

  /// Length of the shortest edge path from `source` to any of `targets`, +inf if longer than `cutoff`.
  double nearest(int source, const std::vector<int>& targets, double cutoff) {
    for (const int t : targets) m_target[t] = true;
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    double found = kInfinity;
    m_distance[source] = 0;
    m_touched.push_back(source);
    queue.emplace(0.0, source);
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > m_distance[v]) continue;
      if (d > cutoff) break;
      if (m_target[v]) {
        found = d;
        break;
      }
      for (const int w : m_neighbours[v]) {
        const double candidate = d + (m_points[w] - m_points[v]).norm();
        if (candidate < m_distance[w]) {
          if (m_distance[w] == kInfinity) m_touched.push_back(w);
          m_distance[w] = candidate;
          queue.emplace(candidate, w);
        }
      }
    }
    for (const int v : m_touched) m_distance[v] = kInfinity;
    m_touched.clear();
    for (const int t : targets) m_target[t] = false;
    return found;
  }

 private:
  const std::vector<Vec3>& m_points;
  std::vector<std::vector<int>> m_neighbours;
  std::vector<double> m_distance;
  std::vector<bool> m_target;
  std::vector<int> m_touched;
};

/// Share of `errors` (normalised by `from`) within each threshold once renormalised by `to`.
RateCurve rateCurve(const std::vector<double>& sortedErrors, double from, double to,
                    const std::vector<double>& thresholds, const EvaluationOptions& options) {
  RateCurve curve;
  curve.normaliser = to;
  const double scale = from / to;
  const auto within = [&](double epsilon) {
    // sortedErrors ascending: the count of errors · scale ≤ ε (+ tolerance).
    const auto end = std::upper_bound(sortedErrors.begin(), sortedErrors.end(), epsilon + kTolerance,
                                      [&](double bound, double error) { return bound < error * scale; });
    return static_cast<double>(end - sortedErrors.begin()) / static_cast<double>(sortedErrors.size());
  };
  curve.rate.reserve(thresholds.size());
  for (const double epsilon : thresholds) curve.rate.push_back(within(epsilon));
  curve.atReport = within(options.reportThreshold);
  curve.atSecond = within(options.secondThreshold);
  return curve;
}

}  // namespace

CorrespondenceEvaluation evaluateCorrespondence(const std::vector<Vec3>& points, const EvaluatedDetection& detection,
                                                const std::vector<std::vector<int>>& truePartners,
                                                const std::vector<std::array<int, 3>>& triangles,
                                                const EvaluationOptions& options) {
  validate(points, detection, truePartners, triangles, options);
  CorrespondenceEvaluation result;
  const std::size_t m = detection.samples.size();
  result.sampleCount = m;
  const double diagonal = boundingBox(points).diagonal();
  if (!(diagonal > 0)) fail("all points are identical");
  result.hasArea = !triangles.empty();
  const double sqrtArea = result.hasArea ? std::sqrt(totalArea(points, triangles)) : 0;
  if (result.hasArea && !(sqrtArea > 0)) fail("the mesh has zero area");

  const auto steps = static_cast<std::size_t>(std::floor(options.maxThreshold / options.thresholdStep + kTolerance));
  for (std::size_t k = 0; k <= steps; ++k) result.thresholds.push_back(static_cast<double>(k) * options.thresholdStep);

  // Errors, normalised by the diagonal.
  std::unique_ptr<EdgeDijkstra> dijkstra;
  double cutoff = 0;
  if (options.distance == EvaluationDistance::MeshGeodesic) {
    dijkstra = std::make_unique<EdgeDijkstra>(points, triangles);
    cutoff = (options.maxThreshold + kTolerance) * std::max(diagonal, sqrtArea);
  }
  result.sampleError.assign(m, -1.0);
  std::vector<double> errors;
  for (std::size_t s = 0; s < m; ++s) {
    const std::vector<int>& truth = truePartners[detection.samples[s]];
    if (truth.empty()) continue;
    ++result.evaluatedCount;
    const int detected = detection.detectedPartner[s];
    double error = kInfinity;
    if (detected >= 0) {
      ++result.mappedCount;
      if (dijkstra) {
        error = dijkstra->nearest(detected, truth, cutoff) / diagonal;
      } else {
        for (const int t : truth) error = std::min(error, (points[detected] - points[t]).norm() / diagonal);
      }
    }
    result.sampleError[s] = error;
    errors.push_back(error);
  }
  if (result.evaluatedCount == 0) fail("no sample of the detection has a true partner (do the files match?)");
  std::sort(errors.begin(), errors.end());
  result.coverage = static_cast<double>(result.mappedCount) / static_cast<double>(result.evaluatedCount);
  result.diagonal = rateCurve(errors, diagonal, diagonal, result.thresholds, options);
  if (result.hasArea) result.sqrtArea = rateCurve(errors, diagonal, sqrtArea, result.thresholds, options);

  result.hasRegions = !detection.sampleOrbit.empty();
  if (!result.hasRegions || m == 0) return result;
  // Orbit and region of every point: a sample's own, else that of its nearest sample.
  std::vector<Vec3> positions;
  positions.reserve(m);
  for (const int p : detection.samples) positions.push_back(points[p]);
  const PointIndex index(positions);
  std::vector<int> sampleOfPoint(points.size(), -1);
  for (std::size_t s = 0; s < m; ++s) sampleOfPoint[detection.samples[s]] = static_cast<int>(s);
  const auto owner = [&](int point) {
    const int sample = sampleOfPoint[point];
    return static_cast<std::size_t>(sample >= 0 ? sample : index.nearest(points[point]));
  };
  double orbitSum = 0;
  double regionSum = 0;
  for (std::size_t s = 0; s < m; ++s) {
    const std::vector<int>& truth = truePartners[detection.samples[s]];
    if (truth.empty()) continue;
    const int orbit = detection.sampleOrbit[s];
    const int region = detection.sampleRegion[s];
    if (orbit < 0) ++result.unassignedCount;
    const int expectedRegion = region < 0 ? -1 : detection.regionCounterpart[region];
    std::size_t sameOrbit = 0;
    std::size_t sameRegion = 0;
    for (const int t : truth) {
      const std::size_t other = owner(t);
      if (orbit >= 0 && detection.sampleOrbit[other] == orbit) ++sameOrbit;
      if (expectedRegion >= 0 && detection.sampleRegion[other] == expectedRegion) ++sameRegion;
    }
    orbitSum += static_cast<double>(sameOrbit) / static_cast<double>(truth.size());
    regionSum += static_cast<double>(sameRegion) / static_cast<double>(truth.size());
  }
  result.orbitConsistency = orbitSum / static_cast<double>(result.evaluatedCount);
  result.regionConsistency = regionSum / static_cast<double>(result.evaluatedCount);
  return result;
}

double adjustedRandIndex(const std::vector<int>& detected, const std::vector<int>& truth) {
  if (detected.size() != truth.size()) {
    fail("the labellings have " + std::to_string(detected.size()) + " and " + std::to_string(truth.size()) +
         " entries");
  }
  // Contingency table over the items with a true label (Hubert & Arabie 1985).
  std::map<std::pair<int, int>, double> cells;
  std::map<int, double> rows;
  std::map<int, double> columns;
  double n = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] < 0) continue;
    cells[{detected[i], truth[i]}] += 1;
    rows[detected[i]] += 1;
    columns[truth[i]] += 1;
    n += 1;
  }
  const auto pairs = [](double count) { return count * (count - 1) / 2; };
  double index = 0;
  for (const auto& [cell, count] : cells) index += pairs(count);
  double rowPairs = 0;
  for (const auto& [label, count] : rows) rowPairs += pairs(count);
  double columnPairs = 0;
  for (const auto& [label, count] : columns) columnPairs += pairs(count);
  const double all = pairs(n);
  if (all <= 0) return 1;
  const double expected = rowPairs * columnPairs / all;
  const double maximum = 0.5 * (rowPairs + columnPairs);
  if (maximum == expected) return 1;  // both put every item in one label, or each in its own
  return (index - expected) / (maximum - expected);
}

PartEvaluation evaluateParts(const EvaluatedDetection& detection, const std::vector<int>& pointPart,
                             const std::vector<std::vector<int>>& truePartners) {
  if (pointPart.size() != truePartners.size()) {
    fail("the part labels have " + std::to_string(pointPart.size()) + " entries for " +
         std::to_string(truePartners.size()) + " points");
  }
  PartEvaluation result;
  const int parts = pointPart.empty() ? 0 : *std::max_element(pointPart.begin(), pointPart.end()) + 1;
  // Orbits: part a joins part b when a fifth of a's points with a true partner have one in b.
  std::vector<std::map<int, double>> into(static_cast<std::size_t>(std::max(parts, 0)));
  std::vector<double> mapped(into.size(), 0);
  for (std::size_t p = 0; p < pointPart.size(); ++p) {
    const int a = pointPart[p];
    if (a < 0 || truePartners[p].empty()) continue;
    const double weight = 1.0 / static_cast<double>(truePartners[p].size());
    for (int q : truePartners[p]) {
      if (q < 0 || static_cast<std::size_t>(q) >= pointPart.size()) fail("a true partner is out of range");
      if (pointPart[q] >= 0) into[a][pointPart[q]] += weight;
    }
    mapped[a] += 1;
  }
  std::vector<int> parent(into.size());
  for (std::size_t a = 0; a < parent.size(); ++a) parent[a] = static_cast<int>(a);
  for (std::size_t a = 0; a < into.size(); ++a) {
    for (const auto& [b, count] : into[a]) {
      if (count >= 0.2 * mapped[a]) unite(parent, static_cast<int>(a), b);
    }
  }
  result.partOrbit.resize(into.size());
  for (std::size_t a = 0; a < into.size(); ++a) result.partOrbit[a] = findRoot(parent, static_cast<int>(a));

  std::vector<int> truePart;
  std::vector<int> trueOrbit;
  std::vector<int> orbit;
  std::vector<int> region;
  result.hasRegions = !detection.sampleOrbit.empty() && !detection.sampleRegion.empty();
  if (result.hasRegions && (detection.sampleOrbit.size() != detection.samples.size() ||
                            detection.sampleRegion.size() != detection.samples.size())) {
    fail("the detection's orbits or regions do not cover its " + std::to_string(detection.samples.size()) + " samples");
  }
  for (std::size_t s = 0; s < detection.samples.size(); ++s) {
    const int point = detection.samples[s];
    if (point < 0 || static_cast<std::size_t>(point) >= pointPart.size()) fail("a sample is out of range");
    const int part = pointPart[point];
    if (part < 0) continue;
    truePart.push_back(part);
    trueOrbit.push_back(result.partOrbit[part]);
    if (result.hasRegions) {
      orbit.push_back(detection.sampleOrbit[s]);
      region.push_back(detection.sampleRegion[s]);
    }
  }
  result.labelledSamples = truePart.size();
  if (truePart.empty()) fail("no sample lies on a labelled part");
  const auto distinctCount = [](std::vector<int> labels) {
    std::sort(labels.begin(), labels.end());
    return static_cast<std::size_t>(std::unique(labels.begin(), labels.end()) - labels.begin());
  };
  result.partCount = distinctCount(truePart);
  result.orbitCount = distinctCount(trueOrbit);
  if (result.hasRegions) {
    result.clusterAri = adjustedRandIndex(orbit, trueOrbit);
    result.regionAri = adjustedRandIndex(region, truePart);
  }
  return result;
}

}  // namespace symskel::core
