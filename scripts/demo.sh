#!/usr/bin/env bash
# Builds the symskel CLI and runs `symskel detect` on the bundled elephant (resources/samples/): prints the
# summary and writes out/elephant.result.json and out/elephant.labels.ply (coloured by region).
# Environment: SYMSKEL_BUILD_DIR as for scripts/build.sh.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SYMSKEL_BUILD_DIR="$(realpath -m "${SYMSKEL_BUILD_DIR:-${root}/build}")"
export SYMSKEL_BUILD_DIR

"${root}/scripts/build.sh" symskel
cd "${root}"  # so that the summary names the files as in the README
mkdir -p out
"${SYMSKEL_BUILD_DIR}/cli/symskel" detect \
  --cloud resources/samples/elephant.obj \
  --skeleton resources/samples/elephant.tgf \
  --out out/elephant.result.json \
  --labels out/elephant.labels.ply
