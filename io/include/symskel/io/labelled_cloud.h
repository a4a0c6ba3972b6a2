// Per-point attributes of the labelled PLY (`symskel detect --labels`, the studio's export).
#pragma once

#include "symskel/core/pipeline.h"
#include "symskel/core/types.h"
#include "symskel/io/output.h"

namespace symskel::io {

/// One entry per input point of `cloud` (#points). A sample carries its cluster label, region and partner (the
/// input index of its symmetric counterpart, -1 for none). Every other point takes the label and region of its
/// nearest sample (Euclidean) and partner -1: the point map is defined on samples only. Colours are
/// io::regionColor (one hue per orbit, a pair in two shades), grey for points in no region.
[[nodiscard]] PointAttributes labelledAttributes(const core::PointCloud& cloud, const core::DetectionResult& result);

}  // namespace symskel::io
