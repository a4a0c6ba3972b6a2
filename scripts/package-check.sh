#!/usr/bin/env bash
# Builds the Debian package (installer/packaging.cmake), checks what it declares and contains, unpacks it with
# `dpkg-deb -x` into a temporary root and runs what it installed from there: `symskel --version`, a detection on
# the bundled elephant, `symskel-studio --version`, the studio's Simplified Chinese translation and a scripted
# studio run on the bundled elephant. Fails on the first error; the package stays in the build folder.
#   scripts/package-check.sh
# Environment: SYMSKEL_BUILD_DIR, SYMSKEL_BUILD_TYPE, SYMSKEL_CMAKE_ARGS as for scripts/build.sh.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SYMSKEL_BUILD_DIR="$(realpath -m "${SYMSKEL_BUILD_DIR:-${root}/build}")"
export SYMSKEL_BUILD_DIR
build_dir="${SYMSKEL_BUILD_DIR}"

say() { printf 'package-check: %s\n' "$*"; }
die() { printf 'package-check: error: %s\n' "$*" >&2; exit 1; }
# Qt wants a private runtime folder; a root shell in a container often has none (Qt then warns on every start).
if [[ -z "${XDG_RUNTIME_DIR:-}" ]]; then
  export XDG_RUNTIME_DIR="/tmp/runtime-$(id -u)"
  mkdir -p -m 700 "${XDG_RUNTIME_DIR}"
fi

# Everything: the package installs the libraries and the Python module as well as the two executables.
"${root}/scripts/build.sh"
version="$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "${build_dir}/CMakeCache.txt")"
[[ -n "${version}" ]] || die "no CMAKE_PROJECT_VERSION in ${build_dir}/CMakeCache.txt"
rm -f "${build_dir}"/symskel_*.deb
(cd "${build_dir}" && cpack -G DEB)
debs=("${build_dir}"/symskel_"${version}"_*.deb)
[[ -f "${debs[0]}" ]] || die "cpack made no ${build_dir}/symskel_${version}_*.deb"
deb="${debs[0]}"
say "built ${deb}"

work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

# What the package declares: its name, version and the runtime libraries of both executables.
dpkg-deb -I "${deb}"
depends="$(dpkg-deb -f "${deb}" Depends)"
[[ "$(dpkg-deb -f "${deb}" Package)" == symskel ]] || die "the package is not named symskel"
[[ "$(dpkg-deb -f "${deb}" Version)" == "${version}" ]] || die "the package version is not ${version}"
for library in libqt6widgets6 libqt6openglwidgets6 libqt6svg6 libvtk9 libgomp1 zlib1g libstdc++6; do
  [[ "${depends}" == *"${library}"* ]] || die "Depends does not name ${library}: ${depends}"
done

# What it contains.
dpkg-deb -c "${deb}" | awk '{print $NF}' | sed 's|^\./|/|' >"${work}/files"
for file in /usr/bin/symskel /usr/bin/symskel-studio /usr/share/symskel/translations/symskel_zh_CN.qm \
  /usr/share/symskel/samples/elephant.obj /usr/share/symskel/samples/elephant.tgf \
  /usr/share/symskel/samples/test_animation.off /usr/share/symskel/samples/test_animation.skeleton \
  /usr/share/symskel/samples/README.md /usr/share/applications/symskel-studio.desktop \
  /usr/share/icons/hicolor/scalable/apps/symskel-studio.svg /usr/share/mime/packages/symskel.xml \
  /usr/include/symskel/core/pipeline.h /usr/include/symskel/io/cloud_io.h /usr/lib/libsymskel_core.a \
  /usr/lib/libsymskel_io.a /usr/lib/cmake/SymSkel/SymSkelConfig.cmake /usr/lib/cmake/SymSkel/SymSkelTargets.cmake \
  /usr/lib/python3/dist-packages/symskel/__init__.py; do
  grep -qx "${file}" "${work}/files" || die "the package does not contain ${file}"
done

# Unpack it into a temporary root, away from the source and build trees, and run it from there.
dpkg-deb -x "${deb}" "${work}/root"
prefix="${work}/root/usr"

