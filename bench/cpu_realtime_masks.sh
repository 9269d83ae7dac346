#!/usr/bin/env bash
# Whether two sombra binaries give rt-cpu (the tile tracer) the same masks bit for bit on the views
# of bench/cpu_realtime_bench.cpp at 1920x1080 (Sponza's interior, the dragon, the Conference
# room), each with its point light and a directional one: prints each mask's sha256 per binary and
# "same" or "DIFFERENT"; exits 1 if any differs.
#   bench/cpu_realtime_masks.sh BEFORE_SOMBRA AFTER_SOMBRA
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BEFORE_SOMBRA AFTER_SOMBRA" >&2; exit 2; }
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scenes="${SCENES:-$root/../shared/scenes}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR"
chmod 700 "$XDG_RUNTIME_DIR"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
declare -A views=(
  [sponza]="$scenes/sponza-dabrovic/sponza.obj --camera -14,3,0,1,0.15,0 --fov 70 --light 0,12,0 --light 0.3,1,0.2,0"
  [dragon]="$scenes/stanford-dragon/dragon_vrip.ply"
  [dragon-directional]="$scenes/stanford-dragon/dragon_vrip.ply --light -0.4,1,0.3,0"
  [conference]="$scenes/conference/conference.obj --camera -800,250,-200,1,-0.2,0 --fov 70 --light 330,560,-190 --light 0.3,1,-0.2,0"
)
status=0
for view in sponza dragon dragon-directional conference; do
  for side in before after; do
    binary=$1; [ "$side" = after ] && binary=$2
    # shellcheck disable=SC2086
    "$binary" render ${views[$view]} --method rt-cpu --size 1920x1080 --out "$out/$view.$side" > /dev/null
  done
  for mask in "$out/$view.before"/mask*.png; do
    name=$(basename "$mask")
    a=$(sha256sum < "$mask" | cut -c1-16) b=$(sha256sum < "$out/$view.after/$name" | cut -c1-16)
    verdict=same; [ "$a" = "$b" ] || { verdict=DIFFERENT; status=1; }
    echo "$view $name $a $b $verdict"
  done
done
exit $status
