#!/usr/bin/env bash
# Builds the symskel CLI and runs `symskel detect` on the bundled humanoid (resources/samples/): prints the
# summary and writes out/test_animation.result.json and out/test_animation.labels.ply (coloured by region).
# Environment: SYMSKEL_BUILD_DIR as for scripts/build.sh.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SYMSKEL_BUILD_DIR="$(realpath -m "${SYMSKEL_BUILD_DIR:-${root}/build}")"
export SYMSKEL_BUILD_DIR

"${root}/scripts/build.sh" symskel
cd "${root}"  # so that the summary names the files as in the README
mkdir -p out
"${SYMSKEL_BUILD_DIR}/cli/symskel" detect \
  --cloud resources/samples/test_animation.off \
  --skeleton resources/samples/test_animation.skeleton \
  --out out/test_animation.result.json \
  --labels out/test_animation.labels.ply
