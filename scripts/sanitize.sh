#!/usr/bin/env bash
# Builds SymSkel with sanitizers in a folder of its own and runs the tests there (RelWithDebInfo, gcc).
#   scripts/sanitize.sh address   ASan + UBSan (any undefined behaviour aborts) and LeakSanitizer: the whole
#                                 suite (labels core, io, cli, e2e, gui)
#   scripts/sanitize.sh thread    TSan, core built without OpenMP (libgomp is not instrumented: TSan would take
#                                 every parallel loop for a race): the core pipeline's tests and the studio's
#                                 background-worker, supersede and cancel tests
# Environment: SYMSKEL_BUILD_DIR (default: build-asan/ or build-tsan/ in the checkout), SYMSKEL_CMAKE_ARGS (extra
# configure arguments). Every sanitizer report is written to BUILD/sanitizer-logs/, those of the symskel and
# symskel-studio processes the tests start included (a test that expects such a process to fail would otherwise
# accept a sanitizer's exit code); the run fails when there is one and prints them. Suppressions, if any, are in
# scripts/sanitizers/lsan.supp and tsan.supp: narrow, commented entries for the system libraries, never SymSkel's
# own code.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="${1:-}"
case "${mode}" in
  address) default_dir="${root}/build-asan" ;;
  thread) default_dir="${root}/build-tsan" ;;
  *)
    echo "usage: scripts/sanitize.sh address|thread" >&2
    exit 2
    ;;
esac
build_dir="${SYMSKEL_BUILD_DIR:-${default_dir}}"
sanitizers="${root}/scripts/sanitizers"
logs="${build_dir}/sanitizer-logs"

export SYMSKEL_BUILD_DIR="${build_dir}"
export SYMSKEL_BUILD_TYPE=RelWithDebInfo
export SYMSKEL_CMAKE_ARGS="-DSYMSKEL_SANITIZE=${mode} ${SYMSKEL_CMAKE_ARGS:-}"
# Qt wants a private runtime folder; a root shell in a container often has none (as scripts/test.sh).
if [[ -z "${XDG_RUNTIME_DIR:-}" ]]; then
  export XDG_RUNTIME_DIR="/tmp/runtime-$(id -u)"
  mkdir -p -m 700 "${XDG_RUNTIME_DIR}"
fi

if [[ "${mode}" == address ]]; then
  export SYMSKEL_CMAKE_ARGS="${SYMSKEL_CMAKE_ARGS} -DSYMSKEL_OPENMP=ON"
  "${root}/scripts/build.sh"
  tests=(-L 'core|io|cli|e2e|gui')
else
  export SYMSKEL_CMAKE_ARGS="${SYMSKEL_CMAKE_ARGS} -DSYMSKEL_OPENMP=OFF"
  "${root}/scripts/build.sh" core_tests gui_tests
  # The pipeline (stage cache, cancellation), the Document's worker (partial then complete result, cancel,
  # a newer request superseding the one in flight, files opened mid-computation) and the window's background runs:
  # extraction, completion preview, rescoring, cancel mid-computation, closing the window mid-computation, the
  # autosave's recovery.
  tests=(-R '^(Pipeline|Document)\.|^StudioWindow\.(AThresholdChange|CtrlZ|CancelStops)|^StudioSkeleton\.|^CompletionPanelTest\.(CancelDrops|WithoutACurrentResult)|^EvaluationPanel\.ShowsTheCoresFigures|^StudioWindowClose\.|^StudioRecovery\.')
fi

rm -rf "${logs}"
mkdir -p "${logs}"
# A suppressions file is used where there is one (scripts/sanitizers/lsan.supp, tsan.supp).
suppressions() {
  if [[ -f "${sanitizers}/$1.supp" ]]; then echo "suppressions=${sanitizers}/$1.supp:print_suppressions=0"; fi
}
export ASAN_OPTIONS="log_path=${logs}/asan:detect_leaks=1:check_initialization_order=1:strict_init_order=1"
if [[ "${mode}" == address ]]; then
  # dlclose() as a no-op (scripts/sanitizers/no_dlclose.c): the GL driver's allocations stay attributable.
  # verify_asan_link_order=0: the preloaded library comes before the ASan runtime in the load order.
  cc -shared -fPIC -O1 -o "${build_dir}/libno_dlclose.so" "${sanitizers}/no_dlclose.c"
  export LD_PRELOAD="${build_dir}/libno_dlclose.so"
  export ASAN_OPTIONS="${ASAN_OPTIONS}:verify_asan_link_order=0"
fi
LSAN_OPTIONS="$(suppressions lsan)"
export LSAN_OPTIONS
export UBSAN_OPTIONS="log_path=${logs}/ubsan:print_stacktrace=1:halt_on_error=1"
# ignore_noninstrumented_modules: Debian's Qt is not built with TSan, and without it every allocation Qt makes in
# one thread and frees in another (queued signals, QtConcurrent results) is reported (2,000+ reports in the studio
# tests, measured 2026-12-17). What remains are the hand-offs through Qt's queued connections themselves, whose
# mutex lives in libQt6Core where TSan cannot see it (README: Sanitizers).
TSAN_OPTIONS="log_path=${logs}/tsan:second_deadlock_stack=1:ignore_noninstrumented_modules=1:$(suppressions tsan)"
export TSAN_OPTIONS

# 2700 s per test (scripts/test.sh allows 900 s): the instrumented code runs several times slower than Release.
ctest_command=(ctest --test-dir "${build_dir}" --output-on-failure -j2 --no-tests=error --timeout 2700 "${tests[@]}")
status=0
if [[ -z "${DISPLAY:-}" ]] && command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 1280x800x24 -noreset" "${ctest_command[@]}" || status=$?
else
  "${ctest_command[@]}" || status=$?
fi

reports=("${logs}"/*)
if [[ -e "${reports[0]}" ]]; then
  for report in "${reports[@]}"; do
    echo "==== ${report}"
    cat "${report}"
  done
  echo "sanitize.sh: ${#reports[@]} sanitizer report(s) in ${logs}" >&2
  exit 1
fi
if ((status != 0)); then
  echo "sanitize.sh: tests failed (${mode})" >&2
  exit "${status}"
fi
echo "sanitize.sh: ${mode}: no findings"
