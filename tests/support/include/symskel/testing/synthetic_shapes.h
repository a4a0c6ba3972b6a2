// The seeded synthetic shapes live in the product (core/synthetic_shapes.h, used by `symskel sweep`); the tests
// keep reaching them as symskel::testing::makeHumanoid and so on.
#pragma once

#include "symskel/core/synthetic_shapes.h"
#include "symskel/core/virtual_scan.h"

namespace symskel::testing {

using core::makeHumanoid;
using core::makeQuadruped;
using core::meanSpacing;
using core::SyntheticOptions;
using core::SyntheticShape;

}  // namespace symskel::testing
