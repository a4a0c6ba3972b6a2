// SceneView: the legend and the actions that change what is shown.
#include "scene_view.h"

#include "colour_maps.h"
#include "scene_view_support.h"

#include <QLocale>

#include <algorithm>
#include <map>

namespace symskel::gui {

using namespace scene_support;  // NOLINT(google-build-using-namespace): this view's own helpers

void SceneView::updateLegend() {
  const core::DetectionResult& result = m_doc->result();
  const QLocale locale;
  LegendContent content;
  const bool hasCloud = m_inputs != nullptr && !m_inputs->cloud.empty();
  const bool available = isColourModeAvailable(m_colourMode);
  // The categorical list takes at most about half the view's height.
  const int kMaxEntries = std::clamp((height() * 2 / 5 - 120) / (m_legend->isCompact() ? 14 : 18), 3, 12);

  if (hasCloud && m_layerVisible[0]) {
    content.title = colourModeName();
    if (!available && m_showingStale) {
      // The previous result's colours stay (dimmed) while the new one is computed, with their legend.
      content = m_staleLegend;  // only the colour section was saved
      content.notes << tr("updating… (showing the previous result, dimmed)");
    } else if (!available) {
      if (m_colourMode == ColourMode::InputColour) {
        content.notes << tr("The cloud has no colours: plain");
      } else if (m_colourMode == ColourMode::Synthesized) {
        content.notes << tr("No point was synthesized (Completion panel): plain");
      } else {
        content.notes << tr("%1 not computed yet: plain").arg(colourModeName());
      }
    } else if (m_colourMode == ColourMode::Region) {
      const auto& regions = result.regions->regions;
      content.title = tr("Symmetry regions (%n), samples", "", static_cast<int>(regions.size()));
      for (const auto& region : regions) {
        if (static_cast<int>(content.entries.size()) == kMaxEntries) break;
        // "0 ↔ 1": region 0 mirrors region 1; "2 self": a self-symmetric region.
        const QString name = region.kind == core::RegionKind::Self ? tr("%1 self").arg(region.id)
                                                                   : tr("%1 ↔ %2").arg(region.id).arg(region.partner);
        content.entries.push_back({regionColour(regions, region.id),
                                   tr("%1 · %2").arg(name, locale.toString(static_cast<int>(region.samples.size()))),
                                   LegendEntry::Shape::Square});
      }
      content.moreEntries = std::max(0, static_cast<int>(regions.size()) - kMaxEntries);
      if (std::count(result.regions->regionOfSample.begin(), result.regions->regionOfSample.end(), -1) > 0)
        content.entries.push_back({labelColour(-1), tr("in no region")});
    } else if (m_colourMode == ColourMode::Cluster) {
      const auto& labels = clusterLabels(result);
      std::map<int, int> sizes;
      for (const int label : labels) ++sizes[label];
      content.title = result.regions && result.spectral && result.regions->clusterCount != result.spectral->clusterCount
                          ? tr("Orbits (%1, from %2 spectral clusters), samples")
                                .arg(result.regions->clusterCount)
                                .arg(result.spectral->clusterCount)
                          : tr("Clusters (K = %1), samples").arg(result.spectral->clusterCount);
      for (const auto& [label, size] : sizes) {
        if (static_cast<int>(content.entries.size()) == kMaxEntries) break;
        content.entries.push_back({labelColour(label), label < 0
                                                           ? tr("none · %1").arg(locale.toString(size))
                                                           : tr("%1 · %2").arg(label).arg(locale.toString(size))});
      }
      content.moreEntries = std::max(0, static_cast<int>(sizes.size()) - kMaxEntries);
    } else if (m_colourMode == ColourMode::Sdf) {
      const auto& sdf = result.surface->features.sdf;
      const auto [low, high] = std::minmax_element(sdf.begin(), sdf.end());
      content.title = tr("SDF of the skeleton node");
      content.colourBar = true;
      content.barMin = locale.toString(*low, 'g', 3);
      content.barMax = locale.toString(*high, 'g', 3);
    } else if (m_colourMode == ColourMode::PartnerDistance) {
      const auto& partner = result.pointMap->partnerPoint;
      const double diagonal = std::max(m_cloudDiagonal, 1e-12);
      double maxDistance = 0;
      for (std::size_t s = 0; s < partner.size(); ++s)
        if (partner[s] >= 0)
          maxDistance = std::max(
              maxDistance,
              (m_sampling->positions[s] - m_inputs->cloud.points[static_cast<std::size_t>(partner[s])]).norm() /
                  diagonal);
      content.title = tr("Distance to the partner (÷ diagonal)");
      content.colourBar = true;
      content.barMap = SequentialMap::Inferno;
      content.barMin = locale.toString(0.0, 'f', 2);
      content.barMax = locale.toString(maxDistance, 'f', 3);
      content.entries.push_back({labelColour(-1), tr("no partner")});
    } else if (m_colourMode == ColourMode::Error) {
      const auto evaluation = m_doc->evaluation();
      const core::CorrespondenceEvaluation& e = evaluation->figures;
      content.title = evaluation->distance == core::EvaluationDistance::MeshGeodesic
                          ? tr("Error along the mesh ÷ diagonal")
                          : tr("Error ÷ diagonal");
      content.colourBar = true;
      content.barMap = SequentialMap::Inferno;
      content.barMin = locale.toString(0.0, 'f', 2);
      content.barMax = tr("≥ %1").arg(locale.toString(m_doc->errorColourLimit(), 'f', 3));
      const std::size_t unmapped = e.evaluatedCount - e.mappedCount;
      content.entries.push_back(
          {qColour(kUnmappedColour),
           tr("no detected partner · %1").arg(locale.toString(static_cast<qulonglong>(unmapped)))});
      content.entries.push_back(
          {labelColour(-1), tr("not evaluated (no true partner) · %1")
                                .arg(locale.toString(static_cast<qulonglong>(e.sampleCount - e.evaluatedCount)))});
      content.notes << tr("rate at 5%: %1 of %2 samples")
                           .arg(locale.toString(100.0 * e.diagonal.atReport, 'f', 1) + QStringLiteral(" %"),
                                locale.toString(static_cast<qulonglong>(e.evaluatedCount)));
    } else if (m_colourMode == ColourMode::Synthesized) {
      const std::size_t added = m_doc->inputs().synthesizedCount();
      content.title = tr("Synthesized points");
      content.entries.push_back({qColour(kSynthesizedColour),
                                 tr("made by completion · %1").arg(locale.toString(static_cast<qulonglong>(added)))});
      content.entries.push_back(
          {qColour(kPlainColour),
           tr("scanned · %1").arg(locale.toString(static_cast<qulonglong>(m_inputs->cloud.size() - added)))});
    } else if (m_colourMode == ColourMode::Plain) {
      content.title.clear();
    }
    if (available && isResultColouring(m_colourMode)) {  // the colour section so far, for the dimmed view
      m_staleLegendMode = m_colourMode;
      m_staleLegend = content;
    }
  }

  if (m_skeleton != nullptr && m_layerVisible[1]) {
    content.symbols.push_back({qColour(kJunctionColour),
                               tr("junction (%n)", "", static_cast<int>(m_topology->junctions.size())),
                               LegendEntry::Shape::Disc});
    content.symbols.push_back({qColour(kTerminalColour),
                               tr("terminal (%n)", "", static_cast<int>(m_topology->terminals.size())),
                               LegendEntry::Shape::Square});
    content.symbols.push_back({labelColour(0),
                               tr("skeleton: %n branches", "", static_cast<int>(m_topology->branches.size())),
                               LegendEntry::Shape::Line});
  }
  if (m_layerVisible[2] && m_doc->shownPairs() != PairLayer::None && m_skeletonSource == result.skeleton &&
      result.skeleton) {
    const std::array<QString, 7> layerNames{tr("none"),          tr("after Similarity"), tr("after Branch"),
                                            tr("after Profile"), tr("electors"),         tr("electors' pairs"),
                                            tr("symmetric")};
    const QString name = layerNames[static_cast<std::size_t>(m_doc->shownPairs())];
    const QString count = m_pairLinesDrawn < m_pairLinesTotal
                              ? tr("showing %1 of %2")
                                    .arg(locale.toString(static_cast<qulonglong>(m_pairLinesDrawn)),
                                         locale.toString(static_cast<qulonglong>(m_pairLinesTotal)))
                              : locale.toString(static_cast<qulonglong>(m_pairLinesTotal));
    content.symbols.push_back(
        {qColour(kPairColour), tr("node pairs, %1: %2").arg(name, count), LegendEntry::Shape::Line});
  }
  if (m_layerVisible[3] && m_mapLinesTotal > 0) {
    content.symbols.push_back({qColour(kMapColour),
                               tr("point map: %1 of %2 samples")
                                   .arg(locale.toString(static_cast<qulonglong>(m_mapLinesDrawn)),
                                        locale.toString(static_cast<qulonglong>(m_mapLinesTotal))),
                               LegendEntry::Shape::Line});
  }
  if (completionBackdrop() && !content.title.isEmpty()) {
    // The colour section describes a colouring that is not on show: the cloud is grey under the completion.
    content.title = tr("Completion: the cloud in grey");
    content.entries.clear();
    content.moreEntries = 0;
    content.colourBar = false;
  }
  if (!m_completion.paintedPoints.empty())
    content.symbols.push_back({qColour(kPaintedColour),
                               tr("painted hole region: %1 points")
                                   .arg(locale.toString(static_cast<qulonglong>(m_completion.paintedPoints.size()))),
                               LegendEntry::Shape::Disc});
  if (!m_completion.preview.empty())
    content.symbols.push_back({qColour(kPreviewColour),
                               tr("completion preview: %1 new points")
                                   .arg(locale.toString(static_cast<qulonglong>(m_completion.preview.size()))),
                               LegendEntry::Shape::Disc});
  if (!m_completion.sources.empty())
    content.symbols.push_back(
        {qColour(kSourceColour),
         tr("completion: %n node pair(s) used, source → target", "", static_cast<int>(m_completion.sources.size())),
         LegendEntry::Shape::Line});
  if (result.confidence && resultFitsCloud()) {
    const core::MapConfidence& confidence = *result.confidence;
    content.notes << tr("map confidence: estimated rate %1 (neighbour distortion %2)")
                         .arg(locale.toString(confidence.score, 'f', 2),
                              locale.toString(confidence.distortion, 'f', 2));
    if (confidence.poor) {
      content.warnings << tr("Unreliable map: estimated rate %1 < %2.")
                              .arg(locale.toString(confidence.score, 'f', 2),
                                   locale.toString(result.params.confidence.warnBelow, 'f', 2))
                       << (m_doc->inputs().skeletonPath.isEmpty() ? tr("Open a skeleton file instead;")
                                                                  : tr("Check the skeleton against the cloud;"))
                       << tr("the Clusters panel lists each region's confidence.");
    }
  }
  if (m_paintingHoles) content.notes << tr("paint: drag · Shift erases · Ctrl selects a rectangle");
  if (hasCloud && !m_doc->inputs().hasSkeleton())
    content.warnings << tr("No skeleton: ▶ Detect (F5) extracts one,")
                     << tr("or open the cloud's skeleton (File ▸ Open skeleton…).");
  if (m_skeletonMismatch)
    content.warnings << tr("The skeleton does not fit the cloud (position or scale):")
                     << tr("is it this cloud's skeleton, in the same units?");
  if (!m_refusal.isEmpty())
    content.warnings << tr("Not loaded: the skeleton opened does not fit the cloud")
                     << tr("(position or size: another shape, or other units?).");
  if (m_drag) {
    content.notes << tr("moving node %1 (Esc cancels)").arg(m_drag->node);
  } else if (m_movingJoints) {
    content.notes << tr("drag a node to move it");
  }
  if (m_doc->selectedNode() >= 0) content.notes << tr("selected node %1").arg(m_doc->selectedNode());
  if (m_doc->hasSelectedPair())
    content.notes << tr("selected pair %1 – %2").arg(m_doc->selectedPair().a).arg(m_doc->selectedPair().b);
  if (m_doc->selectedRegion() >= 0) content.notes << tr("selected region %1").arg(m_doc->selectedRegion());
  if (!m_doc->selectedSamples().empty())
    content.notes << tr("%n selected samples", "", static_cast<int>(m_doc->selectedSamples().size()));
  if (hasCloud) content.notes << tr("%1 points").arg(locale.toString(static_cast<qulonglong>(m_inputs->cloud.size())));

  m_legend->setContent(std::move(content));
  m_legend->setVisible(m_layerVisible[4] && (m_inputs != nullptr));
}

void SceneView::updateActionStates() {
  for (std::size_t i = 0; i < kColourModes.size(); ++i)
    m_colourModeActions[static_cast<qsizetype>(i)]->setEnabled(isColourModeAvailable(kColourModes[i]));
}

}  // namespace symskel::gui
