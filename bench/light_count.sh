#!/usr/bin/env bash
# How each method's shadow time grows with the number of lights (the multiple-lights column of the
# thesis' Table 8.6, measured): `bench/light_count.sh SCENE X,Y,Z [SIZE] [METHODS] [FRAMES]` times
# METHODS (default: every method the device runs) along an orbit of FRAMES frames (default 5)
# with 1, 2, 4 and 8 point lights: the given one and copies of it turned about the vertical axis
# through the origin. Prints a Markdown table of the mean shadow-mask ms per frame (all lights) and
# its ratio to one light.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sombra="${SOMBRA:-$root/build/bin/sombra}"
scene="${1:?scene}"
light="${2:?light x,y,z}"
size="${3:-512x512}"
methods="${4:-$("$sombra" methods --runnable)}"
frames="${5:-5}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for n in 1 2 4 8; do
  /usr/bin/python3 - "$light" "$n" > "$tmp/lights$n.txt" <<'PY'
import math, sys
x, y, z = (float(v) for v in sys.argv[1].split(","))
n = int(sys.argv[2])
for i in range(n):
    a = 2 * math.pi * i / n
    print(f"{x * math.cos(a) - z * math.sin(a):.6g},{y:.6g},{x * math.sin(a) + z * math.cos(a):.6g},1")
PY
  "$sombra" bench "$scene" --methods "$methods" --lights "$tmp/lights$n.txt" --orbit --frames "$frames" \
    --size "$size" --no-exactness --csv "$tmp/bench$n.csv" > /dev/null
done
echo "device: $(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["device"])' "$tmp/bench1.json"), $scene, $size, $frames frames"
echo
/usr/bin/python3 - "$tmp" <<'PY'
import json, sys
runs = {n: {c["label"]: c for c in json.load(open(f"{sys.argv[1]}/bench{n}.json"))["configurations"]} for n in (1, 2, 4, 8)}
print("| method | 1 light | 2 lights | 4 lights | 8 lights | 8 lights / 1 |")
print("|---|---|---|---|---|---|")
for method in runs[1]:
    ms = [runs[n][method]["shadow_ms"]["mean"] for n in (1, 2, 4, 8)]
    ratio = f"{ms[3] / ms[0]:.1f}" if ms[0] > 0 else ""
    print(f"| {method} | " + " | ".join(f"{v:.1f}" for v in ms) + f" | {ratio} |")
PY
