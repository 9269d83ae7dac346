#!/usr/bin/env bash
# Per-stage GPU times of every Vulkan method on the scenes of docs/PERFORMANCE.md, as a Markdown
# table: `bench/gpu_methods.sh [SIZE] [METHODS]` (default 1280x720, every method the device runs).
# Each cell is the mean of 3 frames after 2 warm-up frames (sombra render), in ms.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sombra="${SOMBRA:-$root/build/bin/sombra}"
scenes="${SOMBRA_SCENES:-$root/../shared/scenes}"
size="${1:-1280x720}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR"
methods="${2:-$("$sombra" methods --runnable | tr ',' ' ' | sed 's/rt-cpu //')}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
echo "device: $("$sombra" methods --json | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["device"])'), $size"
echo
echo "| scene | method | G-buffer | silhouette | sides | caps | mask / rays | shadow | memory MB |"
echo "|---|---|---|---|---|---|---|---|---|"
run() {
  local name="$1" spec="$2"; shift 2
  for method in $methods; do
    local extra=()
    [ "$method" = rt-rebuild ] && extra=(--rt-rebuild every-frame)
    "$sombra" render "$spec" --method "${method%-rebuild}" "${extra[@]}" --size "$size" --out "$tmp/r" "$@" > /dev/null
    /usr/bin/python3 - "$tmp/r/render.json" "$name" "$method" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); t = r["time_ms"]; name, method = sys.argv[2], sys.argv[3]
def get(*keys):
    v = sum(t.get(k, 0.0) for k in keys)
    return f"{v:.1f}" if any(k in t for k in keys) else ""
silhouette = get("silhouette", "edge_ranges", "silhouette_cpu", "volume_cpu", "upload_cpu", "as_build")
mask = get("mask", "shadow_rays", "camera_count")
memory = r["memory_bytes"].get(method.removesuffix("-rebuild"), 0) / 1e6
print(f"| {name} | {method} | {get('gbuffer')} | {silhouette} | {get('sides')} | {get('caps')} | {mask} | {get('shadow')} | {memory:.1f} |")
PY
  done
}
run default default
[ -f "$scenes/sponza-dabrovic/sponza.obj" ] &&
  run "Sponza, light inside" "$scenes/sponza-dabrovic/sponza.obj" --light 0,12,0 --camera -14,3,0,1,0.15,0 --fov 70
[ -f "$scenes/sibenik/sibenik.obj" ] &&
  run "Sibenik, light inside" "$scenes/sibenik/sibenik.obj" --light 0,-4.9,0 --camera -14.1,-7.97,0,1,0,0 --fov 70
[ -f "$scenes/stanford-dragon/dragon_vrip.ply" ] && run "dragon" "$scenes/stanford-dragon/dragon_vrip.ply"
