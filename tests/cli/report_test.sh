#!/usr/bin/env bash
# bench suites, shards, merge and report end to end on a tiny grid (2 scenes x 2 sizes x 2 methods,
# 3 frames): the grid run whole and as 3 merged shards holds the same configurations; every table
# of the report (Table 4.3 from a quality JSON too) holds the measured numbers; every figure is a
# valid PNG and SVG; the HTML is well-formed; bad suites, overlapping shards and mixed devices are
# refused naming the files.
# Also --ground: a receiver plane under a lone model, which then shows its shadow.
set -euo pipefail
sombra="$1"
scenes="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
python=/usr/bin/python3
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

cat > "$tmp/tiny.json" <<'EOF'
{
  "name": "tiny",
  "frames": 3,
  "repeat": 1,
  "warmup": 1,
  "sizes": ["64x48", "96x64"],
  "methods": ["cssv", {"label": "cube-512", "method": "cube", "options": {"sm-size": 512}}],
  "scenes": [
    {"label": "spheres", "scene": "spheres:2x2:segments=8", "path": "orbit"},
    {"label": "default", "scene": "default", "path": "orbit", "lights": [[2, 12, 3]]}
  ]
}
EOF

"$sombra" bench --suite "$tmp/tiny.json" --csv "$tmp/whole.csv" > "$tmp/whole.log" 2>&1 || fail "bench whole: $(tail -3 "$tmp/whole.log")"
for i in 1 2 3; do
  "$sombra" bench --suite "$tmp/tiny.json" --shard "$i/3" --csv "$tmp/shard$i.csv" > "$tmp/shard$i.log" 2>&1 ||
    fail "bench shard $i/3: $(tail -3 "$tmp/shard$i.log")"
done
grep -q "about .* left" "$tmp/whole.log" || fail "bench printed no progress with the time left"
"$sombra" merge "$tmp/shard3.csv" "$tmp/shard1.csv" "$tmp/shard2.csv" --out "$tmp/merged.csv" > /dev/null || fail "merge"

$python - "$tmp/whole.csv" "$tmp/merged.csv" "$tmp/whole.json" <<'PY' || fail "whole and merged grids differ"
import csv, json, sys
def keys(path):
    with open(path, newline="") as f:
        return [(r["configuration"], r["scene"], r["label"], r["width"], r["height"], r["frame"], r["quantity"])
                for r in csv.DictReader(f)]
whole, merged = keys(sys.argv[1]), keys(sys.argv[2])
configurations = {k[:5] for k in whole}
assert len(configurations) == 8, f"{len(configurations)} configurations, expected 2 scenes x 2 sizes x 2 methods"
assert whole == merged, "merged shards are not the whole grid's rows in its order"
summary = json.load(open(sys.argv[3]))
assert len(summary["configurations"]) == 8 and summary["commit"] and summary["device"], summary.keys()
PY

# Overlapping shards and mixed devices are refused, naming the files and both devices.
if "$sombra" merge "$tmp/shard1.csv" "$tmp/shard1.csv" --out "$tmp/bad.csv" 2> "$tmp/err" ||
   ! grep -q "also in .*shard1.csv" "$tmp/err"; then fail "merge of a shard with itself: $(cat "$tmp/err")"; fi
$python - "$tmp/shard2.csv" "$tmp/other.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
device = rows[0].index("device")
for row in rows[1:]:
    row[device] = "Other GPU, 1 core"
csv.writer(open(sys.argv[2], "w", newline="")).writerows(rows)
PY
if "$sombra" merge "$tmp/shard1.csv" "$tmp/other.csv" --out "$tmp/bad.csv" 2> "$tmp/err" ||
   ! grep -q "Other GPU, 1 core" "$tmp/err" || ! grep -q "shard1.csv" "$tmp/err"; then fail "merge of mixed devices: $(cat "$tmp/err")"; fi
"$sombra" merge "$tmp/shard1.csv" "$tmp/other.csv" --mixed-devices --out "$tmp/mixed.csv" > /dev/null || fail "merge --mixed-devices"

# A bad suite names the file and the key.
sed 's/"frames": 3/"frames": "three"/' "$tmp/tiny.json" > "$tmp/bad.json"
if "$sombra" bench --suite "$tmp/bad.json" --csv "$tmp/bad.csv" 2> "$tmp/err" || ! grep -q "bad.json.*frames" "$tmp/err"; then
  fail "bad suite: $(cat "$tmp/err")"; fi
sed 's/"sm-size": 512/"cube-culling": "sideways"/' "$tmp/tiny.json" > "$tmp/bad.json"
if "$sombra" bench --suite "$tmp/bad.json" --csv "$tmp/bad.csv" 2> "$tmp/err" ||
   ! grep -q "bad.json.*methods\[1\].options.cube-culling" "$tmp/err"; then fail "bad suite option: $(cat "$tmp/err")"; fi

"$sombra" quality default --methods cube --sm-sizes 512,1024 --size 48x32 --out "$tmp/quality" > /dev/null || fail "quality"
"$sombra" report "$tmp/merged.csv" "$tmp/quality/quality.json" --out "$tmp/report" > "$tmp/report.log" 2>&1 ||
  fail "report: $(tail -5 "$tmp/report.log")"
