#!/usr/bin/env bash
# Configures and builds SymSkel with its tests, then runs every test (labels core, io, e2e, cli, gui, examples,
# python).
# Without a $DISPLAY the run goes under Xvfb (GUI tests need an X server with OpenGL: docs/studio-vtk.md).
#   scripts/test.sh [CTEST_ARGS...]     e.g. scripts/test.sh -L cli
# Environment: SYMSKEL_BUILD_DIR, SYMSKEL_BUILD_TYPE, SYMSKEL_CMAKE_ARGS as for scripts/build.sh.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# Qt wants a private runtime folder; a root shell in a container often has none (Qt then warns on every start).
if [[ -z "${XDG_RUNTIME_DIR:-}" ]]; then
  export XDG_RUNTIME_DIR="/tmp/runtime-$(id -u)"
  mkdir -p -m 700 "${XDG_RUNTIME_DIR}"
fi
build_dir="${SYMSKEL_BUILD_DIR:-${root}/build}"

"${root}/scripts/build.sh"

ctest_command=(ctest --test-dir "${build_dir}" --output-on-failure -j2 --no-tests=error --timeout 900 "$@")
# -noreset: by default Xvfb resets when its last client disconnects, and a GUI test connecting during that reset
# (two run at once) fails with "could not connect to display" (seen once in 2026-12-22's runs).
if [[ -z "${DISPLAY:-}" ]] && command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 1280x800x24 -noreset" "${ctest_command[@]}"
else
  "${ctest_command[@]}"
fi
