#!/usr/bin/env bash
# rt-cpu in real time (issue 32): runs build/bin/cpu_realtime_bench (best of 3 per figure, the
# three scenes at 1920x1080) and prints one table per scene: milliseconds of wall-clock and of
# process CPU time (both cores together), rays per wall-clock second, and for the shadow masks
# their speed over Embree's rtcOccluded1 loop in the same run, by CPU time (which a loaded
# machine disturbs less than wall-clock time).
#   bench/cpu_realtime.sh [BUILD_DIR] [--benchmark_filter=REGEX ...]
# FORMAT=markdown prints Markdown tables (bench/performance.sh's section realtime) instead.
set -euo pipefail
build=${1:-build}
[ $# -gt 0 ] && shift
binary="$build/bin/cpu_realtime_bench"
[ -x "$binary" ] || { echo "cpu_realtime.sh: $binary not found (ninja -C $build cpu_realtime_bench)" >&2; exit 1; }
json=$(mktemp)
trap 'rm -f "$json"' EXIT
[ "${FORMAT:-text}" = markdown ] ||
  echo "commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown), $(nproc) threads," \
       "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), load before: $(cut -d' ' -f1-3 /proc/loadavg)"
GLIBC_TUNABLES=glibc.malloc.hugetlb=1 "$binary" --benchmark_format=json --benchmark_out="$json" \
  --benchmark_out_format=json "$@" > /dev/null
[ "${FORMAT:-text}" = markdown ] || echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/python3 - "$json" "${FORMAT:-text}" <<'EOF'
import json, re, sys
rows = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("aggregate_name") != "min":
        continue
    scene, figure = re.sub(r"/iterations:.*", "", b["run_name"]).split("/", 1)
    rows.setdefault(scene, []).append((figure, b["real_time"], b["cpu_time"], b.get("rays", 0.0), b.get("undecided")))
markdown = sys.argv[2] == "markdown"
for scene, figures in rows.items():
    single = next((cpu for f, _, cpu, _, _ in figures if f == "shadow/embree_single"), None)
    if markdown:
        print(f"\n{scene} at 1920x1080:\n")
        print("| figure | ms (wall) | ms (CPU, both cores) | M rays/s | vs rtcOccluded1 (CPU time) | rays undecided by float |")
        print("|---|---|---|---|---|---|")
    else:
        print(f"\n{scene} (1920x1080)")
        print(f"  {'figure':24} {'ms':>9} {'cpu ms':>9} {'M rays/s':>9} {'vs rtcOccluded1':>16}")
        print(f"  {'':24} {'(wall)':>9} {'(2 cores)':>9}")
    for figure, ms, cpu, rays, undecided in figures:
        rate = f"{rays / ms / 1e3:.1f}" if rays else ""
        ratio = f"{single / cpu:.2f}x" if figure.startswith("shadow/") and single else ""
        if markdown:
            print(f"| `{figure}` | {ms:.1f} | {cpu:.1f} | {rate} | {ratio} | {'' if undecided is None else int(undecided)} |")
        else:
            note = f"  ({int(undecided)} rays undecided by float)" if undecided is not None else ""
            print(f"  {figure:24} {ms:9.1f} {cpu:9.1f} {rate:>9} {ratio:>16}{note}")
EOF
