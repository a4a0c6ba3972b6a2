#include "vtk_adapter.h"

#include "colour_maps.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cstring>

namespace symskel::gui {
namespace {

Rgb rgbOf(const QColor& colour) {
  return {static_cast<std::uint8_t>(colour.red()), static_cast<std::uint8_t>(colour.green()),
          static_cast<std::uint8_t>(colour.blue())};
}

vtkSmartPointer<vtkPoints> floatPoints(std::size_t count) {
  auto coordinates = vtkSmartPointer<vtkFloatArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(static_cast<vtkIdType>(count));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  return points;
}

float* coordinatesOf(vtkPoints* points) { return static_cast<vtkFloatArray*>(points->GetData())->GetPointer(0); }

vtkSmartPointer<vtkUnsignedCharArray> colourArray(std::size_t count) {
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName(kColourArray);
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(static_cast<vtkIdType>(count));
  return colours;
}

/// `count` single-point cells 0 … count−1 (fixed cell size: no offsets array).
vtkSmartPointer<vtkCellArray> vertexCells(std::size_t count) {
  auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
  connectivity->SetNumberOfTuples(static_cast<vtkIdType>(count));
  std::int32_t* ids = connectivity->GetPointer(0);
  for (std::size_t i = 0; i < count; ++i) ids[i] = static_cast<std::int32_t>(i);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(1, connectivity);
  return cells;
}

void store(float* out, const core::Vec3& p) {
  out[0] = static_cast<float>(p.x());
  out[1] = static_cast<float>(p.y());
  out[2] = static_cast<float>(p.z());
}

/// Points with one vertex each, one colour and glyph scale per point.
vtkSmartPointer<vtkPolyData> glyphPoints(const core::Skeleton& skeleton, const std::vector<int>& nodes,
                                         const std::vector<Rgb>& colours, float scale) {
  auto points = floatPoints(nodes.size());
  float* xyz = coordinatesOf(points);
  auto colourData = colourArray(nodes.size());
  auto scales = vtkSmartPointer<vtkFloatArray>::New();
  scales->SetName(kScaleArray);
  scales->SetNumberOfTuples(static_cast<vtkIdType>(nodes.size()));
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    store(xyz + 3 * i, skeleton.nodes[static_cast<std::size_t>(nodes[i])]);
    std::memcpy(colourData->GetPointer(static_cast<vtkIdType>(3 * i)), colours[i].data(), 3);
    scales->SetValue(static_cast<vtkIdType>(i), scale);
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetVerts(vertexCells(nodes.size()));
  polyData->GetPointData()->SetScalars(colourData);
  polyData->GetPointData()->AddArray(scales);
  return polyData;
}

/// Segments between consecutive entries of `ends` (#2L positions), all in `colour`.
vtkSmartPointer<vtkPolyData> segments(const std::vector<core::Vec3>& ends, Rgb colour) {
  return colouredSegments(ends, std::vector<Rgb>(ends.size() / 2, colour));
}

/// Every k-th index of 0 … count−1 so that at most `maxCount` are taken, spread over the whole range.
std::vector<std::size_t> strided(std::size_t count, std::size_t maxCount) {
  std::vector<std::size_t> indices;
  if (count == 0 || maxCount == 0) return indices;
  const std::size_t stride = (count + maxCount - 1) / maxCount;
  indices.reserve(std::min(count, maxCount));
  for (std::size_t i = 0; i < count; i += stride) indices.push_back(i);
  return indices;
}

}  // namespace

vtkSmartPointer<vtkPolyData> cloudPolyData(const std::vector<core::Vec3>& points, const std::vector<int>* subset) {
  const std::size_t count = subset != nullptr ? subset->size() : points.size();
  auto vtkPoints = floatPoints(count);
  float* xyz = coordinatesOf(vtkPoints);
  for (std::size_t i = 0; i < count; ++i)
    store(xyz + 3 * i, points[subset != nullptr ? static_cast<std::size_t>((*subset)[i]) : i]);
  auto colours = colourArray(count);
  std::fill_n(colours->GetPointer(0), 3 * count, std::uint8_t{255});
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(vtkPoints);
  polyData->SetVerts(vertexCells(count));
  polyData->GetPointData()->SetScalars(colours);
  return polyData;
}

void drawFirstPoints(vtkPolyData* cloud, std::size_t count) {
  cloud->SetVerts(vertexCells(std::min(count, static_cast<std::size_t>(cloud->GetNumberOfPoints()))));
}

void setCloudColours(vtkPolyData* cloud, const std::vector<Rgb>& colours, const std::vector<int>* subset) {
  auto* array = vtkUnsignedCharArray::SafeDownCast(cloud->GetPointData()->GetArray(kColourArray));
  const auto count = static_cast<std::size_t>(array->GetNumberOfTuples());
  std::uint8_t* out = array->GetPointer(0);
  if (subset == nullptr) {
    std::memcpy(out, colours.data(), 3 * std::min(count, colours.size()));
  } else {
    for (std::size_t i = 0; i < count; ++i)
      std::memcpy(out + 3 * i, colours[static_cast<std::size_t>((*subset)[i])].data(), 3);
  }
  array->Modified();
}

SkeletonPolyData skeletonPolyData(const core::Skeleton& skeleton, const core::SkeletonTopology& topology) {
  SkeletonPolyData result;

  auto points = floatPoints(skeleton.nodes.size());
  float* xyz = coordinatesOf(points);
  for (std::size_t i = 0; i < skeleton.nodes.size(); ++i) store(xyz + 3 * i, skeleton.nodes[i]);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto boneColours = colourArray(0);
  for (std::size_t b = 0; b < topology.branches.size(); ++b) {
    const auto& branch = topology.branches[b];
    std::vector<vtkIdType> ids(branch.begin(), branch.end());
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    const Rgb colour = rgbOf(labelColour(static_cast<int>(b)));
    boneColours->InsertNextTypedTuple(colour.data());
  }
  result.bones = vtkSmartPointer<vtkPolyData>::New();
  result.bones->SetPoints(points);
  result.bones->SetLines(lines);
  result.bones->GetCellData()->SetScalars(boneColours);

  std::vector<int> ordinary;
  std::vector<Rgb> ordinaryColours;
  for (int node = 0; node < skeleton.nodeCount(); ++node) {
    const auto n = static_cast<std::size_t>(node);
    const int degree = n < topology.degree.size() ? topology.degree[n] : 0;
    if (degree == 1 || degree >= 3) continue;
    ordinary.push_back(node);
    const bool onBranch = n < topology.branchesOfNode.size() && !topology.branchesOfNode[n].empty();
    ordinaryColours.push_back(rgbOf(labelColour(onBranch ? topology.branchesOfNode[n].front() : -1)));
  }
  result.nodes = glyphPoints(skeleton, ordinary, ordinaryColours, 1.0F);
  result.junctions =
      glyphPoints(skeleton, topology.junctions, std::vector<Rgb>(topology.junctions.size(), kJunctionColour), 2.2F);
  result.terminals =
      glyphPoints(skeleton, topology.terminals, std::vector<Rgb>(topology.terminals.size(), kTerminalColour), 1.8F);
  return result;
}

vtkSmartPointer<vtkPolyData> nodePairLines(const core::Skeleton& skeleton, const std::vector<core::NodePair>& pairs,
                                           std::size_t maxLines, Rgb colour, std::size_t* drawn) {
  std::vector<core::Vec3> ends;
  const auto nodeCount = static_cast<int>(skeleton.nodes.size());
  for (const std::size_t i : strided(pairs.size(), maxLines)) {
    const auto& pair = pairs[i];
    if (pair.a < 0 || pair.b < 0 || pair.a >= nodeCount || pair.b >= nodeCount) continue;
    ends.push_back(skeleton.nodes[static_cast<std::size_t>(pair.a)]);
    ends.push_back(skeleton.nodes[static_cast<std::size_t>(pair.b)]);
  }
  if (drawn != nullptr) *drawn = ends.size() / 2;
  return segments(ends, colour);
}

vtkSmartPointer<vtkPolyData> pointMapLines(const std::vector<core::Vec3>& points, const std::vector<int>& samples,
                                           const std::vector<int>& partnerPoint, std::size_t maxLines, Rgb colour,
                                           std::size_t* mapped, std::size_t* drawn) {
  std::vector<std::size_t> withPartner;
  const std::size_t count = std::min(samples.size(), partnerPoint.size());
  for (std::size_t i = 0; i < count; ++i) {
    const int from = samples[i];
    const int to = partnerPoint[i];
    if (from >= 0 && to >= 0 && static_cast<std::size_t>(from) < points.size() &&
        static_cast<std::size_t>(to) < points.size())
      withPartner.push_back(i);
  }
  std::vector<core::Vec3> ends;
  for (const std::size_t k : strided(withPartner.size(), maxLines)) {
    const std::size_t i = withPartner[k];
    ends.push_back(points[static_cast<std::size_t>(samples[i])]);
    ends.push_back(points[static_cast<std::size_t>(partnerPoint[i])]);
  }
  if (mapped != nullptr) *mapped = withPartner.size();
  if (drawn != nullptr) *drawn = ends.size() / 2;
  return segments(ends, colour);
}

vtkSmartPointer<vtkPolyData> colouredSegments(const std::vector<core::Vec3>& ends, const std::vector<Rgb>& colours) {
  const std::size_t count = std::min(ends.size() / 2, colours.size());
  auto points = floatPoints(2 * count);
  float* xyz = coordinatesOf(points);
  for (std::size_t i = 0; i < 2 * count; ++i) store(xyz + 3 * i, ends[i]);
  auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
  connectivity->SetNumberOfTuples(static_cast<vtkIdType>(2 * count));
  for (std::size_t i = 0; i < 2 * count; ++i) connectivity->SetValue(static_cast<vtkIdType>(i), static_cast<int>(i));
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  lines->SetData(2, connectivity);
  auto cellColours = colourArray(count);
  for (std::size_t i = 0; i < count; ++i)
    std::memcpy(cellColours->GetPointer(static_cast<vtkIdType>(3 * i)), colours[i].data(), 3);
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetLines(lines);
  polyData->GetCellData()->SetScalars(cellColours);
  return polyData;
}

vtkSmartPointer<vtkPolyData> markerPolyData(const std::vector<core::Vec3>& positions, Rgb colour) {
  return colouredMarkers(positions, std::vector<Rgb>(positions.size(), colour));
}

vtkSmartPointer<vtkPolyData> colouredMarkers(const std::vector<core::Vec3>& positions,
                                             const std::vector<Rgb>& colours) {
  const std::size_t count = std::min(positions.size(), colours.size());
  auto points = floatPoints(count);
  float* xyz = coordinatesOf(points);
  auto pointColours = colourArray(count);
  for (std::size_t i = 0; i < count; ++i) {
    store(xyz + 3 * i, positions[i]);
    std::memcpy(pointColours->GetPointer(static_cast<vtkIdType>(3 * i)), colours[i].data(), 3);
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetVerts(vertexCells(count));
  polyData->GetPointData()->SetScalars(pointColours);
  return polyData;
}

}  // namespace symskel::gui
