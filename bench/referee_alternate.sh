#!/usr/bin/env bash
# Several reference_bench binaries alternating in one run on the referee section's benchmarks
# (bench/performance.sh: shadowRays and refereeMask on spheres_8x8 and the dragon, 1920x1080), so
# that load drifts hit each alike: per round and binary, the load average before the run, the CPU
# ms of Embree's shadow rays and of the referee, and their ratio (the goal is under 3).
#   bench/referee_alternate.sh OLD_REFERENCE_BENCH NEW_REFERENCE_BENCH...   # keep the old in a copy
# Environment: ROUNDS (3), REPETITIONS (3, medians of each), OUT (out/referee_alternate).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 1 ] || { echo "usage: $0 REFERENCE_BENCH..." >&2; exit 2; }
rounds="${ROUNDS:-3}"
repetitions="${REPETITIONS:-3}"
out="${OUT:-$root/out/referee_alternate}"
mkdir -p "$out"
for round in $(seq "$rounds"); do
  index=0
  for binary in "$@"; do
    index=$((index + 1))
    load="$(cut -d' ' -f1-3 /proc/loadavg)"
    json="$out/binary${index}_round$round.json"
    "$binary" --benchmark_filter='shadowRays|refereeMask' --benchmark_repetitions="$repetitions" \
      --benchmark_report_aggregates_only=true --benchmark_format=json > "$json"
    /usr/bin/python3 - "$json" "$binary" "$round" "$load" <<'PY'
import json, sys
path, binary, round_, load = sys.argv[1:]
rows = {}
for b in json.load(open(path))["benchmarks"]:
    if b.get("aggregate_name") == "median":
        kind, scene = b["run_name"].split("/")[:2]
        rows.setdefault(scene, {})[kind] = b["cpu_time"]
for scene, r in rows.items():
    e, x = r["shadowRays"], r["refereeMask"]
    print(f"round {round_} load {load} {binary} {scene}: Embree {e:.1f} ms, referee {x:.1f} ms, {x / e:.2f}x")
PY
  done
done
