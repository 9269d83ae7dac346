#!/usr/bin/env bash
# Issue 28's goals 4 and 5 side by side, one table each (docs/PERFORMANCE.md records the output):
#   4 GPU: hssv's silhouette stages (edge_ranges or cluster_list, + silhouette) against cssv's brute-force silhouette
#     stage, both at their defaults, on every shared scene with >= 100k edges, with a light inside
#     the scene's box, one outside it and a directional one; alternating, ROUNDS rounds; with
#     BASE_SOMBRA (the binary of the commit before) its hssv in each round too, after this one's;
#     beside hssv at its defaults, hssv with each --hssv-hierarchy of HIERARCHIES (labelled
#     hssv-<hierarchy>) in the same run;
#   4 CPU: the SIMD HSSV traversal and the SIMD search of the edge clusters against the SIMD brute
#     force on Conference (depth 5) and spheres:64x64 (depth SPHERES_DEPTH: the octree's, and the
#     box of the 1000 lights of both), octree_bench's medians of ROUNDS interleaved repetitions,
#     CPU time per light; with BASE (a build directory of the commit before, e.g. one made with
#     `git worktree add /tmp/base <commit>`) its traversal in the same run;
#   5: the anchor command (../shared/anchor/README.md) with --timing both: per method the whole
#     frame timed by two timestamps (total_frame) beside the same frame timed stage by stage
#     (total, a timestamp and an execution barrier after each stage), alternating, ROUNDS rounds.
# Environment: SOMBRA (the binary), SOMBRA_SCENES (../shared/scenes), ANCHOR (../shared/anchor),
# ROUNDS (2), FRAMES (GPU goal 4's frames per configuration, 4), SIZE (320x180), SPHERES_DEPTH (3),
# CPU / GPU / TIMING (0 skips that part), BASE, BASE_SOMBRA, GPU_SCENES (a space-separated subset of
# the scenes below), HIERARCHIES ("octree clusters"; "" for hssv at its defaults alone), OUT
# (out/hssv_goals; every JSON of the run is kept).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sombra="${SOMBRA:-$root/build/bin/sombra}"
octree_bench="$(dirname "$sombra")/octree_bench"
scenes="${SOMBRA_SCENES:-$root/../shared/scenes}"
anchor="${ANCHOR:-$root/../shared/anchor}"
rounds="${ROUNDS:-2}"
frames="${FRAMES:-4}"
size="${SIZE:-320x180}"
spheres_depth="${SPHERES_DEPTH:-3}"
out="${OUT:-$root/out/hssv_goals}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" "$out"
chmod 700 "$XDG_RUNTIME_DIR"
start=$(date +%s)
echo "hssv_goals: $(date -u +%FT%TZ), load average $(cut -d' ' -f1-3 /proc/loadavg), commit $(git -C "$root" rev-parse --short HEAD)"

# Scenes with >= 100k unique edges (../shared/scenes/README.md), and a light inside each one's box,
# one outside (two box sizes off the centre) and a directional one.
gpu_scenes=(sponza-dabrovic/sponza.obj sibenik/sibenik.obj conference/conference.obj
            stanford-dragon/dragon_vrip.ply stanford-dragon/dragon_vrip_res2.ply stanford-bunny/bunny-glmark2-closed.obj)
if [ -n "${GPU_SCENES:-}" ]; then read -r -a gpu_scenes <<< "$GPU_SCENES"; fi
if [ "${GPU:-1}" != 0 ]; then
  for s in "${gpu_scenes[@]}"; do
    "$sombra" info "$scenes/$s" --json > "$out/info_$(basename "$s").json"
  done
  # One suite, so that each scene (and its octree) is loaded once per round: an entry per scene and
  # light kind, labelled scene/kind.
  /usr/bin/python3 - "$out" "$scenes" "$frames" "$size" "${HIERARCHIES-octree clusters}" "${gpu_scenes[@]}" \
    > "$out/gpu_suite.json" <<'PY'
import json, os, sys
out, scenes, frames, size = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
methods = ["cssv", "hssv"] + [{"label": f"hssv-{h}", "method": "hssv", "options": {"hssv-hierarchy": h}}
                              for h in sys.argv[5].split()]
