#!/usr/bin/env bash
# End-to-end checks of the CLI: info, silhouette and render on every procedural scene and every
# real scene present, exact counts from `info --json`, files written by render and silhouette
# --dump, and bad input answered with exit code 2 and a message naming the file.
set -euo pipefail
sombra="$1"
scenes="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
failures=0
passes=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { passes=$((passes + 1)); }

json_field() { /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"; }

check_scene() {
  local spec="$1" name="$2"
  if "$sombra" info "$spec" --json > "$tmp/$name.info.json"; then pass; else fail "info $spec"; fi
  if "$sombra" silhouette "$spec" --json --repeat 1 --dump "$tmp/$name.sil.csv" > "$tmp/$name.sil.json"; then
    local edges rows
    edges=$(json_field "$tmp/$name.sil.json" silhouette_instances)
    rows=$(($(wc -l < "$tmp/$name.sil.csv") - 1))
    if [ "$edges" = "$rows" ] && [ "$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["conservation"]["violating_vertices"])' "$tmp/$name.sil.json")" = 0 ]; then pass
    else fail "silhouette $spec: $edges instances, $rows dump rows"; fi
  else
    fail "silhouette $spec"
  fi
  if "$sombra" render "$spec" --method rt-cpu --size 96x64 --out "$tmp/$name" > /dev/null &&
     [ -s "$tmp/$name/shaded.png" ] && [ -s "$tmp/$name/mask.png" ] && [ -s "$tmp/$name/render.json" ]; then pass
  else fail "render $spec"; fi
}

for spec in default cube-edge spheres:3x2:segments=8 random-spheres:5 hairball:4; do
  check_scene "$spec" "$(echo "$spec" | tr ':' '_')"
done
for file in sponza-dabrovic/sponza.obj sibenik/sibenik.obj conference/conference.obj \
            stanford-dragon/dragon_vrip.ply stanford-dragon/dragon_vrip_res4.ply \
            stanford-bunny/bunny-glmark2-closed.obj utah-teapot/teapot.obj; do
  [ -f "$scenes/$file" ] || continue
  check_scene "$scenes/$file" "$(basename "$file")"
done

# The Vulkan methods give one mask per method; the two stencil methods must agree exactly.
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR"
for method in rt cssv cpusv; do
  if "$sombra" render default --method "$method" --size 96x64 --out "$tmp/gpu_$method" > /dev/null &&
     [ -s "$tmp/gpu_$method/mask.png" ]; then pass; else fail "render --method $method"; fi
done
if cmp -s "$tmp/gpu_cssv/mask.png" "$tmp/gpu_cpusv/mask.png"; then pass; else fail "cssv and cpusv masks differ"; fi

# Exact counts for the default scene: 3x3 spheres of 960 triangles, fin, open box, ground.
if [ "$(json_field "$tmp/default.info.json" triangles)" = 8658 ]; then pass; else fail "default triangles"; fi
if [ -f "$scenes/utah-teapot/teapot.obj" ]; then
  if [ "$(json_field "$tmp/teapot.obj.info.json" unique_edges)" = 1520 ]; then pass; else fail "teapot edges"; fi
fi

# Bad input: exit code 2 and a message that names the file or option and the problem.
expect_error() {
  local pattern="$1"; shift
  local rc=0
  "$sombra" "$@" > "$tmp/out.txt" 2> "$tmp/err.txt" || rc=$?
  if [ "$rc" = 2 ] && grep -q -- "$pattern" "$tmp/err.txt"; then pass
  else fail "'$*' gave exit $rc and: $(cat "$tmp/err.txt")"; fi
}
printf 'v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$tmp/nan.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n' > "$tmp/range.obj"
: > "$tmp/empty.obj"
expect_error "$tmp/missing.obj" info "$tmp/missing.obj"
expect_error "$tmp/nan.obj" info "$tmp/nan.obj"
expect_error "$tmp/range.obj" silhouette "$tmp/range.obj"
expect_error "$tmp/empty.obj" render "$tmp/empty.obj" --out "$tmp/empty"
expect_error "spheres:0x3" info spheres:0x3
expect_error "--light" silhouette default --light 1,2
expect_error "--camera" render default --camera 0,0,0,0,0,0 --out "$tmp/badcam"
expect_error "rt-cpu" render default --method nothing --out "$tmp/badmethod"

echo "cli: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
