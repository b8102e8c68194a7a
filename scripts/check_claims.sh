#!/usr/bin/env bash
# Keeps docs/claims.md honest (ctest docs_claims): every row's quoted claim must still be on the line of the file
# it cites, and every test it names must exist, so neither a changed doc nor a renamed or deleted test leaves the
# table pointing at nothing. --fix rewrites the line numbers of quotes that only moved (a quote that is gone, or a
# missing test, still fails: that needs a person).
#
# A row: | N | "quoted text" ... | file:line | backing |; in the backing, `Suite.Name` is a gtest test
# (TEST/TEST_F/TEST_P in tests/; `Suite.*` any test of the suite), ctest `name` an add_test of CMakeLists.txt and
# scripts/X a file.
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

fail=0 rows=0
bad() { echo "check_claims: docs/claims.md row $1: $2" >&2; fail=1; }
tests_text="$(grep -rhoE '^TEST(_F|_P)?\([A-Za-z0-9_]+, *[A-Za-z0-9_]+\)' "$src/tests" | sed -E 's/^TEST(_F|_P)?\(([A-Za-z0-9_]+), *([A-Za-z0-9_]+)\)/\2.\3/')"
ctests="$(grep -oE 'add_test\(NAME [A-Za-z0-9_${}]+' "$src/CMakeLists.txt" | sed 's/add_test(NAME //')"
fixes=()

while IFS= read -r line; do
  [[ "$line" =~ ^\|\ ([0-9]+)\ \| ]] || continue
  n="${BASH_REMATCH[1]}"
  rows=$((rows + 1))
  IFS='|' read -r _ _ claim where backing _ <<<"$line"
  where="$(echo "$where" | xargs)"
  quote="$(sed -n 's/^[^"]*"\(.*\)".*$/\1/p' <<<"$claim")"
  [ -n "$quote" ] || { bad "$n" "no quoted text"; continue; }
  file="${where%%:*}" at="${where##*:}"
  [ -f "$src/$file" ] || { bad "$n" "$file: no such file"; continue; }
  found="$(grep -nF -- "$quote" "$src/$file" | cut -d: -f1 | tr '\n' ' ')"
  if [ -z "$found" ]; then
    bad "$n" "\"$quote\" is no longer in $file"
  elif ! [[ " $found" == *" $at "* ]]; then
    first="${found%% *}"
    if [ "$fix" = 1 ]; then
      fixes+=("$n:$file:$at:$first")
    else
      bad "$n" "\"$quote\" is at $file:$first, not :$at (bash scripts/check_claims.sh --fix)"
    fi
  fi
  for t in $(grep -oE '`[A-Z][A-Za-z0-9]*\.([A-Z][A-Za-z0-9]*|\*)`' <<<"$backing" | tr -d '`'); do
    if [ "${t#*.}" = "*" ]; then
      grep -q "^${t%.*}\." <<<"$tests_text" || bad "$n" "no test suite ${t%.*}"
    else
      grep -qx "$t" <<<"$tests_text" || bad "$n" "no test $t"
    fi
  done
  for c in $(grep -oE 'ctest `[A-Za-z0-9_]+`' <<<"$backing" | sed 's/ctest `//; s/`//'); do
    grep -qx "$c" <<<"$ctests" || [[ "$c" == fuzz_corpus_* ]] || bad "$n" "no ctest $c"
  done
  for s in $(grep -oE 'scripts/[A-Za-z0-9_.]+' <<<"$backing"); do
    [ -f "$src/$s" ] || bad "$n" "no file $s"
  done
done <"$claims"

for f in "${fixes[@]+"${fixes[@]}"}"; do
  IFS=: read -r n file old new <<<"$f"
  sed -i -E "s#^(\| $n \|.*\| $file:)$old( \|)#\1$new\2#" "$claims"
  echo "check_claims: row $n: $file:$old -> :$new"
done
[ "$rows" -gt 0 ] || bad 0 "no rows"
[ "$fail" = 0 ] || exit 1
echo "check_claims: $rows rows, every quote where cited and every named test present"
