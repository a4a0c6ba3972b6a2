// SceneView's shared helpers and palette (scene_view.cpp and the scene_*.cpp parts), internal to the 3D view.
#pragma once

#include "scene_view.h"
#include "vtk_adapter.h"

#include "symskel/core/pipeline.h"

#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <QColor>
#include <QJsonArray>
#include <QJsonValue>
#include <QSize>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

namespace symskel::gui::scene_support {

/// The colourings that come from a detection result (and are missing while a new one is computed).
inline bool isResultColouring(ColourMode mode) {
  return mode == ColourMode::Region || mode == ColourMode::Cluster || mode == ColourMode::Sdf ||
         mode == ColourMode::PartnerDistance || mode == ColourMode::Error;
}

/// Each sample's orbit: the regions' merged clusters where the result has regions, else the spectral labels (empty
/// without either).
inline const std::vector<int>& clusterLabels(const core::DetectionResult& result) {
  static const std::vector<int> kNone;
  if (result.regions) return result.regions->clusterOfSample;
  return result.spectral ? result.spectral->labels : kNone;
}

inline constexpr Rgb kPlainColour{214, 212, 204};
inline constexpr Rgb kPairColour{245, 245, 245};
inline constexpr Rgb kMapColour{110, 220, 255};
inline constexpr Rgb kHighlightColour{255, 40, 150};
inline constexpr Rgb kDimTarget{64, 70, 82};
inline constexpr Rgb kUnmappedColour{40, 190,
                                     255};  ///< Error colouring: an evaluated sample without a detected partner
inline constexpr Rgb kSynthesizedColour{255, 150, 30};  ///< points added by completion (Synthesized colouring)
// Completion draws over a grey cloud (recolourCloud): no colour of the region palette can be taken for a hole.
inline constexpr Rgb kPaintedColour{200, 70, 255};         ///< the painted hole regions (violet)
inline constexpr Rgb kPreviewColour = kSynthesizedColour;  ///< the preview: what Accept adds, in its colour
inline constexpr Rgb kSourceColour{255, 90, 255};          ///< n_s of the completion's node pairs (and the lines)
inline constexpr Rgb kTargetColour{255, 220, 60};          ///< n_t

inline constexpr std::array<ColourMode, 8> kColourModes{
    ColourMode::Plain, ColourMode::InputColour,     ColourMode::Region, ColourMode::Cluster,
    ColourMode::Sdf,   ColourMode::PartnerDistance, ColourMode::Error,  ColourMode::Synthesized};
inline constexpr std::array<const char*, 8> kColourModeKeys{
    "plain", "input", "region", "cluster", "sdf", "partner-distance", "error", "synthesized"};
inline constexpr std::array<SceneLayer, 6> kLayers{SceneLayer::Cloud,    SceneLayer::Skeleton, SceneLayer::NodePairs,
                                                   SceneLayer::PointMap, SceneLayer::Legend,   SceneLayer::Axes};
inline constexpr std::array<const char*, 6> kLayerKeys{"cloud", "skeleton", "nodePairs", "pointMap", "legend", "axes"};

inline Rgb rgbOf(const QColor& colour) {
  return {static_cast<std::uint8_t>(colour.red()), static_cast<std::uint8_t>(colour.green()),
          static_cast<std::uint8_t>(colour.blue())};
}

inline QColor qColour(Rgb rgb) { return {rgb[0], rgb[1], rgb[2]}; }

/// Mappers colour by the polydata's own RGB array (point or cell data).
inline void colourByArray(vtkMapper* mapper, bool cellData) {
  mapper->ScalarVisibilityOn();
  mapper->SetColorModeToDirectScalars();
  if (cellData)
    mapper->SetScalarModeToUseCellData();
  else
    mapper->SetScalarModeToUsePointData();
}

/// Points drawn as shaded spheres of `size` pixels, coloured by their own array (markerPolyData).
inline vtkSmartPointer<vtkActor> markerActor(vtkRenderer* renderer, double size) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  colourByArray(mapper, false);
  mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetRenderPointsAsSpheres(true);
  actor->GetProperty()->SetPointSize(static_cast<float>(size));
  actor->PickableOff();
  renderer->AddActor(actor);
  return actor;
}

inline vtkSmartPointer<vtkActor> lineActor(vtkRenderer* renderer, double width) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  colourByArray(mapper, true);
  mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->SetLighting(false);
  actor->PickableOff();
  renderer->AddActor(actor);
  return actor;
}

inline std::size_t stableHash(const std::vector<core::Vec3>& points) {
  std::size_t hash = points.size();
  const std::size_t stride = std::max<std::size_t>(1, points.size() / 997);
  for (std::size_t i = 0; i < points.size(); i += stride)
    for (int c = 0; c < 3; ++c) hash = hash * 1000003U ^ std::hash<double>{}(points[i][c]);
  return hash;
}

inline bool sameCloud(const std::shared_ptr<const core::PipelineInputs>& a,
                      const std::shared_ptr<const core::PipelineInputs>& b) {
  const bool aHas = a != nullptr && !a->cloud.empty();
  const bool bHas = b != nullptr && !b->cloud.empty();
  if (!aHas || !bHas) return aHas == bHas;
  if (&a->cloud == &b->cloud) return true;
  return a->cloud.size() == b->cloud.size() && a->cloud.hasColors() == b->cloud.hasColors() &&
         stableHash(a->cloud.points) == stableHash(b->cloud.points);
}

/// True if one cloud's points are the first points of the other: a completion accepted (or undone) on the same
/// scan, which keeps the camera where the user put it.
inline bool sameScan(const std::shared_ptr<const core::PipelineInputs>& a,
                     const std::shared_ptr<const core::PipelineInputs>& b) {
  if (a == nullptr || b == nullptr || a->cloud.empty() || b->cloud.empty()) return false;
  const auto& shorter = a->cloud.size() <= b->cloud.size() ? a->cloud.points : b->cloud.points;
  const auto& longer = a->cloud.size() <= b->cloud.size() ? b->cloud.points : a->cloud.points;
  return std::equal(shorter.begin(), shorter.end(), longer.begin());
}

inline double autoPointSize(std::size_t count, QSize view) {
  if (count == 0) return 3;
  // Points that just close the surface of a shape filling half the view: 6.5 px for 6K points in a 1200 × 850
  // view, 1.5 px for 1M; proportional to the view's linear size.
  const double viewScale = std::sqrt(std::max(1, view.width() * view.height()) / (1200.0 * 850.0));
  const double size = 6.5 * viewScale * std::pow(6000.0 / static_cast<double>(count), 0.3);
  return std::clamp(std::round(size * 2) / 2, 1.5, 6.0);
}

inline QJsonArray toJson(const double* v) { return QJsonArray{v[0], v[1], v[2]}; }

inline bool fromJson(const QJsonValue& value, double* out) {
  const QJsonArray array = value.toArray();
  if (array.size() != 3) return false;
  for (int i = 0; i < 3; ++i) out[i] = array[i].toDouble();
  return std::isfinite(out[0]) && std::isfinite(out[1]) && std::isfinite(out[2]);
}

}  // namespace symskel::gui::scene_support
