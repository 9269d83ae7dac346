#!/usr/bin/env bash
# Issue 27's second goal against sombra's own cssv: on Sponza, the Conference room and the dragon at
# 1280x720, each per-sample method's shadow time over cssv's, measured in one process per scene,
# at most twice the same ratio in the thesis' Table 8.3 (bench/thesis_table_8_3.csv, RTX 2080 Ti,
# 1920x1080). Scenes, paths and lights are the thesis suite's (bench/suites/thesis.json). Prints
# one table row per scene and method: sombra's shadow ms, cssv's, the ratio, the thesis' ratio,
# the goal and whether it is met. Every JSON is kept in OUT.
#   bench/table_8_3_ratios.sh [SOMBRA]
# Environment: SCENES (sponza conference dragon), METHODS (ptsv,cptsv,dpsv,ofts: those of Table
# 8.3 with a CSSV ratio; dpm and mtsv, not in it, get their ratio without a goal), SIZE
# (1280x720), FRAMES (3), OUT (out/table_8_3_ratios), SOMBRA_SCENES (../shared/scenes).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sombra="${1:-$root/build/bin/sombra}"
scenes_dir="${SOMBRA_SCENES:-$root/../shared/scenes}"
methods="${METHODS:-ptsv,cptsv,dpsv,ofts}"
size="${SIZE:-1280x720}"
frames="${FRAMES:-3}"
out="${OUT:-$root/out/table_8_3_ratios}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" "$out"
chmod 700 "$XDG_RUNTIME_DIR"

scene_args() {
  case "$1" in
    sponza) echo "$scenes_dir/sponza-dabrovic/sponza.obj --flythrough $root/bench/suites/paths/sponza.keys --light 0,12,0 --fov 70" ;;
    conference) echo "$scenes_dir/conference/conference.obj --flythrough $root/bench/suites/paths/conference.keys --light 330,560,-190 --fov 70" ;;
    dragon) echo "$scenes_dir/stanford-dragon/dragon_vrip.ply --orbit --ground" ;;
    *) echo "unknown scene $1" >&2; exit 2 ;;
  esac
}

echo "| scene | method | shadow ms | cssv shadow ms | / cssv | thesis / CSSV | goal (2x thesis) | met |"
echo "|---|---|---|---|---|---|---|---|"
for scene in ${SCENES:-sponza conference dragon}; do
  load="$(cut -d' ' -f1-3 /proc/loadavg)"
  json="$out/$scene.json"
  # shellcheck disable=SC2046
  "$sombra" bench $(scene_args "$scene") --size "$size" --methods "cssv,$methods" --frames "$frames" --warmup 1 \
    --timing stages --no-exactness --json "$json" > /dev/null
  /usr/bin/python3 - "$json" "$root/bench/thesis_table_8_3.csv" "$scene" "$load" "$(cut -d' ' -f1-3 /proc/loadavg)" <<'PY'
import csv, json, sys
path, table, scene, before, after = sys.argv[1:]
thesis_scene = {"sponza": "Sponza", "conference": "Conference", "dragon": "Dragon"}[scene]
thesis = {row["label"]: float(row["ms"]) for row in csv.DictReader(open(table)) if row["scene"] == thesis_scene}
shadow = {c["label"]: c["stage_mean_ms"]["shadow"] for c in json.load(open(path))["configurations"]}
for label, ms in shadow.items():
    if label == "cssv":
        continue
    ratio = ms / shadow["cssv"]
    row = f"| {scene} (load {before} / {after}) | {label} | {ms:.1f} | {shadow['cssv']:.1f} | {ratio:.2f} | "
    if label not in thesis:  # dpm, mtsv: not in Table 8.3, so no goal
        print(row + "– | – | – |")
        continue
    goal = 2 * thesis[label] / thesis["cssv"]
    print(row + f"{thesis[label] / thesis['cssv']:.2f} | {goal:.2f} | {'met' if ratio <= goal else 'not met'} |")
PY
done
