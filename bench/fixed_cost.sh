#!/usr/bin/env bash
# Issue 28's goal 2, the fixed cost: the G-buffer and shading stages (stage_mean_ms.gbuffer and
# .shading of bench's JSON, timed stage by stage) on the anchor flythrough (../shared/anchor:
# spheres.obj, fly.csv, 10 frames, 512x512, light 3,12,2,1) and on Sponza (the same size, its
# bench path, light 0,12,0, fov 70), for each --gbuffer-planes way of producing the same G-buffer
# and, with SHADING_GROUPS, each --shading-group shape of the shading pass (a way is then
# PLANE+GROUP), side by side in one run: every round runs each way in turn, the first way rotating
# from round to round, so that load drifts hit all alike. With OLD (another sombra binary) its
# default joins the rounds as "old", or with OLD_PLANES (ways, as PLANES) each of those ways of it
# as "old-WAY". The framework's no-op frame to compare with is in ../shared/anchor/README.md.
# Environment: SOMBRA (build/bin/sombra), OLD (unset), PLANES (vertex,fragment,visibility),
# SHADING_GROUPS (unset: each way's default shape; e.g. 64x1,fragment), OLD_PLANES (unset),
# METHODS (cssv,sm), ROUNDS (3), FRAMES (10), SIZE (512x512), OUT (out/fixed_cost: every JSON).
# A small trial: ROUNDS=1 FRAMES=2 SIZE=128x128 bench/fixed_cost.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sombra="${SOMBRA:-$root/build/bin/sombra}"
anchor="$root/../shared/anchor"
sponza="$root/../shared/scenes/sponza-dabrovic/sponza.obj"
planes="${PLANES:-vertex,fragment,visibility}"
methods="${METHODS:-cssv,sm}"
rounds="${ROUNDS:-3}"
frames="${FRAMES:-10}"
size="${SIZE:-512x512}"
out="${OUT:-$root/out/fixed_cost}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" "$out"
chmod 700 "$XDG_RUNTIME_DIR"
(cd "$out" && /usr/bin/python3 "$anchor/gen.py" > /dev/null)

IFS=, read -r -a plane_list <<< "$planes"
ways=()
if [ -n "${SHADING_GROUPS:-}" ]; then
  IFS=, read -r -a group_list <<< "$SHADING_GROUPS"
  for p in "${plane_list[@]}"; do for g in "${group_list[@]}"; do ways+=("$p+$g"); done; done
else
  ways=("${plane_list[@]}")
fi
if [ -n "${OLD:-}" ] && [ -n "${OLD_PLANES:-}" ]; then
  IFS=, read -r -a old_planes <<< "$OLD_PLANES"
  for p in "${old_planes[@]}"; do ways+=("old-$p"); done
elif [ -n "${OLD:-}" ]; then
  ways+=(old)
fi
echo "load before: $(uptime)"
for round in $(seq 1 "$rounds"); do
  n=${#ways[@]}
  for k in $(seq 0 $((n - 1))); do
    way=${ways[$(((k + round - 1) % n))]}
    case "$way" in
      old) binary=("$OLD") ;;
      old-*) binary=("$OLD" --gbuffer-planes "${way#old-}") ;;
      *+*) binary=("$sombra" --gbuffer-planes "${way%+*}" --shading-group "${way#*+}") ;;
      *) binary=("$sombra" --gbuffer-planes "$way") ;;
    esac
    "${binary[0]}" bench "$out/spheres.obj" --methods "$methods" "${binary[@]:1}" --flythrough "$anchor/fly.csv" \
      --frames "$frames" --size "$size" --light 3,12,2,1 --no-exactness --json "$out/anchor_${way}_$round.json" > /dev/null
    "${binary[0]}" bench "$sponza" --methods "$methods" "${binary[@]:1}" --flythrough "$root/bench/suites/paths/sponza.keys" \
      --frames "$frames" --size "$size" --light 0,12,0 --fov 70 --no-exactness --json "$out/sponza_${way}_$round.json" > /dev/null
  done
done
echo "load after: $(uptime)"

/usr/bin/python3 - "$out" "$rounds" "${ways[@]}" <<'PY'
import json, sys
out, rounds, ways = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
print("| scene | way | method | gbuffer ms per round | shading ms per round | gbuffer + shading |")
print("|---|---|---|---|---|---|")
for scene in ("anchor", "sponza"):
    for way in ways:
        runs = [json.load(open(f"{out}/{scene}_{way}_{r}.json")) for r in range(1, rounds + 1)]
        for i, c in enumerate(runs[0]["configurations"]):
            stages = [run["configurations"][i]["stage_mean_ms"] for run in runs]
            g = " / ".join(f"{s['gbuffer']:.2f}" for s in stages)
            sh = " / ".join(f"{s['shading']:.2f}" for s in stages)
            both = " / ".join(f"{s['gbuffer'] + s['shading']:.2f}" for s in stages)
            print(f"| {scene} | {way} | {c.get('method', i)} | {g} | {sh} | {both} |")
PY
