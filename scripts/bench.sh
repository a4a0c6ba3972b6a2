#!/usr/bin/env bash
# The benchmarks, printing their figures: `symskel bench --quick` (time and memory per stage, the dense reference,
# extraction, the stage cache), then the studio's slider-to-picture latency (`symskel-studio --bench-tuning`) on the
# bundled elephant, on a 1M-point cloud sampled from the elephant's faces, and, where ../shared/data is beside the
# checkout, on a 5K-vertex TOSCA shape (david0) and the 43K-vertex armadillo (skeletons extracted); and `symskel
# detect` on a 10M-point cloud sampled from the elephant's faces, with its skeleton and without (time, peak memory).
# Environment: SYMSKEL_BUILD_DIR as for scripts/build.sh; SYMSKEL_DATA for the shared data folder.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ -z "${XDG_RUNTIME_DIR:-}" ]]; then
  export XDG_RUNTIME_DIR="/tmp/runtime-$(id -u)"
  mkdir -p -m 700 "${XDG_RUNTIME_DIR}"
fi
SYMSKEL_BUILD_DIR="$(realpath -m "${SYMSKEL_BUILD_DIR:-${root}/build}")"
export SYMSKEL_BUILD_DIR
data="${SYMSKEL_DATA:-${root}/../shared/data}"

"${root}/scripts/build.sh" symskel symskel-studio
cd "${root}"
"${SYMSKEL_BUILD_DIR}/cli/symskel" bench --quick

scratch="$(mktemp -d)"
trap 'rm -rf "${scratch}"' EXIT
# Clouds on the elephant's surface (area-weighted, fixed seed, drawn 1M points at a time), binary PLY of floats:
# 1M points for the studio, 10M for the CLI.
cloud_on_elephant() {
  /usr/bin/python3 - "$1" "$2" <<'EOF'
import sys
import numpy as np
vertices, faces = [], []
for line in open("resources/samples/elephant.obj"):
    if line.startswith("v "):
        vertices.append([float(x) for x in line.split()[1:4]])
    elif line.startswith("f "):
        faces.append([int(x.split("/")[0]) - 1 for x in line.split()[1:4]])
v, f = np.array(vertices), np.array(faces)
a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
area = np.linalg.norm(np.cross(b - a, c - a), axis=1)
rng = np.random.default_rng(1)
n = int(sys.argv[2])
with open(sys.argv[1], "wb") as out:
    out.write(f"ply\nformat binary_little_endian 1.0\nelement vertex {n}\nproperty float x\nproperty float y\n"
              f"property float z\nend_header\n".encode())
    for start in range(0, n, 1_000_000):
        m = min(1_000_000, n - start)
        pick = rng.choice(len(f), size=m, p=area / area.sum())
        r1, r2 = np.sqrt(rng.random(m)), rng.random(m)
        points = (1 - r1)[:, None] * a[pick] + (r1 * (1 - r2))[:, None] * b[pick] + (r1 * r2)[:, None] * c[pick]
        out.write(points.astype("<f4").tobytes())
EOF
}
cloud_on_elephant "${scratch}/elephant1m.ply" 1000000

# The CLI on 10M points: with the elephant's skeleton (and the labelled PLY of every point), and without one.
cloud_on_elephant "${scratch}/elephant10m.ply" 10000000
for skeleton in resources/samples/elephant.tgf ""; do
  label="${skeleton:-skeleton extracted}"
  label="${label##*/}"
  rm -f "${scratch}/r.json" "${scratch}/l.ply"
  /usr/bin/time -f "%e s wall, %M KB peak" "${SYMSKEL_BUILD_DIR}/cli/symskel" detect \
    --cloud "${scratch}/elephant10m.ply" ${skeleton:+--skeleton "${skeleton}"} --out "${scratch}/r.json" \
    --labels "${scratch}/l.ply" 2>&1 | grep -E '^(time|skeleton|candidates) |wall' |
    sed "s|^|10M points, ${label}: |"
done
rm -f "${scratch}/elephant10m.ply" "${scratch}/r.json" "${scratch}/l.ply"

studio() {
  local command=("${SYMSKEL_BUILD_DIR}/gui/symskel-studio" "$@" --run --size 1600x1000 --quit)
  if [[ -z "${DISPLAY:-}" ]] && command -v xvfb-run >/dev/null; then
    xvfb-run -a -s "-screen 0 1600x1000x24 -noreset" "${command[@]}"
  else
    "${command[@]}"
  fi
}
elephant=(--cloud resources/samples/elephant.obj --skeleton resources/samples/elephant.tgf)
# A filter threshold reruns every stage after the filters; the cluster bound only the spectral stage and the regions.
studio "${elephant[@]}" --bench-tuning similarity.threshold:0.02:0.2:10
studio "${elephant[@]}" --bench-tuning spectral.max_clusters:8:16:5
studio --cloud "${scratch}/elephant1m.ply" --skeleton resources/samples/elephant.tgf \
  --bench-tuning similarity.threshold:0.02:0.2:5
if [[ -d "${data}" ]]; then
  studio --cloud "${data}/tosca_sym/david0.off" --bench-tuning similarity.threshold:0.02:0.2:10
  studio --cloud "${data}/meshes/armadillo.obj" --bench-tuning similarity.threshold:0.02:0.2:10
else
  echo "bench.sh: ${data} not found: the TOSCA shape and the armadillo are left out"
fi
