#!/usr/bin/env bash
# Builds SymSkel with sanitizers in a folder of its own and runs the tests there (RelWithDebInfo, gcc).
#   scripts/sanitize.sh address   ASan + UBSan (any undefined behaviour aborts) and LeakSanitizer: the whole
#                                 suite but the Python module (labels core, io, cli, e2e, gui, examples)
#   scripts/sanitize.sh thread    TSan, core built without OpenMP (libgomp is not instrumented: TSan would take
#                                 every parallel loop for a race): the core pipeline's tests and the studio's
#                                 background-worker, supersede and cancel tests
# Environment: SYMSKEL_BUILD_DIR (default: build-asan/ or build-tsan/ in the checkout), SYMSKEL_CMAKE_ARGS (extra
# configure arguments). Every sanitizer report is written to BUILD/sanitizer-logs/, those of the symskel and
# symskel-studio processes the tests start included (a test that expects such a process to fail would otherwise
# accept a sanitizer's exit code); the run fails when there is one and prints them. Suppressions, if any, are in
# scripts/sanitizers/lsan.supp and tsan.supp: narrow, commented entries for the system libraries, never SymSkel's
# own code.
# One failure is not a finding: LeakSanitizer's stop-the-world tracer itself can die ("Tracer caught signal 11 ...
# LeakSanitizer has encountered a fatal error", google/sanitizers#1353; the known cause is avoided by
# intercept_tls_get_addr=0 below). Such a log holds no report on SymSkel's code, only that its leak check could not
# run; the tests of that executable are run again (at most twice) so that the check does run, and the run fails if
# the crash recurs in every retry or any real report appears. Each retry is printed with the log that caused it.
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
# The Python module is not built: its tests would need the sanitizer runtime preloaded into python3.
export SYMSKEL_CMAKE_ARGS="-DSYMSKEL_SANITIZE=${mode} -DSYMSKEL_BUILD_PYTHON=OFF ${SYMSKEL_CMAKE_ARGS:-}"
# Qt wants a private runtime folder; a root shell in a container often has none (as scripts/test.sh).
if [[ -z "${XDG_RUNTIME_DIR:-}" ]]; then
  export XDG_RUNTIME_DIR="/tmp/runtime-$(id -u)"
  mkdir -p -m 700 "${XDG_RUNTIME_DIR}"
fi

if [[ "${mode}" == address ]]; then
  export SYMSKEL_CMAKE_ARGS="${SYMSKEL_CMAKE_ARGS} -DSYMSKEL_OPENMP=ON"
  "${root}/scripts/build.sh"
  tests=(-L 'core|io|cli|e2e|gui|examples')
else
  export SYMSKEL_CMAKE_ARGS="${SYMSKEL_CMAKE_ARGS} -DSYMSKEL_OPENMP=OFF"
  "${root}/scripts/build.sh" core_tests gui_tests
  # The pipeline (stage cache, cancellation), the Document's worker (partial then complete result, cancel,
  # a newer request superseding the one in flight, files opened mid-computation) and the window's background runs:
  # extraction, completion preview, rescoring, cancel mid-computation, closing the window mid-computation, the
  # autosave's recovery.
  tests=(-R '^(Pipeline|Document)\.|^StudioWindow\.(AThresholdChange|CtrlZ|CancelStops)|^StudioSkeleton\.|^CompletionPanelTest\.(CancelDrops|WithoutACurrentResult)|^EvaluationPanel\.ShowsTheCoresFigures|^StudioWindowClose\.|^StudioRecovery\.')
fi

rm -rf "${logs}" "${logs}"-retry-*
mkdir -p "${logs}"
# A suppressions file is used where there is one (scripts/sanitizers/lsan.supp, tsan.supp).
suppressions() {
  if [[ -f "${sanitizers}/$1.supp" ]]; then echo "suppressions=${sanitizers}/$1.supp:print_suppressions=0"; fi
}
# intercept_tls_get_addr=0: up to GCC 13 the runtime's __tls_get_addr interceptor takes a dynamic TLS block whose
# start lies 16 bytes into a page for one with a glibc 2.19 header and reads the two words before it; where a malloc'd
# block happens to land there, LeakSanitizer's stop-the-world tracer dies ("Tracer caught signal 11", no report) at
# the exit of that process, and of the same process on a rerun (Mudlet/Mudlet#9809, #9930). Seen in the studio tests:
# CI at 08fd8a4, and gui_tests here on 2026-12-24.
export ASAN_OPTIONS="log_path=${logs}/asan:log_exe_name=1:detect_leaks=1:check_initialization_order=1:strict_init_order=1:intercept_tls_get_addr=0"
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
# mutex lives in libQt6Core where TSan cannot see it (CONTRIBUTING.md: Sanitizers).
TSAN_OPTIONS="log_path=${logs}/tsan:second_deadlock_stack=1:ignore_noninstrumented_modules=1:$(suppressions tsan)"
export TSAN_OPTIONS

