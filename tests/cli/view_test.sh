#!/usr/bin/env bash
# sombra view under Xvfb: screenshots after --frames N equal the headless render of the same view
# (a frame recorded on the device but where the method doubted: view_check.py recorded) for
# several methods (z-fail and z-pass included), each overlay changes the image where it should, a
# flythrough frame is the render of its keyframe's camera, and without a display the viewer fails
# naming the problem. How frames reach the window is counted: a Vulkan
# method's frames stay on the device (none read back or uploaded), rt-cpu's are uploaded once
# each, overlays read back and upload. An animated scene's frames move (each the render of its
# --time), a paused one does not; some runs are under the validation layer (--validation).
# Exits 77 (skipped) only when xvfb-run is missing.
set -euo pipefail
sombra="$1"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
check="/usr/bin/python3 $here/view_check.py"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
failures=0
passes=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { passes=$((passes + 1)); }
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR"

# No display: a clear error, a non-zero exit, before any window or device.
if env -u DISPLAY -u WAYLAND_DISPLAY "$sombra" view default --frames 1 > /dev/null 2> "$tmp/nodisplay.err"; then
  fail "view without a display exited 0"
elif grep -q "no display: DISPLAY is not set" "$tmp/nodisplay.err"; then pass
else fail "view without a display: $(cat "$tmp/nodisplay.err")"; fi
# Bad options are errors naming the option (exit 2), also without a display.
if env -u DISPLAY "$sombra" view default --overlay shadows --frames 1 > /dev/null 2> "$tmp/overlay.err"; then
  fail "view --overlay shadows exited 0"
elif [ $? = 2 ] && grep -q -- "--overlay: unknown overlay 'shadows'" "$tmp/overlay.err"; then pass
else fail "view --overlay shadows: $(cat "$tmp/overlay.err")"; fi

if ! command -v xvfb-run > /dev/null; then
  echo "SKIP: xvfb-run is not installed (scripts/setup installs xvfb); $passes checks passed"
  exit 77
fi
size=160x120
view_scene() { xvfb-run -a -s "-screen 0 640x480x24" "$sombra" view "$@" > "$tmp/view.out"; }
view() { view_scene default --size "$size" --hide-panel --frames 3 "$@"; }
# The last view's count of how its frames reached the window.
counted() {
  grep -qx "view: $1" "$tmp/view.out" || { echo "expected 'view: $1', got: $(cat "$tmp/view.out")"; return 1; }
}
on_device="3 frames: 3 recorded on the device, 0 read back to host memory, 0 uploaded from it"

# The viewer renders what the CLI renders: the same shaded image, hence the same shadow mask.
# A Vulkan method's frames stay on the device; rt-cpu's are made on the CPU and uploaded.
for args in "rt --validation" "cssv" "cssv --counting zfail" "sm --sm-size 256" "rt-cpu --validation"; do
  name="$(echo "$args" | tr ' ' '_')"
  method_args="${args% --validation}"
  expected="$on_device"
  compared=(recorded "$tmp/$name.png" "$tmp/$name/shaded.png" "$tmp/$name/mask.png" "$tmp/$name/render.json")
  if [ "$method_args" = rt-cpu ]; then
    expected="3 frames: 0 recorded on the device, 0 read back to host memory, 3 uploaded from it"
    compared=(same "$tmp/$name.png" "$tmp/$name/shaded.png" "$tmp/$name/mask.png")
  fi
  # shellcheck disable=SC2086
  if view --method $args --screenshot "$tmp/$name.png" && counted "$expected" &&
     "$sombra" render default --method $method_args --size "$size" --out "$tmp/$name" > /dev/null &&
     $check "${compared[@]}"; then pass
  else fail "view --method $args: screenshot is not the headless render, or its frames took another path"; fi
done

# Overlays: silhouette edges on the dump's projected edges, volume sides over them, the difference
# as compare's difference image.
"$sombra" silhouette default --repeat 1 --dump "$tmp/silhouette.csv" > /dev/null
if view --method cssv --overlay silhouette --screenshot "$tmp/silhouette.png" &&
   counted "3 frames: 0 recorded on the device, 3 read back to host memory, 3 uploaded from it" &&
   $check silhouette "$tmp/cssv.png" "$tmp/silhouette.png" "$tmp/silhouette.csv" "$tmp/cssv/render.json"; then pass
else fail "silhouette overlay"; fi
if view --method cssv --overlay volume --screenshot "$tmp/volume.png" &&
   $check volume "$tmp/cssv.png" "$tmp/volume.png" "$tmp/silhouette.png"; then pass
