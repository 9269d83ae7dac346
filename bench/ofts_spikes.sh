#!/usr/bin/env bash
# ofts' frame-time spikes (issue 27: no frame of the Sponza and hairball flythroughs at 2048x2048
# takes more than 3x the path's median), on ofts' default settings: per scene, the per-frame
# shadow ms (the method's own stages), their median and max, and max / median.
#   bench/ofts_spikes.sh [SOMBRA...]          # several binaries alternate, scene by scene
# Environment: FRAMES (30; fewer where a frame is slow), SIZE (2048x2048), HAIRBALL (hairball:100,
# a procedural tangle: the thesis' Hairball is not among ../shared/scenes), OUT (out/ofts_spikes).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 1 ] || set -- "$root/build/bin/sombra"
frames="${FRAMES:-30}"
size="${SIZE:-2048x2048}"
out="${OUT:-$root/out/ofts_spikes}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" "$out"
chmod 700 "$XDG_RUNTIME_DIR"
sponza=("$root/../shared/scenes/sponza-dabrovic/sponza.obj" --flythrough "$root/bench/suites/paths/sponza.keys"
        --light 0,12,0 --fov 70)
hairball=("${HAIRBALL:-hairball:100}" --orbit)
for scene in sponza hairball; do
  index=0
  for binary in "$@"; do
    index=$((index + 1))
    load="$(cut -d' ' -f1-3 /proc/loadavg)"
    csv="$out/${scene}_binary$index.csv"
    declare -n run="$scene"
    "$binary" bench "${run[@]}" --methods ofts --frames "$frames" --size "$size" --no-exactness --timing stages \
      --csv "$csv" > /dev/null
    /usr/bin/python3 - "$csv" "$scene" "$binary" "$load" <<'PY'
import csv, statistics, sys
path, scene, binary, load = sys.argv[1:]
shadow = [float(r["value"]) for r in csv.DictReader(open(path)) if r["quantity"] == "shadow"]
median = statistics.median(shadow)
print(f"{scene} {binary} (load {load}): {len(shadow)} frames, shadow median {median:.1f} ms, "
      f"max {max(shadow):.1f} ms (frame {shadow.index(max(shadow))}), max / median {max(shadow) / median:.2f}")
PY
  done
done
