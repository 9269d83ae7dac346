#!/usr/bin/env bash
# Set-up time the pipeline cache saves: `bench/pipeline_cache.sh [METHODS] [SCENE] [ROUNDS]` times
# `sombra render SCENE --method M --size 64x48 --warmup 0` (default: cssv,ptsv on `default`, 3
# rounds), whose few small frames leave device creation, scene load and the method's set-up
# (pipelines included) as the wall time. Each round runs every state in turn, each on a fresh
# cache directory ($XDG_CACHE_HOME, which also holds the driver's own shader cache on Mesa):
#   cold         first run: no pipeline cache file, no driver shader cache
#   warm         second run: both filled by the first
#   sombra only  second run with the driver's disk cache off (MESA_SHADER_CACHE_DISABLE,
#                __GL_SHADER_DISK_CACHE=0): what sombra's VkPipelineCache alone saves
#   driver only  second run with SOMBRA_PIPELINE_CACHE=off: what the driver's own cache saves
#   none         both off
# With SOMBRA_BASELINE=<another sombra binary> its cold and warm runs are timed too (e.g. the
# build before the pipeline cache). Prints the median seconds per method and state, and the warm
# run's pipelines and cache hits (render.json's device_statistics).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sombra="${SOMBRA:-$root/build/bin/sombra}"
methods="${1:-cssv,ptsv}"
scene="${2:-default}"
rounds="${3:-3}"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sombra-runtime}"
mkdir -p "$XDG_RUNTIME_DIR"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg); $sombra; scene $scene; $rounds rounds"
/usr/bin/python3 - "$sombra" "${SOMBRA_BASELINE:-}" "$methods" "$scene" "$rounds" <<'PY'
import json, os, shutil, statistics, subprocess, sys, tempfile, time

sombra, baseline, methods, scene, rounds = sys.argv[1], sys.argv[2], sys.argv[3].split(","), sys.argv[4], int(sys.argv[5])
NO_DRIVER_CACHE = {"MESA_SHADER_CACHE_DISABLE": "true", "__GL_SHADER_DISK_CACHE": "0"}
NO_SOMBRA_CACHE = {"SOMBRA_PIPELINE_CACHE": "off"}
# state: (binary, environment, runs on one fresh directory; the last is timed)
states = {
    "cold": (sombra, {}, 1),
    "warm": (sombra, {}, 2),
    "sombra only": (sombra, NO_DRIVER_CACHE, 2),
    "driver only": (sombra, NO_SOMBRA_CACHE, 2),
    "none": (sombra, {**NO_DRIVER_CACHE, **NO_SOMBRA_CACHE}, 1),
}
if baseline:
    states["baseline cold"] = (baseline, {}, 1)
    states["baseline warm"] = (baseline, {}, 2)

times = {(m, s): [] for m in methods for s in states}
warm = {}
for _ in range(rounds):
    for method in methods:
        for state, (binary, extra, runs) in states.items():
            cache = tempfile.mkdtemp(prefix="sombra-cache-")
            out = tempfile.mkdtemp(prefix="sombra-out-")
            env = {**os.environ, "XDG_CACHE_HOME": cache, **extra}
            for run in range(runs):
                start = time.monotonic()
                subprocess.run([binary, "render", scene, "--method", method, "--size", "64x48", "--warmup", "0",
                                "--out", out], env=env, check=True, stdout=subprocess.DEVNULL)
                seconds = time.monotonic() - start
            times[(method, state)].append(seconds)
            if state == "warm":
                warm[method] = json.load(open(os.path.join(out, "render.json"))).get("device_statistics", {})
            shutil.rmtree(cache)
            shutil.rmtree(out)

print()
print("| method | " + " | ".join(states) + " | pipelines | cache hits (warm) |")
print("|---|" + "---|" * (len(states) + 2))
for method in methods:
    cells = [f"{statistics.median(times[(method, s)]):.2f} s" for s in states]
    stats = warm.get(method, {})
    print(f"| {method} | " + " | ".join(cells) +
          f" | {stats.get('pipelines_created', '')} | {stats.get('pipeline_cache_hits', '')} |")
PY
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