# The desktop entry is valid and names the installed program and icon.
command -v desktop-file-validate >/dev/null || die "desktop-file-validate not found (run installer/setup.sh)"
entry="${prefix}/share/applications/symskel-studio.desktop"
desktop-file-validate "${entry}"
[[ -x "${prefix}/bin/$(sed -n 's/^Exec=\([^ ]*\).*/\1/p' "${entry}")" ]] || die "${entry##*/}: Exec= is not installed"
[[ -f "${prefix}/share/icons/hicolor/scalable/apps/$(sed -n 's/^Icon=//p' "${entry}").svg" ]] ||
  die "${entry##*/}: Icon= is not installed"

# SymSkel's libraries are linked statically: the executables need only the system's (no LD_LIBRARY_PATH).
for program in symskel symskel-studio; do
  if ldd "${prefix}/bin/${program}" | grep -E "not found|${build_dir}|${root}"; then
    die "${program} needs a library that is not installed"
  fi
done
# The static libraries keep their symbols (CPACK_STRIP_FILES must not strip them) and the Python module imports.
grep -q detectSymmetry <(nm "${prefix}/lib/libsymskel_core.a") || die "libsymskel_core.a has no detectSymmetry symbol"
cd "${work}"
PYTHONPATH="${prefix}/lib/python3/dist-packages" /usr/bin/python3 -c "
import symskel
points, _, _ = symskel.read_cloud('${prefix}/share/symskel/samples/elephant.obj')
result = symskel.detect(points, symskel.read_skeleton('${prefix}/share/symskel/samples/elephant.tgf'))
print('python: the installed module found', len(result['regions']), 'regions')" || die "the installed Python module failed"

"${prefix}/bin/symskel" --version | tee "${work}/version.txt"
grep -Eq "^symskel ${version//./\\.} \\(git ([0-9a-f]{7,}(-dirty)?|unknown)\\)$" <(head -1 "${work}/version.txt") ||
  die "symskel --version does not start with 'symskel ${version} (git REVISION)'"
grep -q "Graphical Models 75(4), 2013" "${work}/version.txt" || die "symskel --version does not name the paper"

samples="${prefix}/share/symskel/samples"
"${prefix}/bin/symskel" detect --cloud "${samples}/elephant.obj" --skeleton "${samples}/elephant.tgf" \
  --out "${work}/elephant.result.json" --labels "${work}/elephant.labels.ply"
grep -q '"format": *"symskel-result"' "${work}/elephant.result.json" || die "detect wrote no result JSON"
[[ "$(head -c 3 "${work}/elephant.labels.ply")" == ply ]] || die "detect wrote no labelled PLY"

# The studio: its version, and its translation found in <prefix>/share/symskel/translations (the same lookup,
# gui/data_folders.h, finds the samples of File ▸ Samples). Both end before a window opens: no display needed.
QT_QPA_PLATFORM=offscreen "${prefix}/bin/symskel-studio" --version | tee "${work}/studio-version.txt"
grep -q "${version} (git " "${work}/studio-version.txt" || die "symskel-studio --version does not give ${version}"
status=0
QT_QPA_PLATFORM=offscreen "${prefix}/bin/symskel-studio" --lang zh_CN --cloud "${work}/missing.ply" --quit \
  2>"${work}/studio-zh.txt" || status=$?
cat "${work}/studio-zh.txt"
[[ ${status} -eq 2 ]] || die "symskel-studio --cloud MISSING exited with ${status}, not 2"
grep -q "文件不存在" "${work}/studio-zh.txt" || die "symskel-studio --lang zh_CN did not load its installed translation"

# A scripted run on the installed sample: the studio's libraries, VTK and OpenGL work from the package.
studio=("${prefix}/bin/symskel-studio" --cloud "${samples}/elephant.obj" --skeleton "${samples}/elephant.tgf" --run
        --screenshot "${work}/studio.png" --size 1280x800 --quit)
if [[ -z "${DISPLAY:-}" ]] && command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 1280x800x24 -noreset" "${studio[@]}"
else
  "${studio[@]}"
fi
[[ -s "${work}/studio.png" ]] || die "the studio saved no screenshot"

say "passed: ${deb##*/} installs and runs symskel ${version} and symskel-studio"
