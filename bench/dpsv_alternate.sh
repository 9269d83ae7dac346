#!/bin/sh
# dpsv's stage means (shadow, traversal, tree_build, ms per frame) and cssv's shadow time on the
# anchor command (../shared/anchor/README.md), for several sombra binaries alternating in one run:
#   bench/dpsv_alternate.sh ROUNDS BINARY...
# Run from a directory holding spheres.obj (/usr/bin/python3 ../shared/anchor/gen.py writes it);
# FLY overrides the flythrough. Keep the old binary in a copy to compare it with a new one.
set -eu
rounds=$1
shift
fly=${FLY:-$(cd "$(dirname "$0")/../../shared/anchor" && pwd)/fly.csv}
uptime
for round in $(seq "$rounds"); do
  for binary in "$@"; do
    "$binary" bench spheres.obj --methods dpsv,cssv --flythrough "$fly" --frames 10 --size 512x512 \
      --light 3,12,2,1 --no-exactness --json alternate.json >/dev/null 2>&1
    /usr/bin/python3 - "$round" "$binary" <<'PY'
import json, sys
c = {x["label"]: x["stage_mean_ms"] for x in json.load(open("alternate.json"))["configurations"]}
d = c["dpsv"]
print(f"round {sys.argv[1]} {sys.argv[2]}: dpsv shadow {d['shadow']:.1f} traversal {d['traversal']:.1f} "
      f"tree_build {d['tree_build']:.1f} frusta {d['frusta']:.1f}; cssv shadow {c['cssv']['shadow']:.1f}")
PY
  done
done
uptime