entries = []
for s in sys.argv[6:]:
    name = os.path.basename(s)
    b = json.load(open(f"{out}/info_{name}.json"))["bounds"]
    lo, hi = b["min"], b["max"]
    c = [(a + z) / 2 for a, z in zip(lo, hi)]
    e = max(z - a for a, z in zip(lo, hi))
    lights = {"inside": [c[0] + 0.1 * (hi[0] - lo[0]), c[1] + 0.3 * (hi[1] - lo[1]), c[2] - 0.05 * (hi[2] - lo[2]), 1],
              "outside": [c[0] + 1.2 * e, c[1] + 1.6 * e, c[2] + 0.8 * e, 1],
              "directional": [0.3, 1, 0.2, 0]}
    for kind, light in lights.items():
        entries.append({"label": f"{name}/{kind}", "scene": f"{scenes}/{s}", "path": "orbit", "lights": [light]})
print(json.dumps({"name": "hssv-goal4", "frames": frames, "repeat": 1, "warmup": 2, "sizes": [size],
                  "exactness": False, "methods": methods, "scenes": entries}, indent=1))
PY
  for round in $(seq "$rounds"); do
    "$sombra" bench --suite "$out/gpu_suite.json" --timing stages --csv "$out/gpu_$round.csv" > /dev/null
    if [ -n "${BASE_SOMBRA:-}" ]; then
      /usr/bin/python3 -c 'import json, sys; s = json.load(open(sys.argv[1])); s["methods"] = ["hssv"]; print(json.dumps(s))' \
        "$out/gpu_suite.json" > "$out/gpu_suite_base.json"
      "$BASE_SOMBRA" bench --suite "$out/gpu_suite_base.json" --timing stages --csv "$out/gpu_base_$round.csv" > /dev/null
    fi
  done
fi

if [ "${CPU:-1}" != 0 ]; then
  filter='(octreeTraversal|clusterSearch|bruteForce)/conference_simd/5$|(octreeTraversal|clusterSearch|bruteForce)/spheres64_simd/'"$spheres_depth"'$'
  "$octree_bench" --benchmark_repetitions="$rounds" --benchmark_enable_random_interleaving=true \
    --benchmark_filter="$filter" --benchmark_out="$out/octree.json" --benchmark_out_format=json > /dev/null
  if [ -n "${BASE:-}" ]; then
    "$BASE/bin/octree_bench" --benchmark_repetitions="$rounds" --benchmark_enable_random_interleaving=true \
      --benchmark_filter="$filter" --benchmark_out="$out/octree_base.json" --benchmark_out_format=json > /dev/null
  fi
fi

if [ "${TIMING:-1}" != 0 ]; then
  (cd "$out" && /usr/bin/python3 "$anchor/gen.py" > /dev/null)
  for round in $(seq "$rounds"); do
    "$sombra" bench "$out/spheres.obj" --methods cssv,sm --flythrough "$anchor/fly.csv" --frames 10 \
      --size 512x512 --light 3,12,2,1 --timing both --csv "$out/anchor_$round.csv" > /dev/null
  done
fi
echo "hssv_goals: $(( $(date +%s) - start )) s, load average $(cut -d' ' -f1-3 /proc/loadavg); JSON in $out"

/usr/bin/python3 - "$out" "$rounds" "$spheres_depth" "${GPU:-1}" "${CPU:-1}" "${TIMING:-1}" "${BASE:-}" \
  "${BASE_SOMBRA:-}" "${HIERARCHIES-octree clusters}" "${gpu_scenes[@]}" <<'PY'
import json, os, statistics, sys
out, rounds, spheres_depth = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
gpu, cpu, timing, base, base_sombra = sys.argv[4] != "0", sys.argv[5] != "0", sys.argv[6] != "0", sys.argv[7], sys.argv[8]
variants = [f"hssv-{h}" for h in sys.argv[9].split()]
scenes = [os.path.basename(s) for s in sys.argv[10:]]

def means(path):
    return {c["label"]: c["stage_mean_ms"] for c in json.load(open(path))["configurations"]}

