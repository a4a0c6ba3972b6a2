#!/usr/bin/env bash
# Configures SymSkel (Release, Ninja) and builds it with every core.
#   scripts/build.sh [TARGET...]     e.g. scripts/build.sh symskel
# Environment: SYMSKEL_BUILD_DIR (default: build/ in the checkout), SYMSKEL_BUILD_TYPE (default: Release),
# SYMSKEL_CMAKE_ARGS (extra configure arguments, split on spaces).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${SYMSKEL_BUILD_DIR:-${root}/build}"
build_type="${SYMSKEL_BUILD_TYPE:-Release}"
read -r -a extra_args <<<"${SYMSKEL_CMAKE_ARGS:-}"

cmake -S "${root}" -B "${build_dir}" -G Ninja -DCMAKE_BUILD_TYPE="${build_type}" "${extra_args[@]}"
targets=()
for target in "$@"; do targets+=(--target "${target}"); done
cmake --build "${build_dir}" -j "$(nproc)" "${targets[@]}"
