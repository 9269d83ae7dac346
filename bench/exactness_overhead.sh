#!/usr/bin/env bash
# Issue 26's speed goal: the shadow-stage time of each precise method on the anchor flythrough
# (../shared/anchor/README.md: spheres.obj, fly.csv, 10 frames, 512x512, light 3,12,2,1), this tree
# against the commit before the exactness work, side by side in one run: every round runs each
# method with both binaries, alternating which goes first, so that load drifts hit both alike.
# The figure is stage_mean_ms.shadow of bench's JSON (the method's own stages, without G-buffer and
# shading), timed stage by stage; the table gives it per round and the median ratio new / old.
# The old tree is checked out with `git worktree add` under BASE_DIR and built there once (target
# sombra only); later runs reuse it.
# Environment: SOMBRA (this tree's binary, build/bin/sombra), BASE_COMMIT (8c3a15b), BASE_DIR
# (/tmp/sombra-exactness-base: source in src/, build in build/), ANCHOR (../shared/anchor), METHODS
# (every precise method, comma-separated), ROUNDS (3), FRAMES (10), SIZE (512x512), OUT
# (out/exactness_overhead; every JSON of the run is kept).
# A small trial: ROUNDS=1 FRAMES=2 SIZE=128x128 METHODS=cssv,ptsv bench/exactness_overhead.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sombra="${SOMBRA:-$root/build/bin/sombra}"
base_commit="${BASE_COMMIT:-8c3a15b}"
base_dir="${BASE_DIR:-/tmp/sombra-exactness-base}"
anchor="${ANCHOR:-$root/../shared/anchor}"
methods="${METHODS:-cssv,cpusv,hssv,gssv,vssv,tssv,tssv-triangle-two-pass,tssv-triangle-single-pass,ptsv,cptsv,mtsv,dpsv,dpm,ofts,rt}"
rounds="${ROUNDS:-3}"
frames="${FRAMES:-10}"
size="${SIZE:-512x512}"
out="${OUT:-$root/out/exactness_overhead}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" "$out"
chmod 700 "$XDG_RUNTIME_DIR"

base_sombra="$base_dir/build/bin/sombra"
if [ ! -x "$base_sombra" ]; then
  [ -d "$base_dir/src" ] || git -C "$root" worktree add --detach "$base_dir/src" "$base_commit"
  cmake -S "$base_dir/src" -B "$base_dir/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    ${CCACHE_DIR:+-DCMAKE_CXX_COMPILER_LAUNCHER=ccache} > "$out/base_cmake.log"
  ninja -C "$base_dir/build" sombra > "$out/base_build.log"
fi
[ -x "$sombra" ] || { echo "exactness_overhead: $sombra not built (ninja -C build sombra)" >&2; exit 1; }

(cd "$out" && /usr/bin/python3 "$anchor/gen.py" > /dev/null)
start=$(date +%s)
echo "exactness_overhead: $(date -u +%FT%TZ), load average $(cut -d' ' -f1-3 /proc/loadavg)," \
     "new $(git -C "$root" rev-parse --short HEAD), old $(git -C "$root" rev-parse --short "$base_commit")"
# The base commit predates --timing (79d585f) and always timed stage by stage, as --timing stages does.
timing_flags() { if "$1" bench --help | grep -q -- '--timing'; then echo --timing stages; fi; }
read -r -a new_timing <<< "$(timing_flags "$sombra")"
read -r -a old_timing <<< "$(timing_flags "$base_sombra")"
run() {  # which binary method round
  local -a timing=("${old_timing[@]}")
  [ "$1" = new ] && timing=("${new_timing[@]}")
  "$2" bench "$out/spheres.obj" --methods "$3" --flythrough "$anchor/fly.csv" --frames "$frames" --size "$size" \
    --light 3,12,2,1 "${timing[@]}" --no-exactness --json "$out/$1_$3_$4.json" --csv "$out/$1_$3_$4.csv" > /dev/null
}
IFS=, read -r -a list <<< "$methods"
for round in $(seq "$rounds"); do
  for m in "${list[@]}"; do
    if [ $((round % 2)) = 1 ]; then run new "$sombra" "$m" "$round"; run old "$base_sombra" "$m" "$round"
    else run old "$base_sombra" "$m" "$round"; run new "$sombra" "$m" "$round"; fi
  done
done
echo "exactness_overhead: $(( $(date +%s) - start )) s, load average $(cut -d' ' -f1-3 /proc/loadavg); JSON in $out"

/usr/bin/python3 - "$out" "$rounds" "$methods" <<'PY'
import json, statistics, sys
out, rounds, methods = sys.argv[1], int(sys.argv[2]), sys.argv[3].split(",")
def shadow(which, m, r):
    return json.load(open(f"{out}/{which}_{m}_{r}.json"))["configurations"][0]["stage_mean_ms"]["shadow"]
print("\n| method | new shadow ms (per round) | old shadow ms (per round) | new / old (median of rounds) |")
print("|---|---|---|---|")
for m in methods:
    new = [shadow("new", m, r) for r in range(1, rounds + 1)]
    old = [shadow("old", m, r) for r in range(1, rounds + 1)]
    ratio = statistics.median(n / o for n, o in zip(new, old))
    print(f"| {m} | {' / '.join(f'{v:.2f}' for v in new)} | {' / '.join(f'{v:.2f}' for v in old)} | {ratio:.3f} |")
PY
