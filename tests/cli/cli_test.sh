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
missing=()  # scenes of $scenes that are absent: the run ends skipped (exit 77) naming them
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

for spec in default cube-edge box spheres:3x2:segments=8 random-spheres:5 hairball:4; do
  check_scene "$spec" "$(echo "$spec" | tr ':' '_')"
done
for file in sponza-dabrovic/sponza.obj sibenik/sibenik.obj conference/conference.obj \
            stanford-dragon/dragon_vrip.ply stanford-dragon/dragon_vrip_res4.ply \
            stanford-bunny/bunny-glmark2-closed.obj utah-teapot/teapot.obj; do
  if [ ! -f "$scenes/$file" ]; then missing+=("$scenes/$file"); continue; fi
  check_scene "$scenes/$file" "$(basename "$file")"
done

# The Vulkan methods give one mask per method; the stencil methods must agree exactly, with
# z-fail and with z-pass.
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR"
for method in rt cssv cpusv; do
  if "$sombra" render default --method "$method" --size 96x64 --out "$tmp/gpu_$method" > /dev/null &&
     [ -s "$tmp/gpu_$method/mask.png" ] && [ -s "$tmp/gpu_$method/shaded.png" ]; then pass
  else fail "render --method $method"; fi
done
if cmp -s "$tmp/gpu_cssv/mask.png" "$tmp/gpu_cpusv/mask.png"; then pass; else fail "cssv and cpusv masks differ"; fi
if "$sombra" render default --method cssv --counting zfail --size 96x64 --out "$tmp/gpu_zfail" > /dev/null &&
   cmp -s "$tmp/gpu_cssv/mask.png" "$tmp/gpu_zfail/mask.png"; then pass; else fail "cssv --counting zfail mask differs"; fi
# The per-sample methods' flags reach them from the command line: cptsv with its options (every
# triangle traversed) is ptsv's mask (the closed parts' back faces dropped), and dpsv gives one
# mask in two processes. (That each option keeps the mask, in one process, is GpuPtsv's,
# GpuCptsv's, GpuMtsv's and GpuDpsv's, and the option matrix's.)
if "$sombra" render default --method ptsv --ptsv-branching 8 --size 96x64 --out "$tmp/ptsv8" > /dev/null &&
   "$sombra" render default --method cptsv --cptsv-memory-reduction off --ptsv-branching 16 --ptsv-closed-parts off --size 96x64 --out "$tmp/cptsv-off" > /dev/null &&
   cmp -s "$tmp/ptsv8/mask.png" "$tmp/cptsv-off/mask.png"; then pass
else fail "cptsv's mask differs from ptsv's"; fi
if "$sombra" render default --method dpsv --size 96x64 --out "$tmp/dpsv1" > /dev/null &&
   "$sombra" render default --method dpsv --dpsv-traversal hybrid --size 96x64 --out "$tmp/dpsv2" > /dev/null &&
   cmp -s "$tmp/dpsv1/mask.png" "$tmp/dpsv2/mask.png"; then pass
else fail "dpsv masks differ between processes and traversals"; fi

# Shadow maps render too, from every subcommand.
for method in sm cube dpsm; do
  if "$sombra" render default --method "$method" --sm-size 256 --size 96x64 --out "$tmp/gpu_$method" > /dev/null &&
     [ -s "$tmp/gpu_$method/mask.png" ]; then pass
  else fail "render --method $method"; fi
done

# compare: every precise method against the reference, exact away from shadow boundaries and
# scoring at least 0.999 lit and dark coverage; also with the light on an edge of the box
# (docs/EXACTNESS.md). Shadow maps are scored, not checked.
compare_exact() {
  local out="$1"
  shift
  if "$sombra" compare "$@" --out "$out" > /dev/null; then
    for method in $(/usr/bin/python3 -c 'import json,sys; print(" ".join(json.load(open(sys.argv[1]))["methods"]))' "$out/compare.json"); do
      verdict=$(/usr/bin/python3 -c 'import json,sys; m=json.load(open(sys.argv[1]))["methods"][sys.argv[2]]; print("ok" if not m["precise"] or (m["differing_elsewhere"] == 0 and min(m["lit_coverage"], m["dark_coverage"]) >= 0.999) else m)' "$out/compare.json" "$method")
      if [ "$verdict" = ok ] && [ -s "$out/$method/difference.png" ]; then pass
      else fail "compare $* $method: $verdict"; fi
    done
  else
    fail "compare $*"
  fi
}
compare_exact "$tmp/compare" default --size 128x72
compare_exact "$tmp/compare_edge" box --light 0,2,1 --size 96x64

