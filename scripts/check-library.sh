#!/usr/bin/env bash
# SymSkel as a library, used as a newcomer would: configures the libraries alone (no CLI, studio or tests, so
# neither Qt, VTK nor GoogleTest is looked for) with the Python module, builds and installs them into a fresh
# prefix, builds examples/ against that installed copy through find_package(SymSkel), runs each example on the
# bundled samples, and imports the installed Python module outside the source tree to print the elephant's
# regions. Any failure fails the script (CI runs it: .ci/run).
#   scripts/check-library.sh
# Environment: SYMSKEL_LIBRARY_CHECK_DIR (default: a new temporary folder) holds the build, prefix and outputs.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="${SYMSKEL_LIBRARY_CHECK_DIR:-$(mktemp -d)}"
prefix="${work}/prefix"
samples="${root}/resources/samples"
jobs="$(nproc)"

cmake -S "${root}" -B "${work}/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="${prefix}" \
  -DSYMSKEL_BUILD_CLI=OFF -DSYMSKEL_BUILD_STUDIO=OFF -DSYMSKEL_BUILD_TESTS=OFF -DSYMSKEL_BUILD_EXAMPLES=OFF \
  -DSYMSKEL_BUILD_PYTHON=ON
cmake --build "${work}/build" -j "${jobs}"
cmake --install "${work}/build"

cmake -S "${root}/examples" -B "${work}/examples" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="${prefix}"
cmake --build "${work}/examples" -j "${jobs}"

# expect PATTERN COMMAND...: runs the command, shows its output, fails unless the output matches PATTERN.
expect() {
  local pattern="$1" output
  shift
  output="$("$@")" || { echo "check-library: failed: $*" >&2; exit 1; }
  echo "${output}"
  grep -Eq "${pattern}" <<<"${output}" || { echo "check-library: '$*' did not print /${pattern}/" >&2; exit 1; }
}
cd "${work}"
expect 'region 1: mirror of region' examples/detect_regions "${samples}/elephant.obj" "${samples}/elephant.tgf"
expect 'wrote test_animation.cg' examples/extract_skeleton "${samples}/test_animation.off" test_animation.cg
expect 'added [1-9]' examples/complete_hole "${samples}/elephant.obj" "${samples}/elephant.tgf" 100 0.04 completed.ply

python="$(command -v /usr/bin/python3 || command -v python3)"
expect 'regions: [0-9]+.*pair' env PYTHONPATH="${prefix}/lib/python3/dist-packages" "${python}" -c "
import symskel
points, normals, faces = symskel.read_cloud('${samples}/elephant.obj')
result = symskel.detect(points, symskel.read_skeleton('${samples}/elephant.tgf'))
print('module:', symskel.__file__)
print('regions:', len(result['regions']), [(r['id'], r['kind'], len(r['samples'])) for r in result['regions']])"
case "$(cd "${work}" && env PYTHONPATH="${prefix}/lib/python3/dist-packages" "${python}" -c 'import symskel; print(symskel.__file__)')" in
  "${prefix}"/*) ;;
  *) echo "check-library: python imported symskel from outside ${prefix}" >&2; exit 1 ;;
esac
echo "check-library: the installed package and the Python module work (${work})"