$python - "$tmp/merged.csv" "$tmp/report" "$tmp/quality/quality.json" <<'PY' || fail "report does not hold the measured numbers"
import csv, glob, json, os, sys
import xml.etree.ElementTree as ET
from collections import defaultdict
results, out = sys.argv[1], sys.argv[2]
quality = {(c["method"], str(c["sm_size"])): c for c in json.load(open(sys.argv[3]))["cells"]}
shadow, memory, differing = defaultdict(list), {}, {}
device = ""
for r in csv.DictReader(open(results, newline="")):
    key = (r["label"], r["scene"], f'{r["width"]}x{r["height"]}')
    if r["quantity"] == "shadow":
        shadow[key].append(float(r["value"]))
    memory[key] = int(r["memory_bytes"]) / 1e6
    differing[key] = int(r["differing_pixels"])
    device = r["device"]
means = {k: sum(v) / len(v) for k, v in shadow.items()}

page = ET.parse(os.path.join(out, "index.html")).getroot()  # well-formed, or this raises
tables = {t.get("id"): [["".join(c.itertext()) for c in tr] for tr in t.iter("tr")] for t in page.iter("table")}
def check(name, expected, tolerance):
    """Every cell of table `name` (HTML and CSV) equals expected[(row label, column, size)]."""
    size = name.rsplit("_", 1)[1]
    found = 0
    for source, rows in (("html", tables[name]), ("csv", list(csv.reader(open(os.path.join(out, "tables", name + ".csv")))))):
        header = rows[0]
        for row in rows[1:]:
            for column, cell in zip(header[1:], row[1:]):
                if column == "average":
                    want = sum(expected[(row[0], s, size)] for s in header[1:-1]) / (len(header) - 2)
                else:
                    want = expected[(row[0], column, size)]
                assert abs(float(cell) - want) <= tolerance(source, want), (name, source, row[0], column, cell, want)
                found += 1
    assert found == 2 * 2 * (len(tables[name][0]) - 1), (name, found)
def rounded(source, want):
    """The table CSVs hold the numbers in full, the page rounded as report.py's shown()."""
    return 1e-9 * max(1.0, abs(want)) if source == "csv" else (0.0051 if abs(want) >= 10 else 0.000051)
for size in ("64x48", "96x64"):
    check(f"table_8_{3 if size == '64x48' else 4}_shadow_ms_{size}", means, rounded)
    check(f"table_8_2_memory_{size}", memory, rounded)
    check(f"exactness_{size}", differing, lambda source, want: 0)
bold = [t for t in page.iter("table") if t.get("id") == "table_8_3_shadow_ms_64x48"][0].iter("b")
assert len(list(bold)) == 3, "one fastest value in bold per column (2 scenes and the average)"
for name in ("table_8_6_complexity", "table_4_1_shadow_maps_spheres_64x48"):
    assert name in tables and len(tables[name]) > 1, f"{name} missing"
scores = tables["table_4_3_quality"]
assert len(scores) == 1 + len(quality), scores
for row in scores[1:]:
    cell = quality[(row[2], row[3])]
    for column, key in ((4, "lit_coverage"), (5, "dark_coverage")):
        assert abs(float(row[column]) - cell[key]) <= 0.000051, (row, key, cell[key])
    assert (int(row[6]), int(row[7])) == (cell["missing_shadow"], cell["extra_shadow"]), row
if "llvmpipe" in device:
    assert "software" in "".join(page.itertext()), "no warning that the times come from a software device"

figures = glob.glob(os.path.join(out, "figures", "*.png"))
names = {os.path.basename(f)[:-4] for f in figures}
for prefix in ("fig_8_2", "fig_8_3", "fig_8_4", "fig_8_6", "fig_8_7"):
    assert any(n.startswith(prefix) for n in names), f"no figure {prefix}*: {sorted(names)}"
for png in figures:
    assert open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", png
    svg = ET.parse(png[:-4] + ".svg").getroot()
    assert svg.tag.endswith("svg"), png
PY

"$sombra" report "$tmp/tiny.json" --out "$tmp/bad-report" 2> "$tmp/err" && fail "report of a suite file instead of results"
grep -q "tiny.json" "$tmp/err" || fail "report's error does not name the file: $(cat "$tmp/err")"

# --ground: a lone model gets a receiver plane, and its shadow falls on it.
teapot="$scenes/utah-teapot/teapot.obj"
absent=""
[ -f "$teapot" ] || absent="$teapot"
if [ -z "$absent" ]; then
  plain=$("$sombra" info "$teapot" --json | $python -c 'import json,sys; print(json.load(sys.stdin)["triangles"])')
  ground=$("$sombra" info "$teapot" --ground --json | $python -c 'import json,sys; print(json.load(sys.stdin)["triangles"])')
  [ "$ground" = $((plain + 2)) ] || fail "--ground: $plain triangles without, $ground with"
  for mode in plain ground; do
    flag=(); [ $mode = ground ] && flag=(--ground)
    "$sombra" render "$teapot" --method rt-cpu --size 96x64 "${flag[@]}" --out "$tmp/$mode" > /dev/null || fail "render $mode"
  done
  $python - "$tmp/plain/mask.png" "$tmp/ground/mask.png" <<'PY' || fail "--ground: no more shadow on the plane"
import sys
import matplotlib.image as image
def shadowed(path):
    pixels = image.imread(path)
    return int(((pixels if pixels.ndim == 2 else pixels[..., 0]) < 0.5).sum())
plain, ground = (shadowed(p) for p in sys.argv[1:])
assert ground > plain, (plain, ground)
PY
fi

[ $failures -eq 0 ] || exit 1
# Without the teapot --ground went unchecked: the run ends skipped (exit 77), naming it.
if [ -n "$absent" ]; then echo "SKIPPED: absent, --ground not checked: $absent"; exit 77; fi
echo "report: suites, shards, merge, report and --ground pass"
