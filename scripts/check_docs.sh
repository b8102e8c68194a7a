#!/usr/bin/env bash
# The documentation's figures live in docs/results.md (scripts/results.sh writes it) and the other documents point
# to its sections by name: every `results.md#section` link must name a section it has. The repository speaks of the
# project alone: no tracker numbers ("issue 12") in the code, the docs or the problem files.
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
cd "$src"
fail=0
anchors=$(grep -oE '<a id="[a-z0-9-]+"></a>' docs/results.md | sed -E 's/<a id="([^"]+)"><\/a>/\1/' | sort -u)
for ref in $(git ls-files '*.md' | xargs grep -ohE 'results\.md#[a-z0-9-]+' | sed 's/.*#//' | sort -u); do
  grep -qx "$ref" <<<"$anchors" || { echo "check_docs: results.md has no section '$ref' (linked from the docs)" >&2; fail=1; }
done
if git ls-files src include problems docs tests scripts README.md CONTRIBUTING.md models |
  xargs grep -nE '\bissues? [0-9]+\b' 2>/dev/null | grep -v '^scripts/check_docs.sh'; then
  echo "check_docs: tracker numbers above: say what the thing is instead" >&2
  fail=1
fi
[ "$fail" = 0 ] && echo "check_docs: every results.md link has its section; no tracker numbers"
exit "$fail"
