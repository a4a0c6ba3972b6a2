// The studio's colour maps, shared by the 3D view, the vote-matrix heatmap and the SFE plots so that a region,
// a cluster or a value has the same colour everywhere (and the same as in the labelled PLY the CLI writes).
#pragma once

#include <QColor>
#include <QImage>
#include <QString>

#include "symskel/core/regions.h"

#include <vector>

namespace symskel::gui {

/// Categorical colour of a label (region, cluster, branch); grey for -1. Same palette as io::labelColor.
[[nodiscard]] QColor labelColour(int label);

/// The colour of region `region` of `regions`: one hue per orbit, a pair's two regions a darker and a lighter
/// shade of it (io::regionColor, as in the labelled PLY); grey for -1.
[[nodiscard]] QColor regionColour(const std::vector<core::Region>& regions, int region);

/// Inferno leaves out its darkest fifth, so that low values stay visible on a dark background.
enum class SequentialMap { Viridis, Inferno };

/// Colour of t ∈ [0, 1] (clamped) on a perceptually uniform map.
[[nodiscard]] QColor sequentialColour(double t, SequentialMap map = SequentialMap::Viridis);

/// A horizontal colour bar `width` × `height` of `map` (for legends).
[[nodiscard]] QImage colourBar(int width, int height, SequentialMap map = SequentialMap::Viridis);

}  // namespace symskel::gui
