#!/usr/bin/env bash
# Fuzzes every reader (tests/fuzz): configures a clang build with -DSYMSKEL_FUZZ=ON in its own folder, builds the
# libFuzzer targets (ASan + UBSan) and runs each for SECONDS (default 30), as many at once as there are cores.
# Fails if any target finds a crash, a hang, an out-of-memory, a sanitizer report or a bad error message; the
# input is kept in BUILD_DIR/fuzz-artifacts/<target>/ (add it to tests/fuzz/regressions/<target>/ once fixed).
#   scripts/fuzz.sh [SECONDS] [TARGET...]     e.g. scripts/fuzz.sh 300 ply pcd
# Needs clang and libFuzzer: installer/setup.sh --fuzz. Environment: SYMSKEL_FUZZ_BUILD_DIR (default: build-fuzz/
# in the checkout). New inputs found are kept in BUILD_DIR/fuzz-corpus/<target>/ and reused by the next run.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${SYMSKEL_FUZZ_BUILD_DIR:-${root}/build-fuzz}"
seconds="${1:-30}"
shift || true

say() { printf 'fuzz: %s\n' "$*"; }
die() { printf 'fuzz: error: %s\n' "$*" >&2; exit 1; }

[[ "${seconds}" =~ ^[0-9]+$ && "${seconds}" -gt 0 ]] || die "expected SECONDS > 0, found '${seconds}'"
command -v clang++ >/dev/null && command -v clang >/dev/null ||
  die "clang not found: run installer/setup.sh --fuzz (as root)"
runtime="$(clang++ -print-file-name=libclang_rt.fuzzer-x86_64.a)"
[[ -f "${runtime}" ]] || die "libFuzzer (libclang_rt.fuzzer) not found: run installer/setup.sh --fuzz (as root)"

started=${SECONDS}
cmake -S "${root}" -B "${build_dir}" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DSYMSKEL_FUZZ=ON -DSYMSKEL_BUILD_TESTS=OFF -DSYMSKEL_BUILD_STUDIO=OFF \
  -DSYMSKEL_BUILD_CLI=OFF -DSYMSKEL_BUILD_PYTHON=OFF -DSYMSKEL_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "${build_dir}" -j "$(nproc)" --target symskel_fuzzers
say "built the fuzz targets in $((SECONDS - started)) s"

targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then
  for executable in "${build_dir}"/tests/fuzz/fuzz_*; do
    [[ -f "${executable}" && -x "${executable}" ]] && targets+=("${executable##*/fuzz_}")
  done
fi

symbolizer="$(command -v llvm-symbolizer || true)"
[[ -n "${symbolizer}" ]] && export ASAN_SYMBOLIZER_PATH="${symbolizer}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

# One fuzzer: the seeds (read only) and the corpus kept from earlier runs, where new inputs go. An input may take
# at most 10 s and 256 MB in one allocation: the inputs are small, and a reader must not allocate for what a
# header claims but the file cannot hold.
run_one() {
  local target="$1" executable="${build_dir}/tests/fuzz/fuzz_$1"
  local corpus="${build_dir}/fuzz-corpus/$1" artifacts="${build_dir}/fuzz-artifacts/$1/"
  [[ -x "${executable}" ]] || { echo "no fuzz target '${target}'" >"${build_dir}/fuzz-logs/${target}.log"; return 1; }
  mkdir -p "${corpus}" "${artifacts}"
  "${executable}" -max_total_time="${seconds}" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=256 \
    -artifact_prefix="${artifacts}" -print_final_stats=1 "${corpus}" "${root}/tests/fuzz/corpus/${target}" \
    >"${build_dir}/fuzz-logs/${target}.log" 2>&1
}

mkdir -p "${build_dir}/fuzz-logs"
say "running ${#targets[@]} targets for ${seconds} s each, $(nproc) at once"
declare -A pids=()
failed=()
finish() {  # waits for the target $1 and reports it
  local target="$1" log="${build_dir}/fuzz-logs/$1.log"
  if wait "${pids[${target}]}"; then
    say "${target}: ok ($(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "${log}" | grep -o '[0-9]*$') runs)"
  else
    failed+=("${target}")
    say "${target}: FAILED (log ${log})"
    grep -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error|terminate called|  what\(\)|artifact_prefix|Test unit written)' \
      "${log}" | head -n 12 | sed 's/^/  /' || true
  fi
  unset "pids[${target}]"
}
running=()
for target in "${targets[@]}"; do
  if [[ ${#running[@]} -ge $(nproc) ]]; then
    finish "${running[0]}"
    running=("${running[@]:1}")
  fi
  run_one "${target}" &
  pids[${target}]=$!
  running+=("${target}")
done
for target in "${running[@]}"; do finish "${target}"; done

if [[ ${#failed[@]} -gt 0 ]]; then
  die "${#failed[@]} of ${#targets[@]} targets failed: ${failed[*]}; inputs in ${build_dir}/fuzz-artifacts/"
fi
say "all ${#targets[@]} targets ran ${seconds} s each without a failure ($((SECONDS - started)) s in all)"