# 2700 s per test (scripts/test.sh allows 900 s): the instrumented code runs several times slower than Release.
run_tests() {
  local command=(ctest --test-dir "${build_dir}" --output-on-failure -j2 --no-tests=error --timeout 2700 "$@")
  if [[ -z "${DISPLAY:-}" ]] && command -v xvfb-run >/dev/null; then
    xvfb-run -a -s "-screen 0 1280x800x24 -noreset" "${command[@]}"
  else
    "${command[@]}"
  fi
}

# True when the log holds nothing but LeakSanitizer's tracer crash: the signature, and no report of any kind.
tracer_crash_only() {
  grep -q 'Tracer caught signal' "$1" && grep -q 'LeakSanitizer has encountered a fatal error' "$1" &&
    ! grep -qE 'ERROR: (Address|Leak|UndefinedBehavior|Thread)Sanitizer|runtime error:|SUMMARY:' "$1"
}

# The ctest label whose tests start the executable that wrote the log (log_exe_name: asan.EXE.PID). symskel and
# symskel-studio are started by the cli, e2e and gui tests; anything else reruns every test of this mode.
label_of_log() {
  local name
  name="$(basename "$1")"
  name="${name#asan.}"
  name="${name%.*}"
  case "${name}" in
    core_tests | test_support_tests) echo core ;;
    io_tests | fuzz_regression_tests) echo io ;;
    e2e_tests) echo e2e ;;
    cli_tests) echo cli ;;
    gui_tests | symskel-studio) echo gui ;;
    detect_regions | extract_skeleton | complete_hole) echo examples ;;
    symskel) echo 'cli|e2e|gui' ;;
    *) echo 'core|io|cli|e2e|gui|examples' ;;
  esac
}

status=0
run_tests "${tests[@]}" || status=$?

for retry in 1 2; do
  reports=("${logs}"/*)
  [[ -e "${reports[0]}" ]] || break
  labels=()
  for report in "${reports[@]}"; do
    if [[ "${mode}" != address ]] || ! tracer_crash_only "${report}"; then
      labels=()
      break
    fi
    labels+=("$(label_of_log "${report}")")
  done
  ((${#labels[@]} > 0)) || break
  rerun="$(printf '%s\n' "${labels[@]}" | tr '|' '\n' | sort -u | paste -sd '|')"
  for report in "${reports[@]}"; do
    echo "sanitize.sh: LeakSanitizer's tracer crashed, no report ($(basename "${report}")):" >&2
    sed 's/^/    /' "${report}" >&2
  done
  echo "sanitize.sh: retry ${retry} of 2: running the tests labelled '${rerun}' again" >&2
  # The crashed logs are kept aside (BUILD/sanitizer-logs-retry-N/), out of the way of the next pass's check.
  mkdir -p "${logs}-retry-${retry}"
  mv "${reports[@]}" "${logs}-retry-${retry}/"
  # A test that failed outside the labels run again keeps the run failed.
  failed_log="${build_dir}/Testing/Temporary/LastTestsFailed.log"
  if ((status != 0)) && [[ -f "${failed_log}" ]]; then
    rerun_tests="$(ctest --test-dir "${build_dir}" -N -L "${rerun}" | sed -n 's/^ *Test *#[0-9]*: //p')"
    while IFS=: read -r _ name; do
      if ! grep -qxF "${name}" <<<"${rerun_tests}"; then
        echo "sanitize.sh: ${name} failed and is not among the tests run again" >&2
        sticky_failure=1
      fi
    done <"${failed_log}"
  fi
  status=0
  run_tests -L "${rerun}" || status=$?
done
if ((${sticky_failure:-0} != 0 && status == 0)); then status=1; fi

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