if gpu:
    import csv
    samples, brute = {}, set()
    for r in range(1, rounds + 1):
        files = [(f"{out}/gpu_{r}.csv", "")] + ([(f"{out}/gpu_base_{r}.csv", " before")] if base_sombra else [])
        for path, suffix in files:
            for row in csv.DictReader(open(path)):
                if row["quantity"] == "hssv_brute_force_lights" and float(row["value"]) > 0:
                    brute.add((row["scene"], row["label"] + suffix))
                if row["unit"] == "ms" and row["quantity"] in ("silhouette", "edge_ranges", "cluster_list"):
                    key = (row["scene"], row["label"] + suffix, int(row["frame"]), r)
                    samples[key] = samples.get(key, 0.0) + float(row["value"])
    print("\n## Goal 4, GPU: silhouette stages, ms per frame (hssv: edge_ranges or cluster_list, + silhouette), median and min over "
          "the frames of every round\n")
    print("(brute: that hssv took cssv's brute-force kernel for the light in some frame)\n")
    print("| scene | light | cssv median / min | hssv median / min | hssv / cssv (median) | goal < 1 |"
          + "".join(f" {v} median / min | {v} / cssv |" for v in variants)
          + (" hssv before median / min | before / cssv |" if base_sombra else ""))
    print("|---|---|---|---|---|---|" + "---|---|" * len(variants) + ("---|---|" if base_sombra else ""))
    for label in dict.fromkeys(k[0] for k in samples):
        c = [v for k, v in samples.items() if k[0] == label and k[1] == "cssv"]
        h = [v for k, v in samples.items() if k[0] == label and k[1] == "hssv"]
        name, kind = label.split("/")
        cm, hm = statistics.median(c), statistics.median(h)
        note = " (brute)" if (label, "hssv") in brute else ""
        line = (f"| {name} | {kind} | {cm:.2f} / {min(c):.2f} | {hm:.2f} / {min(h):.2f}{note} | {hm / cm:.2f} | "
                f"{'met' if hm < cm else 'not met'} |")
        for v in variants:
            t = [x for k, x in samples.items() if k[0] == label and k[1] == v]
            vnote = " (brute)" if (label, v) in brute else ""
            line += f" {statistics.median(t):.2f} / {min(t):.2f}{vnote} | {statistics.median(t) / cm:.2f} |" if t else " | |"
        if base_sombra:
            b = [v for k, v in samples.items() if k[0] == label and k[1] == "hssv before"]
            bnote = " (brute)" if (label, "hssv before") in brute else ""
            line += f" {statistics.median(b):.2f} / {min(b):.2f}{bnote} | {statistics.median(b) / cm:.2f} |" if b else " | |"
        print(line)

if cpu:
    def octree(path):
        rows = {}
        for b in json.load(open(path))["benchmarks"]:
            if b.get("aggregate_name") == "median" or (rounds == 1 and b.get("run_type") == "iteration"):
                rows[b["run_name"]] = b["cpu_time"] / 1000  # one iteration: 1000 lights
        return rows
    now = octree(f"{out}/octree.json")
    before = octree(f"{out}/octree_base.json") if base else {}
    print("\n## Goal 4, CPU: ms per light (CPU time, medians of the interleaved repetitions)\n")
    print("| scene | traversal simd | brute force simd | brute force / traversal | goal >= 1 (3) | clusters simd "
          "| brute force / clusters | goal >= 1 (3) | traversal before | brute force / traversal before |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for scene, depth in (("conference", 5), ("spheres64", spheres_depth)):
        t, b = now.get(f"octreeTraversal/{scene}_simd/{depth}"), now.get(f"bruteForce/{scene}_simd/{depth}")
        c = now.get(f"clusterSearch/{scene}_simd/{depth}")
        if None in (t, b, c):
            print(f"| {scene} depth {depth} | missing | | | | | | | | |")
            continue
        tb = before.get(f"octreeTraversal/{scene}_simd/{depth}")
        bb = before.get(f"bruteForce/{scene}_simd/{depth}")
        old = f"{tb:.3f} | {bb / tb:.2f}" if tb and bb else " | "
        print(f"| {scene} depth {depth} | {t:.3f} | {b:.3f} | {b / t:.2f} | {'met' if b >= t else 'not met'} "
              f"| {c:.3f} | {b / c:.2f} | {'met' if b >= c else 'not met'} | {old} |")

if timing:
    print("\n## Goal 5: the anchor command, ms per frame (mean over the path; each round renders every frame both ways)\n")
    print("| round | method | total_frame (two timestamps) | total (stage by stage) | total - total_frame | gbuffer | shadow | shading |")
    print("|---|---|---|---|---|---|---|---|")
    for r in range(1, rounds + 1):
        for m, s in means(f"{out}/anchor_{r}.json").items():
            print(f"| {r} | {m} | {s['total_frame']:.2f} | {s['total']:.2f} | {s['total'] - s['total_frame']:.2f} "
                  f"| {s['gbuffer']:.2f} | {s['shadow']:.2f} | {s['shading']:.2f} |")
PY
