#!/usr/bin/env bash
# ptsv against cptsv (issue 27: cptsv faster than ptsv at 1920x1080 and above), several sombra
# binaries alternating in one run so that load drifts hit each alike: per round, scene, size and
# binary the load average before the run and each method's mean shadow and traversal time (ms per
# frame), then, once per binary, scene and size, the work counters' means per frame (a separate run
# with --work-counters, whose times are not the methods').
#   bench/cptsv_alternate.sh OLD_SOMBRA NEW_SOMBRA...
# Scenes: the anchor's (../shared/anchor: spheres.obj, fly.csv, light 3,12,2,1) and Sponza (its
# bench path bench/suites/paths/sponza.keys, light 0,12,0, fov 70).
# Environment: SCENES (anchor sponza), SIZES (512x512 1920x1080), ROUNDS (2), FRAMES (3),
# METHODS (ptsv,cptsv), COUNTERS (1: the counter runs; 0: none), OUT (out/cptsv_alternate).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 1 ] || { echo "usage: $0 SOMBRA..." >&2; exit 2; }
methods="${METHODS:-ptsv,cptsv}"
rounds="${ROUNDS:-2}"
frames="${FRAMES:-3}"
out="${OUT:-$root/out/cptsv_alternate}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" "$out"
chmod 700 "$XDG_RUNTIME_DIR"
(cd "$out" && /usr/bin/python3 "$root/../shared/anchor/gen.py" > /dev/null)

scene_args() {
  case "$1" in
    anchor) echo "$out/spheres.obj --flythrough $root/../shared/anchor/fly.csv --light 3,12,2,1" ;;
    sponza) echo "$root/../shared/scenes/sponza-dabrovic/sponza.obj --flythrough $root/bench/suites/paths/sponza.keys --light 0,12,0 --fov 70" ;;
    *) echo "unknown scene $1" >&2; exit 2 ;;
  esac
}

for round in $(seq "$rounds"); do
  for scene in ${SCENES:-anchor sponza}; do
    for size in ${SIZES:-512x512 1920x1080}; do
      index=0
      for binary in "$@"; do
        index=$((index + 1))
        load="$(cut -d' ' -f1-3 /proc/loadavg)"
        json="$out/${scene}_${size}_binary${index}_round$round.json"
        # shellcheck disable=SC2046
        "$binary" bench $(scene_args "$scene") --size "$size" --methods "$methods" --frames "$frames" --no-exactness \
          --csv "${json%.json}.csv" --json "$json" > /dev/null
        /usr/bin/python3 - "$json" "$binary" "$round" "$load" "$scene" "$size" <<'PY'
import json, sys
path, binary, round_, load, scene, size = sys.argv[1:]
stages = {c["label"]: c["stage_mean_ms"] for c in json.load(open(path))["configurations"]}
print(f"round {round_} {scene} {size} {binary} (load {load}): " +
      "; ".join(f"{label} shadow {s['shadow']:.1f} traversal {s['traversal']:.1f} hierarchy {s['hierarchy']:.1f}"
                for label, s in stages.items()))
PY
      done
    done
  done
done

[ "${COUNTERS:-1}" = 1 ] || exit 0
for scene in ${SCENES:-anchor sponza}; do
  for size in ${SIZES:-512x512 1920x1080}; do
    index=0
    for binary in "$@"; do
      index=$((index + 1))
      csv="$out/${scene}_${size}_binary${index}_counters.csv"
      # shellcheck disable=SC2046
      "$binary" bench $(scene_args "$scene") --size "$size" --methods "$methods" --frames "$frames" --no-exactness \
        --work-counters --csv "$csv" --json "${csv%.csv}.json" > /dev/null
      echo "counters $scene $size $binary (means per frame):"
      /usr/bin/python3 - "$csv" <<'PY'
import collections, csv, sys
sums, frames = collections.defaultdict(float), collections.defaultdict(set)
for row in csv.DictReader(open(sys.argv[1])):
    if row["unit"] == "count" and "ptsv_" in row["quantity"]:
        sums[(row["label"], row["quantity"])] += float(row["value"])
        frames[(row["label"], row["quantity"])].add(row["frame"])
for (label, quantity), total in sorted(sums.items()):
    print(f"  {label} {quantity} {total / len(frames[(label, quantity)]):.0f}")
PY
    done
  done
done
