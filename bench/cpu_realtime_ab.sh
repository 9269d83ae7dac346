#!/usr/bin/env bash
# Before/after for rt-cpu in real time (issue 32): two cpu_realtime_bench binaries run in turn,
# ROUNDS times each (default 3), and per figure the least of their rounds' best-of-3, in
# milliseconds of process CPU time (both cores together: the figure a loaded machine disturbs
# least) and of wall-clock time, with the load average before and after.
#   bench/cpu_realtime_ab.sh BEFORE_BINARY AFTER_BINARY [REGEX]
# REGEX filters the figures (default: the tile tracer's and the shading, all three scenes).
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 BEFORE_BINARY AFTER_BINARY [REGEX]" >&2; exit 1; }
before=$1 after=$2 filter=${3:-'/(gbuffer/tiles|shadow/tiles|shading|frame/tiles)/'}
rounds=${ROUNDS:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq "$rounds"); do
  for side in before after; do
    binary=$before; [ "$side" = after ] && binary=$after
    "$binary" --benchmark_filter="$filter" --benchmark_format=json --benchmark_out="$out/$side.$r.json" \
      --benchmark_out_format=json > /dev/null
  done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/python3 - "$out" "$rounds" <<'PY'
import glob, json, re, sys
best = {}
for path in glob.glob(sys.argv[1] + "/*.json"):
    side = path.rsplit("/", 1)[1].split(".")[0]
    for b in json.load(open(path))["benchmarks"]:
        if b.get("aggregate_name") != "min":
            continue
        name = re.sub(r"/iterations:.*", "", b["run_name"])
        cpu, wall = best.get((name, side), (float("inf"), float("inf")))
        best[(name, side)] = (min(cpu, b["cpu_time"]), min(wall, b["real_time"]))
print(f"{'figure':32} {'before cpu':>11} {'after cpu':>10} {'ratio':>6} {'before wall':>12} {'after wall':>11}")
for name in sorted({n for n, _ in best}, key=lambda n: (n.split("/")[0], n)):
    (bc, bw), (ac, aw) = best.get((name, "before"), (0, 0)), best.get((name, "after"), (0, 0))
    print(f"{name:32} {bc:11.1f} {ac:10.1f} {ac / bc if bc else 0:6.2f} {bw:12.1f} {aw:11.1f}")
PY
