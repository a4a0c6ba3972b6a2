// SceneView: the cloud's geometry and its colourings (the colour modes, the nearest-sample map).
#include "scene_view.h"

#include "colour_maps.h"
#include "scene_view_support.h"
#include "vtk_adapter.h"

#include "symskel/core/point_index.h"

#include <vtkPolyData.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace symskel::gui {

using namespace scene_support;  // NOLINT(google-build-using-namespace): this view's own helpers

void SceneView::rebuildCloudGeometry() {
  m_interactionSubset.clear();
  m_cloudSubset = nullptr;
  m_thinned = false;  // the mapper takes the new whole cloud below
  if (m_inputs == nullptr || m_inputs->cloud.empty()) {
    m_cloudFull = vtkSmartPointer<vtkPolyData>::New();
    m_cloudMapper->SetInputData(m_cloudFull);
    return;
  }
  const auto& points = m_inputs->cloud.points;
  m_cloudFull = cloudPolyData(points);
  if (points.size() > kInteractionPoints) {
    // A fixed random subset (seeded: the same points every time) keeps rotation fluid on big clouds.
    std::vector<int> all(points.size());
    std::iota(all.begin(), all.end(), 0);
    std::mt19937 random(1);
    for (std::size_t i = 0; i < kInteractionPoints; ++i) {
      std::uniform_int_distribution<std::size_t> pickOne(i, all.size() - 1);
      std::swap(all[i], all[pickOne(random)]);
    }
    // Kept in the random order: any first part of it is itself a random subset (the point budget).
    m_interactionSubset.assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(kInteractionPoints));
    m_cloudSubset = cloudPolyData(points, &m_interactionSubset);
    drawFirstPoints(m_cloudSubset, m_interactionBudget);
  }
  m_cloudMapper->SetInputData(m_cloudFull);
}

void SceneView::updatePointToSample() {
  const core::DetectionResult& result = m_doc->result();
  if (!resultFitsCloud()) {
    m_pointToSample.clear();
    m_sampling.reset();
    return;
  }
  if (result.sampling == m_sampling && m_pointToSample.size() == m_inputs->cloud.size()) return;
  m_sampling = result.sampling;
  // Each point takes its nearest FPS sample's labels (as the labelled PLY: core::nearestSites).
  m_pointToSample = core::nearestSites(m_inputs->cloud.points, m_sampling->positions);
}

bool SceneView::isColourModeAvailable(ColourMode mode) const {
  const core::DetectionResult& result = m_doc->result();
  const bool fits = !m_pointToSample.empty();
  switch (mode) {
    case ColourMode::Plain:
      return true;
    case ColourMode::InputColour:
      return m_inputs != nullptr && m_inputs->cloud.hasColors();
    case ColourMode::Region:
      return fits && result.regions && result.regions->regionOfSample.size() == m_sampling->samples.size();
    case ColourMode::Cluster:
      return fits && clusterLabels(result).size() == m_sampling->samples.size();
    case ColourMode::Sdf:
      return fits && result.skeleton &&
             result.surface->features.sdf.size() == result.skeleton->refined.skeleton.nodes.size();
    case ColourMode::PartnerDistance:
      return fits && result.pointMap && result.pointMap->partnerPoint.size() == m_sampling->samples.size();
    case ColourMode::Synthesized: {
      const Inputs& in = m_doc->inputs();
      return m_inputs != nullptr && in.data == m_inputs && in.synthesized.size() == m_inputs->cloud.size() &&
             in.synthesizedCount() > 0;
    }
    case ColourMode::Error: {
      // The scoring of these very samples: a partial result of a new run keeps the previous scoring meanwhile.
      const auto evaluation = m_doc->evaluation();
      return fits && evaluation && evaluation->sampling == m_sampling &&
             evaluation->figures.sampleError.size() == m_sampling->samples.size();
    }
  }
  return false;
}

