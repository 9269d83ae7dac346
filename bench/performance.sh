#!/usr/bin/env bash
# Regenerates the figures of docs/PERFORMANCE.md: runs each section's commands (the ones printed
# above its table in the doc) and rewrites the table between the section's markers
# "<!-- performance.sh: NAME -->" and "<!-- /performance.sh: NAME -->", with the date, commit,
# device and the load average before and after. Run it on an idle machine; every figure is then
# from one run of this script.
#
#   bench/performance.sh                      # every section
#   SECTIONS="anchor lights" bench/performance.sh
#
# Sections: cpu (the Google Benchmark programs: adjacency, import, silhouette, exact CPU shadows,
# HSSV octree), anchor (every method on the anchor scene of ../shared/anchor, ROUNDS rounds
# alternating), sponza (every method on Sponza at 1280x720 with the light inside), lights (shadow
# time against 1, 2, 4, 8 lights, bench/light_count.sh), quality (Table 4.3 on the default
# scene), goals (bench/speed_goals.sh, issue 13's levers on and off), realtime (rt-cpu's CPU frame
# at 1920x1080 on Sponza, the dragon and the Conference room, bench/cpu_realtime.sh), referee
# (the exact referee's mask against Embree's shadow rays on the same G-buffers, reference_bench),
# counters (the per-sample methods' work counters on the anchor scene, bench/work_counters.py:
# every counter into COUNTERS_DOC, the rows that state a bound into DOC).
# Environment: SOMBRA (the binary, default build/bin/sombra; the benchmark programs beside it),
# SOMBRA_SCENES (default ../shared/scenes), ANCHOR (default ../shared/anchor), ROUNDS (3),
# FRAMES (10), DOC (default docs/PERFORMANCE.md), COUNTERS_DOC (default docs/COUNTERS.md), OUT
# (default out/performance: every raw result).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sombra="${SOMBRA:-$root/build/bin/sombra}"
bin="$(dirname "$sombra")"
scenes="${SOMBRA_SCENES:-$root/../shared/scenes}"
anchor="${ANCHOR:-$root/../shared/anchor}"
rounds="${ROUNDS:-3}"
frames="${FRAMES:-10}"
doc="${DOC:-$root/docs/PERFORMANCE.md}"
counters_doc="${COUNTERS_DOC:-$root/docs/COUNTERS.md}"
out="${OUT:-$root/out/performance}"
sections="${SECTIONS:-cpu anchor sponza lights quality goals realtime referee counters}"
python=/usr/bin/python3
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" "$out"
chmod 700 "$XDG_RUNTIME_DIR"
commit="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
methods="$("$sombra" methods --runnable)"
device="$("$sombra" methods --json | $python -c 'import json,sys; print(json.load(sys.stdin)["device"])')"
load() { cut -d' ' -f1-3 /proc/loadavg; }

# Replaces section $1 of the doc $5 (default DOC) with the Markdown in file $2, stamped with the
# run's facts: the load average $3 before it, the device $4 it ran on (default the Vulkan device).
write_section() {
  local name="$1" table="$2" before="$3" on="${4:-$device}" target="${5:-$doc}"
  $python - "$target" "$name" "$table" "$(date -u '+%Y-%m-%d %H:%M UTC')" "$commit" "$on" "$before" "$(load)" <<'PY'
import sys
doc_path, name, table_path, date, commit, device, before, after = sys.argv[1:]
begin, end = f"<!-- performance.sh: {name} -->\n", f"<!-- /performance.sh: {name} -->\n"
doc = open(doc_path).read()
if doc.count(begin) != 1 or doc.count(end) != 1:
    sys.exit(f"{doc_path}: no section {name} (markers {begin.strip()} ... {end.strip()})")
head, rest = doc.split(begin)
_, tail = rest.split(end)
stamp = f"Measured {date}, commit {commit}, {device}, load average {before} before and {after} after.\n\n"
open(doc_path, "w").write(head + begin + stamp + open(table_path).read().strip("\n") + "\n" + end + tail)
PY
  echo "performance: section $name written"
}

# realtime: rt-cpu's CPU frame, best of 3 per figure (bench/cpu_realtime.sh).
section_realtime() {
  local before; before="$(load)"
  FORMAT=markdown "$root/bench/cpu_realtime.sh" "$(dirname "$bin")" > "$out/realtime.md"
  write_section realtime "$out/realtime.md" "$before" \
    "CPU: $(nproc) threads, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
}

