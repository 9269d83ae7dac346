#!/usr/bin/env bash
# Issue 13's goals side by side in one table (bench/performance.sh writes it into docs/PERFORMANCE.md):
#   1. cssv, hssv, gssv, tssv, cpusv on the anchor scene and Sponza, 512x512, the anchor's path and
#      light (../shared/anchor/README.md), total and shadow ms, beside half the framework's totals;
#   2. cssv shadow ms at 1280x720: Sponza with the light inside and the dragon (the views of
#      docs/history/PERFORMANCE-2026-12.md);
#   3. G-buffer + shading ms at 512x512 on the anchor scene;
#   4. HSSV CPU traversal against SIMD brute force (Conference depth 5, spheres:64x64 with 5.9 M
#      edges), single-threaded and threaded (both sides), and the GPU hssv method's memory on
#      Sponza with its octree IDs compressed and expanded (--hssv-ids).
# Every lever is measured on and off in the same run, alternating, ROUNDS times (the tables show the
# mean of the rounds and the ratio off / on). The stencil levers are switched on one after the
# other: zfail (--counting zfail --scissor off: z-fail with caps, the old default), zpass (--counting
# zpass --extrusion infinite --scissor off), finite (--counting zpass --scissor off: sides clipped to
# the scene) and default (all on: --counting auto, --extrusion finite, --scissor box). The HSSV
# traversal group by group (the default) runs against window by window (TraversalOrder::Windows,
# octree_bench; medians of ROUNDS repetitions, interleaved).
# A few minutes on an idle machine with the defaults. Environment: SOMBRA (the binary), SOMBRA_SCENES
# (default ../shared/scenes), ANCHOR (default ../shared/anchor), ROUNDS (2), FRAMES (10),
# SPHERES_DEPTH (octree depth for spheres:64x64, 3 or 4; default 3), OCTREE (0 skips goal 4's CPU
# traversal), OUT (out/speed_goals; every
# JSON of the run is kept there).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sombra="${SOMBRA:-$root/build/bin/sombra}"
octree_bench="$(dirname "$sombra")/octree_bench"
scenes="${SOMBRA_SCENES:-$root/../shared/scenes}"
anchor="${ANCHOR:-$root/../shared/anchor}"
rounds="${ROUNDS:-2}"
frames="${FRAMES:-10}"
spheres_depth="${SPHERES_DEPTH:-3}"
octree="${OCTREE:-1}"
out="${OUT:-$root/out/speed_goals}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" "$out"
chmod 700 "$XDG_RUNTIME_DIR"
start=$(date +%s)
(cd "$out" && /usr/bin/python3 "$anchor/gen.py" > /dev/null)
sponza="$scenes/sponza-dabrovic/sponza.obj"
dragon="$scenes/stanford-dragon/dragon_vrip.ply"
methods=cssv,hssv,gssv,tssv,cpusv

for round in $(seq "$rounds"); do
  for counting in zfail zpass finite default; do
    flag=()
    [ "$counting" = zfail ] && flag=(--counting zfail --scissor off)
    [ "$counting" = zpass ] && flag=(--counting zpass --extrusion infinite --scissor off)
    [ "$counting" = finite ] && flag=(--counting zpass --scissor off)
    for scene in anchor sponza; do
      file="$out/spheres.obj"
      [ "$scene" = sponza ] && file="$sponza"
      "$sombra" bench "$file" --methods "$methods" --flythrough "$anchor/fly.csv" --frames "$frames" \
        --size 512x512 --light 3,12,2,1 --no-exactness "${flag[@]}" \
        --csv "$out/${scene}_${counting}_$round.csv" > /dev/null
    done
    "$sombra" render "$sponza" --method cssv --size 1280x720 --light 0,12,0 --camera -14,3,0,1,0.15,0 --fov 70 \
      "${flag[@]}" --out "$out/sponza720_${counting}_$round" > /dev/null
    "$sombra" render "$dragon" --method cssv --size 1280x720 "${flag[@]}" --out "$out/dragon720_${counting}_$round" \
      > /dev/null
  done
done
for ids in compressed expanded; do
  "$sombra" render "$sponza" --method hssv --hssv-ids "$ids" --size 1280x720 --light 0,12,0 \
    --camera -14,3,0,1,0.15,0 --fov 70 --out "$out/sponza720_hssv_$ids" > /dev/null
done
[ "$octree" = 0 ] || "$octree_bench" --benchmark_repetitions="$rounds" \
  --benchmark_enable_random_interleaving=true \
  --benchmark_filter='(octreeTraversal|bruteForce)/conference_(simd(_windows)?|threads)/5(/real_time)?$|(octreeTraversal|bruteForce)/spheres64_(simd(_windows)?|threads)/'"$spheres_depth"'(/real_time)?$' \
  --benchmark_out="$out/octree.json" --benchmark_out_format=json > /dev/null

/usr/bin/python3 - "$out" "$rounds" "$methods" "$spheres_depth" "$octree" <<'PY'
import json, statistics, sys
out, rounds, methods, spheres_depth = sys.argv[1], int(sys.argv[2]), sys.argv[3].split(","), int(sys.argv[4])
octree_run = sys.argv[5] != "0"
# The framework's totals on the same machine kind (../shared/anchor/README.md; the mean of its rounds).
framework = {("anchor", "cssv"): (19.3 + 21.0) / 2, ("anchor", "tssv"): (22.2 + 22.3) / 2,
             ("sponza", "cssv"): 148.2, ("sponza", "tssv"): 193.5}