void SceneView::recolourCloud() {
  m_colouredRegion = m_doc->selectedRegion();
  if (m_inputs == nullptr || m_inputs->cloud.empty()) return;
  const core::DetectionResult& result = m_doc->result();
  const auto& cloud = m_inputs->cloud;
  const std::size_t count = cloud.size();
  std::vector<Rgb> colours(count, kPlainColour);
  const bool available = isColourModeAvailable(m_colourMode);
  const bool resultColouring = isResultColouring(m_colourMode);
  // While a new result of the same cloud is computed, its colouring is not there yet: the previous one stays,
  // dimmed (the legend says "updating"), instead of a plain grey frame on every step of a slider drag.
  m_showingStale = !available && resultColouring && m_doc->isBusy() && m_staleMode == m_colourMode &&
                   m_staleLegendMode == m_colourMode && m_staleColours.size() == count;
  if (m_showingStale) {
    for (std::size_t i = 0; i < count; ++i)
      for (int c = 0; c < 3; ++c)
        colours[i][c] = static_cast<std::uint8_t>((m_staleColours[i][c] * 4 + kDimTarget[c]) / 5);
    setCloudColours(m_cloudFull, colours);
    if (m_cloudSubset) setCloudColours(m_cloudSubset, colours, &m_interactionSubset);
    return;
  }
  const ColourMode mode = available ? m_colourMode : ColourMode::Plain;

  // Per-sample colours, spread to the points through their nearest sample.
  std::vector<Rgb> sampleColours;
  switch (mode) {
    case ColourMode::Plain:
      break;
    case ColourMode::InputColour:
      std::copy(cloud.colors.begin(), cloud.colors.end(), colours.begin());
      break;
    case ColourMode::Synthesized: {
      const auto& synthesized = m_doc->inputs().synthesized;
      for (std::size_t i = 0; i < count; ++i)
        if (synthesized[i] != 0) colours[i] = kSynthesizedColour;
      break;
    }
    case ColourMode::Region:
      for (const int region : result.regions->regionOfSample)
        sampleColours.push_back(rgbOf(regionColour(result.regions->regions, region)));
      break;
    case ColourMode::Cluster:
      for (const int label : clusterLabels(result)) sampleColours.push_back(rgbOf(labelColour(label)));
      break;
    case ColourMode::Sdf: {
      const auto& sdf = result.surface->features.sdf;
      const auto [low, high] = std::minmax_element(sdf.begin(), sdf.end());
      const double range = *high - *low;
      std::vector<Rgb> nodeColours;
      for (const double value : sdf)
        nodeColours.push_back(rgbOf(sequentialColour(range > 0 ? (value - *low) / range : 0.5)));
      const auto& pointToNode = result.surface->pointToNode;
      for (std::size_t i = 0; i < count; ++i) {
        const int node = pointToNode[i];
        if (node >= 0 && static_cast<std::size_t>(node) < nodeColours.size())
          colours[i] = nodeColours[static_cast<std::size_t>(node)];
      }
      break;
    }
    case ColourMode::PartnerDistance: {
      const auto& partner = result.pointMap->partnerPoint;
      const double diagonal = std::max(m_cloudDiagonal, 1e-12);
      std::vector<double> distance(partner.size(), -1);
      double maxDistance = 0;
      for (std::size_t s = 0; s < partner.size(); ++s) {
        if (partner[s] < 0 || static_cast<std::size_t>(partner[s]) >= count) continue;
        distance[s] = (m_sampling->positions[s] - cloud.points[static_cast<std::size_t>(partner[s])]).norm() / diagonal;
        maxDistance = std::max(maxDistance, distance[s]);
      }
      for (const double d : distance)
        sampleColours.push_back(
            d < 0 ? rgbOf(labelColour(-1))
                  : rgbOf(sequentialColour(maxDistance > 0 ? d / maxDistance : 0.0, SequentialMap::Inferno)));
      break;
    }
    case ColourMode::Error: {
      const auto evaluation = m_doc->evaluation();
      const double limit = m_doc->errorColourLimit();
      const auto& error = evaluation->figures.sampleError;
      for (std::size_t s = 0; s < error.size(); ++s) {
        if (error[s] < 0) {
          sampleColours.push_back(rgbOf(labelColour(-1)));  // no true partner: not evaluated
        } else if (evaluation->detectedPartner[s] < 0) {
          sampleColours.push_back(kUnmappedColour);
        } else {  // +inf (no geodesic path within reach) saturates like any error beyond the limit
          sampleColours.push_back(rgbOf(sequentialColour(std::min(error[s] / limit, 1.0), SequentialMap::Inferno)));
        }
      }
      break;
    }
  }
  if (!sampleColours.empty())
    for (std::size_t i = 0; i < count; ++i) colours[i] = sampleColours[static_cast<std::size_t>(m_pointToSample[i])];
  if (available && resultColouring) {
    m_staleColours = colours;
    m_staleMode = mode;
  } else if (!available) {
    m_staleColours.clear();
  }

  // A selected region stands out with its mirror partner: every other point fades towards the background.
  if (m_colouredRegion >= 0 && result.regions && !m_pointToSample.empty() &&
      static_cast<std::size_t>(m_colouredRegion) < result.regions->regions.size() &&
      result.regions->regionOfSample.size() == m_sampling->samples.size()) {
    const auto& regionOfSample = result.regions->regionOfSample;
    const auto& regions = result.regions->regions;
    const int partner = static_cast<std::size_t>(m_colouredRegion) < regions.size()
                            ? regions[static_cast<std::size_t>(m_colouredRegion)].partner
                            : -1;
    for (std::size_t i = 0; i < count; ++i) {
      const int region = regionOfSample[static_cast<std::size_t>(m_pointToSample[i])];
      if (region == m_colouredRegion || (partner >= 0 && region == partner)) continue;
      for (int c = 0; c < 3; ++c)
        colours[i][c] = static_cast<std::uint8_t>((colours[i][c] * 3 + kDimTarget[c] * 7) / 10);
    }
  }
  if (completionBackdrop()) {
    // Painting a hole or previewing its fill: the cloud in greys (its shading kept), so that the hole and the new
    // points are the only colours.
    for (auto& colour : colours) {
      const int grey = (colour[0] * 30 + colour[1] * 59 + colour[2] * 11) / 100;
      const auto toned = static_cast<std::uint8_t>(70 + grey * 110 / 255);
      colour = {toned, toned, toned};
    }
  }
  setCloudColours(m_cloudFull, colours);
  if (m_cloudSubset) setCloudColours(m_cloudSubset, colours, &m_interactionSubset);
}

}  // namespace symskel::gui