else fail "volume overlay"; fi
if view --method sm --sm-size 256 --overlay difference --screenshot "$tmp/difference.png" &&
   "$sombra" compare default --methods sm --sm-size 256 --size "$size" --out "$tmp/compare" > /dev/null &&
   $check difference "$tmp/sm_--sm-size_256.png" "$tmp/difference.png" "$tmp/compare/sm/difference.png"; then pass
else fail "difference overlay"; fi

# The octree's root box is the scene's bounds (its thin y axis widened to 1/8 of x): a light low
# over the scene is inside it.
octree_light=1,3,2
if view --method hssv --light "$octree_light" --screenshot "$tmp/hssv.png" &&
   view --method hssv --light "$octree_light" --overlay octree --screenshot "$tmp/octree.png" &&
   "$sombra" render default --method hssv --light "$octree_light" --size "$size" --out "$tmp/hssv" > /dev/null &&
   $check octree "$tmp/hssv.png" "$tmp/octree.png" "$tmp/hssv/render.json"; then pass
else fail "octree overlay"; fi
if view --method cube --sm-size 256 --screenshot "$tmp/cube.png" &&
   view --method cube --sm-size 256 --overlay faces --screenshot "$tmp/faces.png" &&
   $check faces "$tmp/cube.png" "$tmp/faces.png"; then pass
else fail "cube faces overlay"; fi

# A method the device cannot run (here: a feature disabled) is refused, naming the feature.
if xvfb-run -a "$sombra" view default --method rt --disable-feature rayQuery --frames 1 > /dev/null 2> "$tmp/rt.err"; then
  fail "view --method rt without rayQuery exited 0"
elif grep -q "method rt needs rayQuery" "$tmp/rt.err"; then pass
else fail "view --method rt without rayQuery: $(cat "$tmp/rt.err")"; fi

# A flythrough of one keyframe shows exactly that camera.
printf '# x,y,z,vx,vy,vz,ux,uy,uz\n5,4,7,0,0,-1,0,1,0\n' > "$tmp/path.csv"
if view --method cssv --flythrough "$tmp/path.csv" --path-frames 1 --screenshot "$tmp/path.png" &&
   "$sombra" render default --method cssv --camera 5,4,7,0,0,-1,0,1,0 --size "$size" --out "$tmp/path" > /dev/null &&
   $check recorded "$tmp/path.png" "$tmp/path/shaded.png" "$tmp/path/mask.png" "$tmp/path/render.json"; then pass
else fail "view --flythrough: the frame is not the render of the keyframe's camera"; fi

# An animated scene plays: frame K shows --time + K x --frame-time, the render at that time; the
# frames differ; paused, the last frame is the first. rt rebuilds its acceleration structures,
# cssv is set up anew on the moved scene.
moving=spheres:3x3:orbit
animated() { view_scene "$moving" --size "$size" --hide-panel --time 0.5 "$@"; }
for method in rt cssv; do
  if animated --method "$method" --frames 1 --screenshot "$tmp/$method-0.5.png" &&
     animated --method "$method" --frames 3 --frame-time 0.25 --validation --screenshot "$tmp/$method-1.0.png" &&
     counted "$on_device" &&
     animated --method "$method" --frames 3 --frame-time 0.25 --paused --screenshot "$tmp/$method-paused.png" &&
     "$sombra" render "$moving" --method "$method" --time 0.5 --size "$size" --out "$tmp/$method-at-0.5" > /dev/null &&
     "$sombra" render "$moving" --method "$method" --time 1.0 --size "$size" --out "$tmp/$method-at-1.0" > /dev/null &&
     $check recorded "$tmp/$method-0.5.png" "$tmp/$method-at-0.5/shaded.png" "$tmp/$method-at-0.5/mask.png" \
       "$tmp/$method-at-0.5/render.json" &&
     $check recorded "$tmp/$method-1.0.png" "$tmp/$method-at-1.0/shaded.png" "$tmp/$method-at-1.0/mask.png" \
       "$tmp/$method-at-1.0/render.json" &&
     cmp -s "$tmp/$method-paused.png" "$tmp/$method-0.5.png" &&
     ! cmp -s "$tmp/$method-at-0.5/shaded.png" "$tmp/$method-at-1.0/shaded.png"; then pass
  else fail "view $moving --method $method: the frames are not the renders at their times"; fi
done
# A still scene has no time to start at.
if view --method rt --time 1 > /dev/null 2> "$tmp/time.err"; then
  fail "view default --time 1 exited 0"
elif grep -q -- "--time: scene default has no motion" "$tmp/time.err"; then pass
else fail "view default --time 1: $(cat "$tmp/time.err")"; fi

echo "view: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
