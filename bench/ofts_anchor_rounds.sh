#!/usr/bin/env bash
# ofts against cssv on the anchor command (../shared/anchor/README.md; issue 27's goal: ofts' shadow
# at most 3x cssv's), two builds alternating in one run: per round and binary the mean shadow ms per
# frame (stage_mean_ms.shadow) of cssv and ofts and their ratio, the load average before each run.
# Usage: bench/ofts_anchor_rounds.sh BEFORE_SOMBRA AFTER_SOMBRA. Environment: ROUNDS (3), FRAMES
# (10), ANCHOR (default ../shared/anchor), OUT (out/ofts_anchor_rounds; every JSON is kept there).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
before="$1"
after="$2"
anchor="${ANCHOR:-$root/../shared/anchor}"
rounds="${ROUNDS:-3}"
frames="${FRAMES:-10}"
out="${OUT:-$root/out/ofts_anchor_rounds}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" "$out"
chmod 700 "$XDG_RUNTIME_DIR"
(cd "$out" && /usr/bin/python3 "$anchor/gen.py" > /dev/null)
for round in $(seq "$rounds"); do
  for build in before after; do
    binary="$before"
    [ "$build" = after ] && binary="$after"
    load="$(cut -d' ' -f1-3 /proc/loadavg)"
    json="$out/${build}_$round.json"
    "$binary" bench "$out/spheres.obj" --methods cssv,ofts --flythrough "$anchor/fly.csv" --frames "$frames" \
      --size 512x512 --light 3,12,2,1 --no-exactness --json "$json" > /dev/null
    /usr/bin/python3 - "$json" "$build" "$round" "$load" <<'PY'
import json, sys
path, build, round_, load = sys.argv[1:]
shadow = {c["method"]: c["stage_mean_ms"]["shadow"] for c in json.load(open(path))["configurations"]}
print(f"round {round_} {build:6s} load {load}: cssv {shadow['cssv']:.2f} ms, ofts {shadow['ofts']:.2f} ms, "
      f"ofts / cssv {shadow['ofts'] / shadow['cssv']:.2f}")
PY
  done
done