# quality: a row per method and size in the CSV, a cell and an image each in the JSON.
if "$sombra" quality default --methods cube,dpsm --sm-sizes 256,512 --size 96x64 --out "$tmp/quality" > /dev/null &&
   [ "$(wc -l < "$tmp/quality/quality.csv")" = 5 ] && [ -s "$tmp/quality/dpsm_512.png" ] &&
   [ "$(/usr/bin/python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["cells"]))' "$tmp/quality/quality.json")" = 4 ]; then pass
else fail "quality"; fi

# bench: a tidy CSV row per method, frame and stage, a summary per method.
printf '# x,y,z,vx,vy,vz,ux,uy,uz
0,4,12,0,-0.3,-1,0,1,0
6,4,8,-0.5,-0.3,-1,0,1,0
8,5,0,-1,-0.4,0,0,1,0
' > "$tmp/path.csv"
bench_frames() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import csv, json, sys
frames = {}
for row in csv.DictReader(open(sys.argv[1], newline="")):
    frames.setdefault(row["method"], set()).add(int(row["frame"]))
summary = json.load(open(sys.argv[2]))
print(sorted((m, len(f)) for m, f in frames.items()), sorted(c["method"] for c in summary["configurations"]))
PY
}
if "$sombra" bench default --methods rt-cpu,cssv --flythrough "$tmp/path.csv" --frames 5 --repeat 2 --warmup 1 \
     --size 96x64 --csv "$tmp/bench/frames.csv" > /dev/null &&
   [ "$(bench_frames "$tmp/bench/frames.csv" "$tmp/bench/frames.json")" = "[('cssv', 5), ('rt-cpu', 5)] ['cssv', 'rt-cpu']" ]; then pass
else fail "bench --flythrough"; fi
if "$sombra" bench default --methods rt --orbit --frames 3 --size 64x64 --csv "$tmp/orbit.csv" > /dev/null &&
   [ "$(bench_frames "$tmp/orbit.csv" "$tmp/orbit.json")" = "[('rt', 3)] ['rt']" ]; then pass; else fail "bench --orbit"; fi

# Several lights: --light repeated and --lights FILE give a mask per light, each the mask of that
# light alone; compare checks each against the reference; bench times each.
printf '# x,y,z[,w]\n\n5,8,3\n 0.4,1,0.3,0 \n' > "$tmp/lights.txt"
if "$sombra" render --light 0,10,0 default --method cssv --lights "$tmp/lights.txt" --size 96x64 --out "$tmp/ml" > /dev/null &&
   [ "$(/usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(len(d["lights"]), len(d["per_light"]), [round(v, 3) for v in d["lights"][2]])' "$tmp/ml/render.json")" = "3 3 [0.4, 1.0, 0.3, 0.0]" ] &&
   "$sombra" render default --method cssv --light 5,8,3 --size 96x64 --out "$tmp/ml1" > /dev/null &&
   cmp -s "$tmp/ml/mask_1.png" "$tmp/ml1/mask.png" && ! cmp -s "$tmp/ml/mask_0.png" "$tmp/ml/mask_1.png"; then pass
else fail "render with three lights"; fi
if "$sombra" compare default --methods rt-cpu,cssv,hssv --light 0,10,0 --lights "$tmp/lights.txt" --size 96x64 --out "$tmp/mlc" > /dev/null &&
   [ "$(/usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1]))["methods"]; print([(len(m["per_light"]), sum(l["differing_elsewhere"] for l in m["per_light"]), m["differing_elsewhere"]) for m in d.values()])' "$tmp/mlc/compare.json")" = "[(3, 0, 0), (3, 0, 0), (3, 0, 0)]" ] &&
   [ -s "$tmp/mlc/hssv/difference_2.png" ]; then pass
