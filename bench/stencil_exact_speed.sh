#!/usr/bin/env bash
# Issue 26's speed check of the stencil methods' degenerate-case handling: every stencil method on
# the anchor flythrough (../shared/anchor/README.md: spheres.obj, fly.csv, 10 frames, 512x512,
# light 3,12,2,1), one binary without the handling (BEFORE) against one with it (AFTER), alternating
# ROUNDS times; per method the mean total and shadow ms of each binary over the rounds and the
# ratio after / before. What the handling costs per frame: the near plane from the nearest triangle
# (a tree query on the host), the host's check whether z-pass may count each light's view (a few
# tree queries), the G-buffer's depth push (fixed-function), and the float counter's camera count
# read by its mask stage instead of full-screen increments (stack scenes only). Bench rows also
# hold z_fail_lights, the lights --counting auto counted with z-fail (0 along the anchor path).
# Environment: BEFORE and AFTER (sombra binaries; AFTER defaults to build/bin/sombra; BEFORE, e.g.,
# a build of the commit before this branch's first), ANCHOR (default ../shared/anchor), ROUNDS (3),
# METHODS (every stencil method), OUT (out/stencil_exact_speed).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
before="${BEFORE:?set BEFORE to a sombra binary without the handling}"
after="${AFTER:-$root/build/bin/sombra}"
anchor="${ANCHOR:-$root/../shared/anchor}"
rounds="${ROUNDS:-3}"
methods="${METHODS:-cssv,hssv,gssv,vssv,tssv,tssv-triangle-two-pass,tssv-triangle-single-pass,cpusv}"
out="${OUT:-$root/out/stencil_exact_speed}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" "$out"
chmod 700 "$XDG_RUNTIME_DIR"
(cd "$out" && /usr/bin/python3 "$anchor/gen.py" > /dev/null)
echo "load before: $(uptime)"
for round in $(seq 1 "$rounds"); do
  for side in before after; do
    binary="$before"
    [ "$side" = after ] && binary="$after"
    "$binary" bench "$out/spheres.obj" --methods "$methods" --flythrough "$anchor/fly.csv" --frames 10 \
      --size 512x512 --light 3,12,2,1 --json "$out/${side}_$round.json" --csv "$out/${side}_$round.csv" > /dev/null
  done
done
echo "load after: $(uptime)"
/usr/bin/python3 - "$out" "$rounds" <<'EOF'
import json, sys, statistics
out, rounds = sys.argv[1], int(sys.argv[2])
def means(side):
    ms = {}
    for r in range(1, rounds + 1):
        for c in json.load(open(f"{out}/{side}_{r}.json"))["configurations"]:
            ms.setdefault(c["method"], []).append((c["stage_mean_ms"]["total"], c["stage_mean_ms"]["shadow"]))
    return ms
b, a = means("before"), means("after")
print(f"| method ({rounds} rounds, alternating) | total before / after ms | shadow before / after ms | shadow after / before |")
print("|---|---|---|---|")
for m in b:
    tb = statistics.mean(t for t, _ in b[m]); ta = statistics.mean(t for t, _ in a[m])
    sb = statistics.mean(s for _, s in b[m]); sa = statistics.mean(s for _, s in a[m])
    rounds_b = " / ".join(f"{s:.2f}" for _, s in b[m]); rounds_a = " / ".join(f"{s:.2f}" for _, s in a[m])
    print(f"| {m} | {tb:.2f} / {ta:.2f} | {sb:.2f} / {sa:.2f} ({rounds_b} vs {rounds_a}) | {sa / sb:.3f} |")
EOF
