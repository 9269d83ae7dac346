#!/usr/bin/env bash
# Issue 28's goal 2 as CPU time, which load disturbs far less than wall time: lavapipe runs every
# stage on the host's threads, so `perf record` (cpu-clock, user space, every thread of the
# process) of the anchor at 512x512 (../shared/anchor, cssv's command, timed stage by stage)
# gives the CPU ms per frame of each thread name (the queue thread: vertex shading, set-up,
# binning, slow clears; llvmpipe-N: fragment shading; the compute threads), less a short run's
# (set-up, shader compiles), over the frames between. Each configuration is LABEL and a command
# (a sombra binary and its bench options, word-split); the configurations alternate round by round.
#   bench/fixed_cost_threads.sh old "/tmp/base-2384e1f/sombra" new "build/bin/sombra --shading-group fragment"
# Environment: METHODS (cssv), ROUNDS (2), FRAMES (10), REPEAT (10: renders of every frame, so
# FRAMES x REPEAT frames against FRAMES x 1), OUT (out/fixed_cost_threads).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 2 ] && [ $(($# % 2)) -eq 0 ] || { echo "usage: $0 LABEL COMMAND [LABEL COMMAND]..." >&2; exit 2; }
anchor="$root/../shared/anchor"
methods="${METHODS:-cssv}"
rounds="${ROUNDS:-2}"
frames="${FRAMES:-10}"
repeat="${REPEAT:-10}"
out="${OUT:-$root/out/fixed_cost_threads}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" "$out"
chmod 700 "$XDG_RUNTIME_DIR"
(cd "$out" && /usr/bin/python3 "$anchor/gen.py" > /dev/null)
labels=()
commands=()
while [ $# -gt 0 ]; do labels+=("$1"); commands+=("$2"); shift 2; done
for round in $(seq "$rounds"); do
  for i in "${!labels[@]}"; do
    label=${labels[$i]}
    # shellcheck disable=SC2206
    command=(${commands[$i]})
    load="$(cut -d' ' -f1-3 /proc/loadavg)"
    for r in 1 "$repeat"; do
      perf record -q -e cpu-clock:u -F 4000 -o "$out/${label}_${round}_$r.data" -- \
        "${command[0]}" bench "$out/spheres.obj" "${command[@]:1}" --methods "$methods" --flythrough "$anchor/fly.csv" \
        --frames "$frames" --repeat "$r" --warmup 0 --timing stages --size 512x512 --light 3,12,2,1 \
        --no-exactness --json "$out/${label}_${round}_$r.json" > /dev/null 2>&1
      perf report -i "$out/${label}_${round}_$r.data" --stdio --sort comm -F period,comm -t $'\t' 2> /dev/null |
        grep -v '^#' | grep -v '^$' > "$out/${label}_${round}_$r.txt"
    done
    /usr/bin/python3 - "$out/${label}_${round}" "$repeat" "$frames" "$label" "$round" "$load" <<'PY'
import re, sys
prefix, repeat, frames, label, round_, load = sys.argv[1:]
def threads(r):
    ms = {}
    for line in open(f"{prefix}_{r}.txt"):
        period, comm = line.rstrip("\n").split("\t")[:2]
        name = re.sub(r"\d+$", "N", comm.strip())
        ms[name] = ms.get(name, 0.0) + int(period) / 1e6
    return ms
short, long_ = threads(1), threads(repeat)
extra = int(frames) * (int(repeat) - 1)
per = {k: (long_.get(k, 0.0) - short.get(k, 0.0)) / extra for k in set(short) | set(long_)}
parts = ", ".join(f"{k} {v:.2f}" for k, v in sorted(per.items(), key=lambda kv: -kv[1]) if abs(v) >= 0.05)
print(f"round {round_} {label} (load {load}): CPU ms per frame {sum(per.values()):.2f}: {parts}")
PY
  done
done