else fail "compare with three lights"; fi
if "$sombra" bench default --methods rt-cpu,cssv --light 0,10,0 --light 5,8,3 --orbit --frames 2 --size 64x64 --csv "$tmp/mlb.csv" > /dev/null &&
   [ "$(/usr/bin/python3 - "$tmp/mlb.csv" "$tmp/mlb.json" <<'PY'
import csv, json, sys
quantities = sorted({(r["method"], r["quantity"]) for r in csv.DictReader(open(sys.argv[1], newline="")) if r["quantity"].startswith("shadow_light")})
summary = json.load(open(sys.argv[2]))["configurations"]
print(quantities, [(c["method"], len(c["lights"]), c["differing_pixels"]) for c in summary])
PY
)" = "[('cssv', 'shadow_light0'), ('cssv', 'shadow_light1'), ('rt-cpu', 'shadow_light0'), ('rt-cpu', 'shadow_light1')] [('rt-cpu', 2, 0), ('cssv', 2, 0)]" ]; then pass
else fail "bench with two lights"; fi

# Moving scenes: --time moves render's scene (time 0 is the still scene byte for byte); bench moves
# it along the path, times the update and checks every frame against the referee of the moved scene.
if "$sombra" render spheres:3x2:segments=8:orbit --method cssv --size 96x64 --out "$tmp/orbit0" > /dev/null &&
   "$sombra" render spheres:3x2:segments=8 --method cssv --size 96x64 --out "$tmp/still" > /dev/null &&
   "$sombra" render spheres:3x2:segments=8:orbit --method cssv --time 1.3 --size 96x64 --out "$tmp/orbit13" > /dev/null &&
   cmp -s "$tmp/orbit0/mask.png" "$tmp/still/mask.png" && ! cmp -s "$tmp/orbit0/mask.png" "$tmp/orbit13/mask.png"; then pass
else fail "render --time"; fi
if "$sombra" bench hairball:4:wave --methods rt-cpu,cssv,rt --frames 3 --fps 2 --check-every 1 --size 64x48 --csv "$tmp/wave.csv" > /dev/null &&
   [ "$(/usr/bin/python3 - "$tmp/wave.csv" "$tmp/wave.json" <<'PY'
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
checked = sorted((r["method"], int(r["frame"]), r["value"]) for r in rows if r["quantity"] == "differing_pixels")
updates = sorted({(r["method"], int(r["frame"])) for r in rows if r["quantity"] == "update"})
summary = json.load(open(sys.argv[2]))["configurations"]
print(checked == sorted((m, f, "0") for m in ("rt-cpu", "cssv", "rt") for f in range(3)), len(updates),
      [c["differing_pixels"] for c in summary])
PY
)" = "True 9 [0, 0, 0]" ]; then pass
else fail "bench of a moving scene"; fi

# A glTF's node animation (tests/python/animated_gltf.py): --time poses it, up to 1 s exactly the
# box's corners plus (1, 2 t, 0), so the mask is the hand-posed OBJ's; a turned pose keeps the
# precise methods exact.
/usr/bin/python3 "$(dirname "$0")/../python/animated_gltf.py" "$tmp/box.gltf" 0.5 "$tmp/box05.obj"
box_view=(--light 2,8,3 --camera 0,4,12,0,-0.3,-1 --size 96x64)
if "$sombra" render "$tmp/box.gltf" --method cssv --time 0.5 "${box_view[@]}" --out "$tmp/gltf05" > /dev/null &&
   "$sombra" render "$tmp/box05.obj" --method cssv "${box_view[@]}" --out "$tmp/obj05" > /dev/null &&
   "$sombra" render "$tmp/box.gltf" --method cssv "${box_view[@]}" --out "$tmp/gltf0" > /dev/null &&
   cmp -s "$tmp/gltf05/mask.png" "$tmp/obj05/mask.png" && ! cmp -s "$tmp/gltf0/mask.png" "$tmp/gltf05/mask.png"; then pass
else fail "render of a glTF's node animation at --time 0.5"; fi
compare_exact "$tmp/gltf2" "$tmp/box.gltf" --time 2 --methods cssv,ptsv,rt "${box_view[@]}"

