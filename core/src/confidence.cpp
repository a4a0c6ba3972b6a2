#include "symskel/core/confidence.h"

#include "symskel/core/point_index.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace symskel::core {

namespace {

/// The calibrated line: 1 at the floor, 0 a scale above it (ConfidenceOptions).
double line(double distortion, const ConfidenceOptions& options) {
  return 1.0 - (distortion - options.distortionFloor) / options.distortionScale;
}

double estimatedRate(double distortion, double mappedShare, const ConfidenceOptions& options) {
  return std::clamp(line(distortion, options), 0.0, 1.0) * mappedShare;
}

}  // namespace

MapConfidence mapConfidence(const std::vector<Vec3>& points, const std::vector<int>& samples,
                            const std::vector<int>& partnerPoint, const ConfidenceOptions& options) {
  MapConfidence result;  // score 0 until measured
  result.linearScore = -std::numeric_limits<double>::infinity();
  result.poor = options.warnBelow > 0;
  const auto count = static_cast<int>(samples.size());
  result.sampleDistortion.assign(samples.size(), -1.0);
  if (count < 2 || partnerPoint.size() != samples.size()) return result;
  std::vector<Vec3> positions(samples.size());
  for (int s = 0; s < count; ++s) positions[s] = points[samples[s]];
  const PointIndex index(positions);
  const int k = std::max(1, std::min(options.neighbours, count - 1));

  // The neighbour lists and the spacing first: the distortion is in units of the mean neighbour distance.
  std::vector<std::vector<int>> neighbours(samples.size());
  double spacingSum = 0;
  std::size_t spacingCount = 0;
  for (int s = 0; s < count; ++s) {
    std::vector<double> d2;
    std::vector<int> found = index.nearestK(positions[s], k + 1, &d2);
    for (std::size_t j = 0; j < found.size(); ++j) {
      if (found[j] == s) continue;
      neighbours[s].push_back(found[j]);
      spacingSum += std::sqrt(d2[j]);
      ++spacingCount;
    }
  }
  const double spacing = spacingCount == 0 ? 0.0 : spacingSum / static_cast<double>(spacingCount);
  if (!(spacing > 0)) return result;

  double distortionSum = 0;
  double involutionSum = 0;
  std::size_t mapped = 0;
  std::size_t measured = 0;
  for (int a = 0; a < count; ++a) {
    const int ta = partnerPoint[a];
    if (ta < 0) continue;
    ++mapped;
    double own = 0;
    int used = 0;
    for (const int b : neighbours[a]) {
      const int tb = partnerPoint[b];
      if (tb < 0) continue;
      own += std::abs((positions[a] - positions[b]).norm() - (points[ta] - points[tb]).norm());
      ++used;
    }
    if (used > 0) {
      result.sampleDistortion[a] = own / used / spacing;
      distortionSum += result.sampleDistortion[a];
      ++measured;
    }
    const int back = partnerPoint[index.nearest(points[ta])];
    involutionSum += back < 0 ? 2.0 * k : (points[back] - positions[a]).norm() / spacing;
  }
  result.mappedShare = static_cast<double>(mapped) / count;
  if (measured == 0) return result;
  result.distortion = distortionSum / static_cast<double>(measured);
  result.involution = involutionSum / static_cast<double>(mapped);
  result.score = estimatedRate(result.distortion, result.mappedShare, options);
  result.linearScore = line(result.distortion, options) * result.mappedShare;
  result.poor = result.score < options.warnBelow;
  return result;
}

double groupScore(const MapConfidence& confidence, const std::vector<int>& members, const ConfidenceOptions& options) {
  double sum = 0;
  std::size_t measured = 0;
  for (const int s : members) {
    const double d = confidence.sampleDistortion[s];
    if (d < 0) continue;
    sum += d;
    ++measured;
  }
  if (measured == 0) return 0.0;
  return estimatedRate(sum / static_cast<double>(measured), static_cast<double>(measured) / members.size(), options);
}

std::string confidenceWarning(const MapConfidence& confidence, bool extracted, bool suggestFaces) {
  if (!confidence.poor) return {};
  char figures[160];
  std::snprintf(figures, sizeof figures,
                "the symmetric map looks unreliable: estimated rate %.2f (neighbour distortion %.2f, %.0f%% of the "
                "samples mapped)",
                confidence.score, confidence.distortion, 100.0 * confidence.mappedShare);
  std::string text = figures;
  text += extracted ? std::string(
                          "; the extracted skeleton is the likely cause (touching parts, a lost limb): give "
                          "a skeleton file") +
                          (suggestFaces ? ", or the mesh with its faces," : "") +
                          " and check the regions with the lowest confidence"
                    : "; check the skeleton against the cloud (a missing or bridged limb) and the regions with the "
                      "lowest confidence";
  return text;
}

}  // namespace symskel::core
