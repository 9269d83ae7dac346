#!/usr/bin/env bash
# Several sombra binaries alternating on the anchor command (../shared/anchor/README.md), each
# timed in CPU seconds rather than by the GPU's clock: lavapipe runs the shaders on the host's
# cores, so the process's user + sys time of FRAMES frames less that of one frame (the set-up,
# shader compiles and the first frame cancel out) is the methods' work, which other processes on
# the machine slow far less than they stretch wall times. Per round and binary: the load average,
# that CPU time, and the stage means (ms per frame) of the FRAMES-frame run.
#   bench/anchor_cpu_alternate.sh OLD_SOMBRA NEW_SOMBRA...      # keep the old binary in a copy
# Run each binary once before (or drop round 1): a binary's first run compiles its shaders into
# the driver's cache. Environment: METHODS (dpsv), ROUNDS (3), FRAMES (10), ANCHOR
# (../shared/anchor), OUT (out/anchor_cpu_alternate), EXTRA (more bench options, word-split).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 1 ] || { echo "usage: $0 SOMBRA..." >&2; exit 2; }
methods="${METHODS:-dpsv}"
anchor="${ANCHOR:-$root/../shared/anchor}"
rounds="${ROUNDS:-3}"
frames="${FRAMES:-10}"
out="${OUT:-$root/out/anchor_cpu_alternate}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" "$out"
chmod 700 "$XDG_RUNTIME_DIR"
(cd "$out" && /usr/bin/python3 "$anchor/gen.py" > /dev/null)
# shellcheck disable=SC2206
extra=(${EXTRA:-})
for round in $(seq "$rounds"); do
  index=0
  for binary in "$@"; do
    index=$((index + 1))
    load="$(cut -d' ' -f1-3 /proc/loadavg)"
    for count in 1 "$frames"; do
      /usr/bin/time -f "%U %S" -o "$out/cpu_binary${index}_round${round}_$count.txt" \
        "$binary" bench "$out/spheres.obj" --flythrough "$anchor/fly.csv" --size 512x512 --light 3,12,2,1 \
        --methods "$methods" --frames "$count" --no-exactness "${extra[@]}" \
        --json "$out/cpu_binary${index}_round${round}_$count.json" > /dev/null
    done
    /usr/bin/python3 - "$out/cpu_binary${index}_round${round}" "$frames" "$binary" "$round" "$load" <<'PY'
import json, sys
prefix, frames, binary, round_, load = sys.argv[1:]
cpu = {n: sum(map(float, open(f"{prefix}_{n}.txt").read().split())) for n in ("1", frames)}
stages = {c["label"]: c["stage_mean_ms"] for c in json.load(open(f"{prefix}_{frames}.json"))["configurations"]}
print(f"round {round_} {binary} (load {load}): CPU s of frames 2..{frames}: {cpu[frames] - cpu['1']:.2f}")
for label, s in stages.items():
    print(f"  {label}: " + ", ".join(f"{k} {v:.2f}" for k, v in sorted(s.items())))
PY
  done
done