# octree: a build writes its cache, info reads it back with the same counts, a corrupt cache is
# reported and rebuilt, and analyze gives the Table 7.1 columns.
if "$sombra" octree build default --octree-depth 3 --cache "$tmp/d3.octree" --json > "$tmp/octree.json" 2> /dev/null &&
   [ -s "$tmp/d3.octree" ] &&
   "$sombra" octree info default --octree-depth 3 --cache "$tmp/d3.octree" --json > "$tmp/octree_info.json" 2> /dev/null &&
   [ "$(json_field "$tmp/octree.json" groups)" = "$(json_field "$tmp/octree_info.json" groups)" ]; then pass
else fail "octree build/info"; fi
# Without --cache the cache goes to the user's cache directory, not the working directory.
if (cd "$tmp" && XDG_CACHE_HOME="$tmp/xdg" "$sombra" octree build default --octree-depth 3 > /dev/null 2>&1) &&
   ls "$tmp"/xdg/sombra/default-*.d3.*.octree > /dev/null 2>&1 && ! ls "$tmp"/*.octree 2> /dev/null | grep -qv "d3.octree"; then pass
else fail "default octree cache not in XDG_CACHE_HOME: $(ls "$tmp" "$tmp/xdg/sombra" 2>&1)"; fi
printf 'garbage' > "$tmp/bad.octree"
if "$sombra" octree info default --octree-depth 3 --cache "$tmp/bad.octree" > /dev/null 2> "$tmp/err.txt" &&
   grep -q "bad.octree: truncated" "$tmp/err.txt"; then pass; else fail "corrupt octree cache: $(cat "$tmp/err.txt")"; fi
if "$sombra" octree analyze default --octree-depth 3 --cache "$tmp/d3.octree" 2> /dev/null | grep -q "Pot %"; then pass
else fail "octree analyze"; fi

# Exact counts for the default scene: 3x3 spheres of 960 triangles, fin, open box, ground.
if [ "$(json_field "$tmp/default.info.json" triangles)" = 8658 ]; then pass; else fail "default triangles"; fi
# Its closed parts: the 9 spheres are eligible; the fin, the open box and the ground are open. A
# directional light drops exactly half of each sphere's 960 triangles.
if "$sombra" info default --closed-parts --light 0.3,1,0.2,0 --json > "$tmp/closed.json" &&
   [ "$(/usr/bin/python3 -c 'import json,sys; c = json.load(open(sys.argv[1]))["closed_parts"]
print(c["eligible_parts"], c["eligible_triangles"], c["not_eligible"]["open-edge"], c["lights"][0]["dropped_triangles"])' \
     "$tmp/closed.json")" = "9 8640 3 4320" ]; then pass
else fail "info --closed-parts"; fi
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
expect_error "silhouette takes one light, 2 were given" silhouette default --light 0,10,0 --light 1,9,0
printf '0,10,0\n1,2\n' > "$tmp/badlights.txt"
expect_error "badlights.txt: line 2: expected x,y,z\[,w\]" render default --lights "$tmp/badlights.txt" --out "$tmp/badlights"
expect_error "nolights.txt: cannot read the lights file" compare default --lights "$tmp/nolights.txt" --out "$tmp/nolights"
expect_error "w must be >= 0" render default --light 0,10,0,-1 --out "$tmp/negw"
expect_error "--camera" render default --camera 0,0,0,0,0,0 --out "$tmp/badcam"
expect_error "rt-cpu" render default --method nothing --out "$tmp/badmethod"
expect_error "--counting" render default --method rt --counting zpass --out "$tmp/badcounting"
expect_error "--methods" compare default --methods cssv,warp --out "$tmp/badcompare"
expect_error "--methods: no method given" compare default --methods "" --out "$tmp/nomethods"
expect_error "--methods: no method given" bench --suite quick --methods ""
expect_error "--time: scene default has no motion" render default --method cssv --time 1
# A number out of float's range is refused as such, not as "not a finite number".
expect_error "--light: '1e-45' underflows float" render default --light 0,10,1e-45 --out "$tmp/underflow"
expect_error "--camera: '1e39' overflows float" render default --camera 0,1,1e39,0,0,-1 --out "$tmp/overflow"
expect_error "--depth-bias: '1e-40' underflows float" render default --method cube --depth-bias 1e-40 --out "$tmp/tinybias"
# An unknown file lists every procedural scene; the sphere segments are stated as the usage states them.
expect_error "stack:N, cube-edge, box, default)" info "$tmp/nosuch.obj"
expect_error "segments=3 is not an even S >= 4; expected spheres:NxM\[:segments=S\] with N, M >= 1 and even S >= 4" \
  info spheres:2x2:segments=3
printf '0,0,0,0,0,-1,0,1\n' > "$tmp/short.csv"
expect_error "$tmp/short.csv" bench default --methods cssv --flythrough "$tmp/short.csv"
expect_error "$tmp/nopath.csv" bench default --methods cssv --flythrough "$tmp/nopath.csv"
expect_error "--disable-feature" render default --method rt --disable-feature warpDrive --out "$tmp/badfeature"
# Options are checked against the schema and against the methods that take them.
expect_error "--algorithm" render default --method rt-cpu --algorithm bogus --kernel nope --out "$tmp/bogus"
expect_error "method rt-cpu does not take --kernel" render default --method rt-cpu --kernel simd --out "$tmp/unused"
expect_error "none of the methods rt, cssv take --algorithm" compare default --methods rt,cssv --algorithm naive --out "$tmp/unused2"
expect_error "--sm-size" render default --method cube --sm-size 300 --out "$tmp/badsize"
expect_error "--sm-size" render default --method cube --sm-size 16384 --out "$tmp/bigsize"
expect_error "--spot-direction" render default --method sm --spot-direction 0,0,0 --out "$tmp/baddir"
expect_error "method cssv does not take --cube-culling" render default --method cssv --cube-culling none --out "$tmp/badcull"
expect_error "--methods" quality default --methods cssv --out "$tmp/badquality"
expect_error "--ptsv-branching" render default --method ptsv --ptsv-branching 12 --out "$tmp/badbranching"
expect_error "method cssv does not take --ptsv-branching" render default --method cssv --ptsv-branching 8 --out "$tmp/unused3"
expect_error "--memory-budget: cptsv needs .* bytes.*over the budget of 1 MiB" render default --method cptsv --memory-budget 1 --out "$tmp/budget"
expect_error "--cptsv-memory-reduction: sometimes not in {auto,on,off}" render default --method cptsv --cptsv-memory-reduction sometimes --out "$tmp/badreduction"
expect_error "method ptsv does not take --cptsv-memory-reduction" render default --method ptsv --cptsv-memory-reduction on --out "$tmp/unused4"
expect_error "dpsv needs .* bytes.*TOP tree.*over the budget of 1 MiB" render spheres:6x6 --method dpsv --memory-budget 1 --out "$tmp/dpsvbudget"
expect_error "method cssv does not take --dpsv-traversal" render default --method cssv --dpsv-traversal hybrid --out "$tmp/unused5"
# sombra methods decides from the traits: a disabled feature is named, nothing else is tried.
if "$sombra" methods --json --disable-feature tessellationShader > "$tmp/methods.json" &&
   [ "$(/usr/bin/python3 -c 'import json,sys; d={m["method"]: m for m in json.load(open(sys.argv[1]))["methods"]}; print(d["tssv"]["missing_features"], d["cssv"]["runs"], d["rt-cpu"]["family"], d["cssv"]["options"], [d[m]["precise"] for m in ("rt", "cssv", "sm", "cube", "dpsm")])' "$tmp/methods.json")" = "['tessellationShader'] True reference ['--counting', '--volume-counter', '--scissor', '--extrusion', '--gbuffer-planes', '--shading-group'] [True, True, False, False, False]" ]; then pass
else fail "methods --json: $(cat "$tmp/methods.json")"; fi
# The light-space grid methods: ofts' coverage paths are reported (auto and raster), a grid
# size out of range and an unknown coverage are input errors.
if "$sombra" methods --json > "$tmp/grid_methods.json" &&
   [ "$(/usr/bin/python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); d={m["method"]: m for m in j["methods"]}; print(d["dpm"]["family"], d["dpm"]["options"], d["ofts"]["options"], d["dpm"]["runs"], j["ofts_coverage"].split(";")[0])' "$tmp/grid_methods.json")" = "light-space-grid ['--dpm-size', '--dpm-closed-parts', '--gbuffer-planes', '--shading-group'] ['--ofts-size', '--ofts-depth-bound', '--ofts-coverage', '--ofts-heat-size', '--ofts-reprojection-threshold', '--ofts-reprojection-rectangles', '--ofts-closed-parts', '--gbuffer-planes', '--shading-group'] True compute" ]; then pass
else fail "methods --json (light grids): $(cat "$tmp/grid_methods.json")"; fi
expect_error "--dpm-size: 100 texels per face is not a power of two" render default --method dpm --dpm-size 100 --out "$tmp/baddpm"
expect_error "--ofts-size: 8192 texels per face" render default --method ofts --ofts-size 8192 --out "$tmp/badofts"
expect_error "--ofts-coverage" render default --method ofts --ofts-coverage mesh --out "$tmp/badofts"
# Coordinates far from the origin: info warns when float keeps few steps across the shortest edge.
printf 'v 1048576 0 0\nv 1048576.25 0 0\nv 1048576 0 0.5\nf 1 2 3\n' > "$tmp/far.obj"
if "$sombra" info "$tmp/far.obj" > /dev/null 2> "$tmp/far.err" && grep -q "shortest edge (0.25) spans only 2 steps" "$tmp/far.err" &&
   "$sombra" info default > /dev/null 2> "$tmp/near.err" && [ ! -s "$tmp/near.err" ]; then pass
else fail "far-from-origin warning: $(cat "$tmp/far.err" "$tmp/near.err")"; fi
# A PLY header cut short: sombra's reader says where; Assimp's PLY importer never returns on it,
# and the watchdog stops it.
truncated="$(dirname "$0")/../scene/regressions/truncated-header.ply"
expect_error "truncated-header.ply: line 3 of the PLY header: the file ends" info "$truncated"
expect_error "truncated-header.ply: Assimp's Stanford Polygon Library (PLY) Importer did not return within 1 s" \
  silhouette "$truncated" --importer assimp --import-timeout 1

# A method the device cannot run says which feature it lacks (exit 1), never renders around it.
rc=0
"$sombra" render default --method rt --disable-feature rayQuery --size 32x32 --out "$tmp/noray" > /dev/null 2> "$tmp/err.txt" || rc=$?
if [ "$rc" = 1 ] && grep -q "needs rayQuery" "$tmp/err.txt" && [ ! -e "$tmp/noray/mask.png" ]; then pass
else fail "rt without ray queries gave exit $rc and: $(cat "$tmp/err.txt")"; fi

# The OpenCL silhouette kernel dumps the threads kernel's silhouette line for line; with no OpenCL
# platform (the ICD loader pointed at an empty vendor directory) it says so (exit 1).
if "$sombra" silhouette default --kernel opencl --dump "$tmp/opencl.csv" > /dev/null &&
   "$sombra" silhouette default --kernel threads --dump "$tmp/threads.csv" > /dev/null &&
   [ "$(wc -l < "$tmp/opencl.csv")" -gt 1 ] && cmp -s "$tmp/opencl.csv" "$tmp/threads.csv"; then pass
else fail "silhouette --kernel opencl differs from --kernel threads"; fi
mkdir -p "$tmp/no-icd"
rc=0
OCL_ICD_VENDORS="$tmp/no-icd" "$sombra" render default --method cpusv --kernel opencl --size 32x32 --out "$tmp/nocl" \
  > /dev/null 2> "$tmp/err.txt" || rc=$?
if [ "$rc" = 1 ] && grep -q "no OpenCL platform found" "$tmp/err.txt" && [ ! -e "$tmp/nocl/mask.png" ]; then pass
else fail "cpusv --kernel opencl without an OpenCL platform gave exit $rc and: $(cat "$tmp/err.txt")"; fi

echo "cli: $passes passed, $failures failed"
[ "$failures" -eq 0 ] || exit 1
if [ ${#missing[@]} -gt 0 ]; then echo "SKIPPED: absent, not checked: ${missing[*]}"; exit 77; fi