def bench(scene, counting):
    rows = {}
    for r in range(1, rounds + 1):
        for c in json.load(open(f"{out}/{scene}_{counting}_{r}.json"))["configurations"]:
            rows.setdefault(c["method"], []).append(c["stage_mean_ms"])
    return {m: {k: statistics.mean(s.get(k, 0.0) for s in v) for k in v[0]} for m, v in rows.items()}

def render(name, counting):
    return statistics.mean(json.load(open(f"{out}/{name}_{counting}_{r}/render.json"))["time_ms"]["shadow"]
                           for r in range(1, rounds + 1))

configs = ("zfail", "zpass", "finite", "default")
print(f"## Issue 13 goals ({rounds} rounds, means; zfail: --counting zfail --scissor off; zpass: --counting zpass "
      "--extrusion infinite --scissor off; finite: --counting zpass --scissor off; default: all levers on)\n")
print("| goal | scene | method | zfail total / shadow ms | zpass | finite | default "
      "| shadow zfail / zpass | zpass / finite | finite / default | goal (default) |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for scene in ("anchor", "sponza"):
    runs = {c: bench(scene, c) for c in configs}
    for m in methods:
        r = [runs[c][m] for c in configs]
        half = framework.get((scene, m))
        # Without a framework figure for the method (it fails there), cssv's is the reference.
        half = (half if half else framework[(scene, "cssv")]) / 2
        verdict = f"<= {half:.1f}: {'met' if r[3]['total'] <= half else 'not met'}"
        cells = " | ".join(f"{x['total']:.1f} / {x['shadow']:.1f}" for x in r)
        ratios = " | ".join(f"{a['shadow'] / b['shadow']:.2f}" for a, b in zip(r, r[1:]))
        print(f"| 1 | {scene} 512x512 | {m} | {cells} | {ratios} | {verdict} |")
zf = bench("anchor", "default")
gs = [zf[m]["gbuffer"] + zf[m]["shading"] for m in methods]
print(f"| 3 | anchor 512x512 | G-buffer + shading (mean over the runs) | {statistics.mean(gs):.1f} | | | | | | | <= 9: "
      f"{'met' if statistics.mean(gs) <= 9 else 'not met'} |")
for name, goal in (("sponza720", 100), ("dragon720", 250)):
    r = [render(name, c) for c in configs]
    cells = " | ".join(f"{x:.1f}" for x in r)
    ratios = " | ".join(f"{a / b:.2f}" for a, b in zip(r, r[1:]))
    print(f"| 2 | {name} 1280x720 | cssv shadow | {cells} | {ratios} | <= {goal}: {'met' if r[3] <= goal else 'not met'} |")
hssv = {ids: json.load(open(f"{out}/sponza720_hssv_{ids}/render.json"))["memory_bytes"]["hssv"] / 1e6
        for ids in ("compressed", "expanded")}
print(f"| 4 | Sponza | hssv GPU memory MB, IDs compressed / expanded | {hssv['compressed']:.1f} / "
      f"{hssv['expanded']:.1f} | | | | | | <= 25: {'met' if hssv['compressed'] <= 25 else 'not met'} |")

# CPU ms per light (an iteration extracts the silhouettes of 1000 lights): the median of the
# repetitions, or the one run when there is one.
if not octree_run:
    sys.exit(0)
octree = {}
for b in json.load(open(f"{out}/octree.json"))["benchmarks"]:
    if b.get("aggregate_name") == "median" or (rounds == 1 and b.get("run_type") == "iteration"):
        # Threaded runs are timed in real time (their work is on other threads), so all are compared in it.
        octree[b["run_name"].removesuffix("/real_time")] = b["real_time"] / 1000
print("\n| goal | scene | traversal (groups) ms/light | traversal (windows) ms/light | ratio windows / groups "
      "| brute force simd ms/light | brute force / traversal | goal |")
print("|---|---|---|---|---|---|---|---|")
for scene, depth, goal in (("conference", 5, 3), ("spheres64", spheres_depth, 5)):
    g = octree.get(f"octreeTraversal/{scene}_simd/{depth}")
    w = octree.get(f"octreeTraversal/{scene}_simd_windows/{depth}")
    b = octree.get(f"bruteForce/{scene}_simd/{depth}")
    if None in (w, g, b):
        print(f"| 4 | {scene} depth {depth} | missing | | | | | |")
        continue
    best = min(g, w)
    print(f"| 4 | {scene} depth {depth} | {g:.3f} | {w:.3f} | {w / g:.2f} | {b:.3f} | {b / best:.2f} | >= {goal}: "
          f"{'met' if b / best >= goal else 'not met'} |")
print("\n| goal | scene | traversal threads ms/light | brute force threads ms/light | brute force threads / traversal "
      "threads | brute force simd / traversal threads |")
print("|---|---|---|---|---|---|")
for scene, depth in (("conference", 5), ("spheres64", spheres_depth)):
    t = octree.get(f"octreeTraversal/{scene}_threads/{depth}")
    bt = octree.get(f"bruteForce/{scene}_threads/{depth}")
    b = octree.get(f"bruteForce/{scene}_simd/{depth}")
    if None in (t, bt, b):
        print(f"| 4 | {scene} depth {depth} | missing | | | |")
        continue
    print(f"| 4 | {scene} depth {depth} | {t:.3f} | {bt:.3f} | {bt / t:.2f} | {b / t:.2f} |")
PY
echo "speed_goals: $(( $(date +%s) - start )) s; JSON in $out"
