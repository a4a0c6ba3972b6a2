// The one place where core types become vtkPolyData (docs/design.md §1). Every polydata carries its colours as an
// RGB unsigned-char point or cell array named kColourArray; the scene's mappers colour by it directly.
#pragma once

#include "symskel/core/skeleton_graph.h"
#include "symskel/core/types.h"

#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <vector>

class vtkPolyData;

namespace symskel::gui {

using Rgb = std::array<std::uint8_t, 3>;

inline constexpr const char* kColourArray = "colours";
/// Per-point glyph scale factor of the skeleton's node glyphs.
inline constexpr const char* kScaleArray = "scale";

/// One vertex cell per point of `points` (or of `points[subset[i]]` when a subset is given), as float
/// coordinates, with a colour array of the same length (initially white).
[[nodiscard]] vtkSmartPointer<vtkPolyData> cloudPolyData(const std::vector<core::Vec3>& points,
                                                         const std::vector<int>* subset = nullptr);

/// Makes a polydata made by cloudPolyData draw only its first `count` points (their vertex cells; the points and
/// colours stay).
void drawFirstPoints(vtkPolyData* cloud, std::size_t count);

/// Overwrites the colour array of a polydata made by cloudPolyData: colours[i] (or colours[subset[i]]).
void setCloudColours(vtkPolyData* cloud, const std::vector<Rgb>& colours, const std::vector<int>* subset = nullptr);

/// The skeleton as one polyline per branch (cell colours: the branch's label colour), and its nodes as glyph
/// positions: ordinary nodes in their branch's colour, junctions and terminals with their own colours and larger
/// scale factors.
struct SkeletonPolyData {
  vtkSmartPointer<vtkPolyData> bones;
  vtkSmartPointer<vtkPolyData> nodes;      ///< ordinary nodes (degree 2)
  vtkSmartPointer<vtkPolyData> junctions;  ///< degree ≥ 3
  vtkSmartPointer<vtkPolyData> terminals;  ///< degree 1
};
[[nodiscard]] SkeletonPolyData skeletonPolyData(const core::Skeleton& skeleton, const core::SkeletonTopology& topology);
inline constexpr Rgb kJunctionColour{250, 250, 250};
inline constexpr Rgb kTerminalColour{255, 200, 40};

/// Line segments between the nodes of each pair, every k-th pair so that at most `maxLines` are drawn
/// (evenly over the list). `drawn` receives how many lines were made.
[[nodiscard]] vtkSmartPointer<vtkPolyData> nodePairLines(const core::Skeleton& skeleton,
                                                         const std::vector<core::NodePair>& pairs, std::size_t maxLines,
                                                         Rgb colour, std::size_t* drawn = nullptr);

/// The point-level symmetric map as lines sample → partner point, for every k-th mapped sample so that at most
/// `maxLines` are drawn. `mapped` receives the number of samples with a partner, `drawn` the lines made.
[[nodiscard]] vtkSmartPointer<vtkPolyData> pointMapLines(const std::vector<core::Vec3>& points,
                                                         const std::vector<int>& samples,
                                                         const std::vector<int>& partnerPoint, std::size_t maxLines,
                                                         Rgb colour, std::size_t* mapped = nullptr,
                                                         std::size_t* drawn = nullptr);

/// Marker positions (one vertex each) in one colour, for highlights.
[[nodiscard]] vtkSmartPointer<vtkPolyData> markerPolyData(const std::vector<core::Vec3>& positions, Rgb colour);
/// Markers with one colour each (colours[i] for positions[i]).
[[nodiscard]] vtkSmartPointer<vtkPolyData> colouredMarkers(const std::vector<core::Vec3>& positions,
                                                           const std::vector<Rgb>& colours);
/// Line segments ends[2i] → ends[2i+1], segment i in colours[i] (cell colours).
[[nodiscard]] vtkSmartPointer<vtkPolyData> colouredSegments(const std::vector<core::Vec3>& ends,
                                                            const std::vector<Rgb>& colours);

}  // namespace symskel::gui