# cpu: the Google Benchmark programs, medians of 3 repetitions.
section_cpu() {
  local before; before="$(load)"
  "$bin/adjacency_bench" --benchmark_min_time=1 --benchmark_format=json > "$out/adjacency.json"
  "$bin/import_bench" --benchmark_min_time=1 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_format=json > "$out/import.json"
  "$bin/silhouette_bench" --benchmark_format=json > "$out/silhouette.json"
  "$bin/reference_bench" --benchmark_format=json > "$out/reference.json"
  "$bin/octree_bench" --benchmark_filter='octreeBuild/(sponza|conference)|octreeTraversal/conference|bruteForce/conference' \
    --benchmark_repetitions=3 --benchmark_report_aggregates_only=true --benchmark_format=json > "$out/octree.json"
  $python - "$out" > "$out/cpu.md" <<'PY'
import json, sys
out = sys.argv[1]
print("| program | benchmark | time (median of its runs) |\n|---|---|---|")
for program in ("adjacency", "import", "silhouette", "reference", "octree"):
    rows = {}
    for b in json.load(open(f"{out}/{program}.json"))["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        rows[b["run_name"]] = f'{b["real_time"]:.3g} {b["time_unit"]}'
    for name, time in rows.items():
        print(f"| {program}_bench | `{name}` | {time} |")
PY
  write_section cpu "$out/cpu.md" "$before"
}

# referee: ExactReferee::decideImage against traceShadowMask (Embree's shadow rays) on the same
# 1920x1080 G-buffers, CPU time of the process (both threads), medians of ROUNDS repetitions.
section_referee() {
  local before; before="$(load)"
  "$bin/reference_bench" --benchmark_filter='shadowRays|refereeMask' --benchmark_repetitions="$rounds" \
    --benchmark_report_aggregates_only=true --benchmark_format=json > "$out/referee.json"
  $python - "$out/referee.json" > "$out/referee.md" <<'PY'
import json, sys
rows = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    kind, scene = b["run_name"].split("/")[:2]
    rows.setdefault(scene, {})[kind] = b["cpu_time"]
print("| scene | Embree shadow rays (CPU ms) | referee (CPU ms) | referee / Embree | goal < 3 |")
print("|---|---|---|---|---|")
for scene, r in rows.items():
    e, x = r.get("shadowRays"), r.get("refereeMask")
    if e and x:
        print(f"| `{scene}` | {e:.1f} | {x:.1f} | {x / e:.2f} | {'met' if x < 3 * e else 'not met'} |")
PY
  write_section referee "$out/referee.md" "$before" "CPU"
}

# Per method of the bench JSONs $2..: total and shadow ms per round, memory, differing pixels.
method_table() {
  $python - "$@" <<'PY'
import json, sys
rounds = [json.load(open(path))["configurations"] for path in sys.argv[1:]]
order = [c["label"] for c in rounds[0]]
print("| method | total ms (per round) | shadow ms (per round) | shadow min–max ms (round 1) | memory MB | pixels differing |")
print("|---|---|---|---|---|---|")
for label in order:
    runs = [next((c for c in r if c["label"] == label), None) for r in rounds]
    runs = [c for c in runs if c]
    total = " / ".join(f'{c["stage_mean_ms"].get("total", 0):.1f}' for c in runs)
    shadow = " / ".join(f'{c["stage_mean_ms"].get("shadow", 0):.1f}' for c in runs)
    first = runs[0]
    differing = first["differing_pixels"]
    print(f'| {label} | {total} | {shadow} | {first["shadow_ms"]["min"]:.1f}–{first["shadow_ms"]["max"]:.1f} '
          f'| {first["memory_bytes"] / 1e6:.2f} | {"—" if differing is None else differing} |')
PY
}

# anchor: every method the device runs on the anchor scene, its path, light and size, one bench
# per round with all methods, so that the methods alternate.
section_anchor() {
  local before; before="$(load)"
  (cd "$out" && $python "$anchor/gen.py" > /dev/null)
  local jsons=()
  for round in $(seq "$rounds"); do
    "$sombra" bench "$out/spheres.obj" --methods "$methods" --flythrough "$anchor/fly.csv" --frames "$frames" \
      --size 512x512 --light 3,12,2,1 --csv "$out/anchor_$round.csv" --json "$out/anchor_$round.json" > /dev/null
    jsons+=("$out/anchor_$round.json")
  done
  method_table "${jsons[@]}" > "$out/anchor.md"
  write_section anchor "$out/anchor.md" "$before"
}

# counters: the work counters of the per-sample methods on the anchor scene, one counting run
# (device-independent: no rounds).
section_counters() {
  local before; before="$(load)"
  (cd "$out" && $python "$anchor/gen.py" > /dev/null)
  "$sombra" bench "$out/spheres.obj" --methods dpsv,ptsv,cptsv,mtsv,ofts,dpm --flythrough "$anchor/fly.csv" \
    --frames "$frames" --size 512x512 --light 3,12,2,1 --work-counters --no-exactness --csv "$out/counters.csv" \
    --json "$out/counters.json" > /dev/null
  "$root/bench/work_counters.py" "$out/counters.csv" > "$out/counters.md"
  # The header rows and those whose bound column (the sixth) is filled.
  awk -F'|' 'NR <= 2 || $7 ~ /[^ ]/' "$out/counters.md" > "$out/counters_bounds.md"
  write_section counters "$out/counters.md" "$before" "$device" "$counters_doc"
  write_section counters "$out/counters_bounds.md" "$before"
}

# sponza: every method on Sponza at 1280x720 along the suites' Sponza path, the light inside.
section_sponza() {
  local before; before="$(load)"
  local jsons=()
  for round in $(seq "$rounds"); do
    "$sombra" bench "$scenes/sponza-dabrovic/sponza.obj" --methods "$methods" \
      --flythrough "$root/bench/suites/paths/sponza.keys" --frames "$frames" --size 1280x720 --light 0,12,0 --fov 70 \
      --csv "$out/sponza_$round.csv" --json "$out/sponza_$round.json" > /dev/null
    jsons+=("$out/sponza_$round.json")
  done
  method_table "${jsons[@]}" > "$out/sponza.md"
  write_section sponza "$out/sponza.md" "$before"
}

# lights: shadow ms against the number of lights on the anchor scene.
section_lights() {
  local before; before="$(load)"
  (cd "$out" && $python "$anchor/gen.py" > /dev/null)
  SOMBRA="$sombra" "$root/bench/light_count.sh" "$out/spheres.obj" 3,12,2 512x512 "$methods" "$frames" \
    > "$out/lights.md"
  write_section lights "$out/lights.md" "$before"
}

# quality: Table 4.3 on the default scene (every shadow map at 512 to 4096 texels, 640x360).
section_quality() {
  local before; before="$(load)"
  "$sombra" quality default --out "$out/quality" > /dev/null
  $python - "$out/quality/quality.json" > "$out/quality.md" <<'PY'
import json, sys
cells = json.load(open(sys.argv[1]))["cells"]
print("| method | map size | lit coverage | dark coverage | missing shadow px | extra shadow px | memory MB |")
print("|---|---|---|---|---|---|---|")
for c in cells:
    print(f'| {c["method"]} | {c["sm_size"]} | {c["lit_coverage"]:.4f} | {c["dark_coverage"]:.4f} | '
          f'{c["missing_shadow"]} | {c["extra_shadow"]} | {c["memory_bytes"] / 1e6:.1f} |')
PY
  write_section quality "$out/quality.md" "$before"
}

# goals: bench/speed_goals.sh's tables as it prints them.
section_goals() {
  local before; before="$(load)"
  SOMBRA="$sombra" SOMBRA_SCENES="$scenes" ANCHOR="$anchor" OUT="$out/speed_goals" FRAMES="$frames" \
    "$root/bench/speed_goals.sh" | grep -E '^\||^$' > "$out/goals.md"
  write_section goals "$out/goals.md" "$before"
}

start=$(date +%s)
for section in $sections; do
  case "$section" in
    cpu | anchor | sponza | lights | quality | goals | realtime | referee | counters) "section_$section" ;;
    *) echo "performance: unknown section '$section'" >&2; exit 2 ;;
  esac
done
echo "performance: $(( $(date +%s) - start )) s; raw results in $out"
