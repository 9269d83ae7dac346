#!/usr/bin/env bash
# The anchor flythrough (/work/shared/anchor/README.md) for the segment-test family and rt, two
# builds side by side: `bench/segment_exact_speed.sh BEFORE AFTER [ROUNDS] [METHODS]` runs BEFORE's
# and AFTER's sombra (paths to the binaries) alternately, ROUNDS times (default 3), each on
# `bench spheres.obj --methods METHODS --flythrough fly.csv --frames 10 --size 512x512 --light
# 3,12,2,1` (METHODS default ptsv,cptsv,mtsv,dpsv,dpm,ofts,rt), and prints a Markdown table of each
# method's mean ms per frame (stage_mean_ms.total / .shadow) per round, and the load average
# before each run. spheres.obj is made from the anchor's gen.py in a temporary directory.
set -euo pipefail
before="${1:?sombra binary before}"
after="${2:?sombra binary after}"
rounds="${3:-3}"
methods="${4:-ptsv,cptsv,mtsv,dpsv,dpm,ofts,rt}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
anchor="${ANCHOR:-$root/../shared/anchor}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && /usr/bin/python3 "$anchor/gen.py" > /dev/null)
for round in $(seq 1 "$rounds"); do
  for build in before after; do
    binary="$before"
    [ "$build" = after ] && binary="$after"
    echo "round $round $build: load $(cut -d' ' -f1-3 /proc/loadavg)" >&2
    "$binary" bench "$tmp/spheres.obj" --methods "$methods" --flythrough "$anchor/fly.csv" --frames 10 \
      --size 512x512 --light 3,12,2,1 --no-exactness --csv "$tmp/$build$round.csv" > /dev/null
  done
done
/usr/bin/python3 - "$tmp" "$rounds" <<'PY'
import json, sys
tmp, rounds = sys.argv[1], int(sys.argv[2])
runs = {(b, r): {c["label"]: c for c in json.load(open(f"{tmp}/{b}{r}.json"))["configurations"]}
        for b in ("before", "after") for r in range(1, rounds + 1)}
print("| method | " + " | ".join(f"round {r} before | round {r} after" for r in range(1, rounds + 1)) + " |")
print("|---|" + "---|---|" * rounds)
for method in runs[("before", 1)]:
    cells = []
    for r in range(1, rounds + 1):
        for b in ("before", "after"):
            s = runs[(b, r)][method]["stage_mean_ms"]
            cells.append(f"{s['total']:.1f} / {s['shadow']:.1f}")
    print(f"| {method} | " + " | ".join(cells) + " |")
PY
