#!/usr/bin/env bash
# docs/CLI.md against the binary: its method and option tables equal `sombra methods --markdown`
# byte for byte (scripts/cli-docs regenerates them), and every flag of every command's --help is
# documented in it.
set -euo pipefail
sombra="$1"
doc="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$sombra" methods --markdown > "$tmp/generated.md"
/usr/bin/python3 - "$doc" > "$tmp/documented.md" <<'PY'
import sys
doc = open(sys.argv[1]).read()
begin, end = "<!-- sombra methods --markdown: begin -->\n", "<!-- sombra methods --markdown: end -->\n"
if doc.count(begin) != 1 or doc.count(end) != 1:
    sys.exit("docs/CLI.md has not one pair of 'sombra methods --markdown' markers")
sys.stdout.write(doc.split(begin)[1].split(end)[0])
PY
if ! cmp -s "$tmp/generated.md" "$tmp/documented.md"; then
  fail "docs/CLI.md's tables differ from sombra methods --markdown (run scripts/cli-docs):"
  diff "$tmp/documented.md" "$tmp/generated.md" | head -20 || true
fi

for command in info silhouette render compare bench merge report methods quality "octree build" "octree info" \
               "octree analyze" view; do
  # shellcheck disable=SC2086  # "octree build": a command and its subcommand
  "$sombra" $command --help > "$tmp/help.txt"
  for flag in $(grep -oE -- '(^|[ ,])--[a-z][a-z0-9-]*' "$tmp/help.txt" | grep -oE -- '--[a-z0-9-]+' | sort -u); do
    [ "$flag" = --help ] && continue
    grep -qF -- "\`$flag" "$doc" || grep -qE -- "[ \[]$flag( |\]|=|$)" "$doc" || fail "$command $flag is not in docs/CLI.md"
  done
done
[ "$failures" -eq 0 ] && echo "docs/CLI.md matches the binary"
[ "$failures" -eq 0 ]
