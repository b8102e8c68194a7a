#!/usr/bin/env bash
# Keeps docs/claims.md honest (ctest docs_claims): every row's quoted claim must still be on the line of the file
# it cites, and every test it names must exist, so neither a changed doc nor a renamed or deleted test leaves the
# table pointing at nothing. --fix rewrites the line numbers of quotes that only moved (a quote that is gone, or a
# missing test, still fails: that needs a person).
#
# A row: | N | "quoted text" ... | file:line | backing | status |; in the backing, `Suite.Name` is a gtest test
# (TEST/TEST_F/TEST_P in tests/; `Suite.*` any test of the suite), ctest `name` an add_test of CMakeLists.txt and
# scripts/X a file. One awk pass: a loaded 2-core machine makes a fork per row slow.
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
claims="$src/docs/claims.md"
fix=0
while [ $# -gt 0 ]; do
  case "$1" in
    --fix) fix=1; shift ;;
    *) echo "check_claims: unknown option $1 (usage: [--fix])" >&2; exit 2 ;;
  esac
done
[ -f "$claims" ] || { echo "check_claims: $claims: missing" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
grep -rhoE '^TEST(_F|_P)?\([A-Za-z0-9_]+, *[A-Za-z0-9_]+\)' "$src/tests" |
  sed -E 's/^TEST(_F|_P)?\(([A-Za-z0-9_]+), *([A-Za-z0-9_]+)\)/\2.\3/' >"$tmp/tests"
grep -oE 'add_test\(NAME [A-Za-z0-9_]+' "$src/CMakeLists.txt" | sed 's/add_test(NAME //' >"$tmp/ctests"

status=0
awk -v src="$src" -v fix="$fix" -v testsFile="$tmp/tests" -v ctestsFile="$tmp/ctests" -v fixed="$tmp/fixed" '
function bad(n, what) { printf "check_claims: docs/claims.md row %s: %s\n", n, what > "/dev/stderr"; failed = 1 }
function load(file,   line, k) {
  if (file in loaded) return loaded[file]
  k = 0
  while ((getline line < (src "/" file)) > 0) text[file, ++k] = line
  close(src "/" file)
  loaded[file] = k
  return k
}
BEGIN {
  while ((getline t < testsFile) > 0) { test[t] = 1; split(t, p, "."); suite[p[1]] = 1 }
  while ((getline t < ctestsFile) > 0) ctest[t] = 1
}
{ out = $0 }
/^\| [0-9]+ \| / {
  rows++
  split($0, cell, " \\| ")
  n = cell[1]; sub(/^\| /, "", n)
  claim = cell[2]; where = cell[3]; backing = cell[4]
  if (!match(claim, /".*"/)) { bad(n, "no quoted text"); print out > fixed; next }
  quote = substr(claim, RSTART + 1, RLENGTH - 2)
  file = where; sub(/:[0-9]+$/, "", file)
  at = where; sub(/^.*:/, "", at)
  lines = load(file)
  if (lines == 0) { bad(n, file ": no such file (or empty)"); print out > fixed; next }
  if (!index(text[file, at + 0], quote)) {
    first = 0
    for (k = 1; k <= lines; k++) if (index(text[file, k], quote)) { first = k; break }
    if (!first) bad(n, "\"" quote "\" is no longer in " file)
    else if (fix) {
      k = index(out, " | " where " | ")
      out = substr(out, 1, k - 1) " | " file ":" first " | " substr(out, k + length(where) + 6)
      printf "check_claims: row %s: %s -> :%s\n", n, where, first
    }
    else bad(n, "\"" quote "\" is at " file ":" first ", not :" at " (bash scripts/check_claims.sh --fix)")
  }
  b = backing
  while (match(b, /`[A-Z][A-Za-z0-9]*\.([A-Z][A-Za-z0-9]*|\*)`/)) {
    t = substr(b, RSTART + 1, RLENGTH - 2); b = substr(b, RSTART + RLENGTH)
    split(t, p, ".")
    if (p[2] == "*") { if (!(p[1] in suite)) bad(n, "no test suite " p[1]) }
    else if (!(t in test)) bad(n, "no test " t)
  }
  b = backing
  while (match(b, /ctest `[A-Za-z0-9_]+`/)) {
    t = substr(b, RSTART + 7, RLENGTH - 8); b = substr(b, RSTART + RLENGTH)
    if (!(t in ctest) && t !~ /^fuzz_corpus_/) bad(n, "no ctest " t)
  }
  b = backing
  while (match(b, /scripts\/[A-Za-z0-9_.]+/)) {
    t = substr(b, RSTART, RLENGTH); b = substr(b, RSTART + RLENGTH)
    if ((getline dummy < (src "/" t)) < 0) bad(n, "no file " t); else close(src "/" t)
  }
}
{ print out > fixed }
END {
  if (!rows) bad(0, "no rows")
  if (!failed) printf "check_claims: %d rows, every quote where cited and every named test present\n", rows
  exit failed
}' "$claims" || status=$?
if [ "$fix" = 1 ] && ! cmp -s "$tmp/fixed" "$claims"; then cp "$tmp/fixed" "$claims"; fi
exit "$status"
