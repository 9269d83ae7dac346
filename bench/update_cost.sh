#!/usr/bin/env bash
# Each method's cost of moving geometry per frame (issue 29's PERFORMANCE.md figure):
# `bench/update_cost.sh [SIZE] [METHODS] [FRAMES]` benches METHODS (default: every method the device
# runs) on the two moving scenes of the `dynamic` suite, spheres:8x8:orbit (61,442 triangles,
# Sponza-sized) and hairball:100:wave (57,602), along an orbit of FRAMES frames (default 10) at
# SIZE (default 640x360), the scene moved before every frame (Session::updatePositions). Prints a
# Markdown table per scene of the mean and max of the stage `update` (the wall time of the move:
# uploads, adjacency, acceleration structure, the method made again), the frames whose update set
# the method up again (stage `update_setup`), the frames in which hssv traversed its octree
# (stage `edge_ranges`: none once the scene moved, brute force from then on), the mean `shadow`
# (the method's GPU time per frame), in ms, and the
# pixels differing from the exact referee over the frames checked (every 5th).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sombra="${SOMBRA:-$root/build/bin/sombra}"
size="${1:-640x360}"
methods="${2:-$("$sombra" methods --runnable)}"
frames="${3:-10}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
echo "load: $(uptime | sed 's/.*load average: //')"
for scene in spheres:8x8:orbit hairball:100:wave; do
  name="$(echo "$scene" | tr ':' '_')"
  "$sombra" bench "$scene" --methods "$methods" --orbit --frames "$frames" --size "$size" --check-every 5 \
    --warmup 1 --timing stages --csv "$tmp/$name.csv" > /dev/null
  /usr/bin/python3 - "$tmp/$name.csv" "$tmp/$name.json" "$scene" "$size" "$frames" <<'PY'
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
summary = json.load(open(sys.argv[2]))
print(f"\n{sys.argv[3]}, {sys.argv[4]}, {sys.argv[5]} frames, {summary['device']}\n")
print("| method | update mean ms | update max ms | set up again (frames) | hssv frames on its octree | shadow mean ms | differing pixels |")
print("|---|---|---|---|---|---|---|")
for c in summary["configurations"]:
    def values(quantity):
        return [float(r["value"]) for r in rows if r["label"] == c["label"] and r["quantity"] == quantity]
    update, setup, ranges = values("update"), values("update_setup"), values("edge_ranges")
    shadow = c["shadow_ms"]["mean"]
    on_octree = str(len(ranges)) if c["label"].startswith("hssv") else "-"
    print(f"| {c['label']} | {sum(update) / len(update):.1f} | {max(update):.1f} | {len(setup)} | {on_octree} | "
          f"{shadow:.2f} | {c['differing_pixels']} |")
PY
done
