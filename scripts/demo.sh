#!/usr/bin/env bash
# Builds the symskel CLI and the studio, runs `symskel detect` on the bundled elephant (resources/samples/): prints
# the summary and writes out/elephant.result.json and out/elephant.labels.ply (coloured by region); then opens the
# same shape in symskel-studio's scripted mode and saves the window as out/elephant.studio.png (under xvfb-run
# when there is no display).
# Environment: SYMSKEL_BUILD_DIR as for scripts/build.sh.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# Qt wants a private runtime folder; a root shell in a container often has none (Qt then warns on every start).
if [[ -z "${XDG_RUNTIME_DIR:-}" ]]; then
  export XDG_RUNTIME_DIR="/tmp/runtime-$(id -u)"
  mkdir -p -m 700 "${XDG_RUNTIME_DIR}"
fi
SYMSKEL_BUILD_DIR="$(realpath -m "${SYMSKEL_BUILD_DIR:-${root}/build}")"
export SYMSKEL_BUILD_DIR

"${root}/scripts/build.sh" symskel symskel-studio
cd "${root}"  # so that the summary names the files as in the README
mkdir -p out
"${SYMSKEL_BUILD_DIR}/cli/symskel" detect \
  --cloud resources/samples/elephant.obj \
  --skeleton resources/samples/elephant.tgf \
  --out out/elephant.result.json \
  --labels out/elephant.labels.ply

studio=("${SYMSKEL_BUILD_DIR}/gui/symskel-studio" --cloud resources/samples/elephant.obj
        --skeleton resources/samples/elephant.tgf --run --screenshot out/elephant.studio.png --size 1600x1000 --quit)
if [[ -z "${DISPLAY:-}" ]] && command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 1600x1000x24 -noreset" "${studio[@]}"
else
  "${studio[@]}"
fi
echo "studio screenshot: out/elephant.studio.png"
