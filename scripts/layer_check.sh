#!/usr/bin/env bash
# The layer rule of CONTRIBUTING.md and README.md "Layout" (ctest layers): a layer's sources and headers include only
# the layers below it (siblings neither: sim / control, tune / cycle, mpi / report), Bullet only inside sim, <mpi.h>
# only inside src/mpi, yaml-cpp never in spatial, model or dynamics. The link order of the layer libraries does not
# catch an upward #include of a header-only piece, so this reads the #include lines.
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
declare -A rank=([common]=0 [spatial]=1 [model]=2 [dynamics]=3 [io]=4 [sim]=5 [control]=5 [tune]=6 [cycle]=6
                 [mpi]=7 [report]=7 [cli]=8)
fail=0
bad() { echo "layer_check: $1" >&2; fail=1; }
files() { find "$src/src/$1" "$src/include/gaittune/$1" \( -name '*.cpp' -o -name '*.hpp' \) 2>/dev/null || true; }

for layer in "${!rank[@]}"; do
  for f in $(files "$layer"); do
    rel="${f#"$src"/}"
    for used in $(grep -oE '^#include "gaittune/[a-z]+/' "$f" | sed 's|#include "gaittune/||; s|/||' | sort -u); do
      [ "$used" = "$layer" ] && continue
      [ -n "${rank[$used]+x}" ] || { bad "$rel includes gaittune/$used/, a layer this check does not know"; continue; }
      [ "${rank[$used]}" -lt "${rank[$layer]}" ] || bad "$rel ($layer) includes gaittune/$used/ (not below it)"
    done
    if [ "$layer" != sim ] && grep -qE '^#include <(btBullet|Bullet|LinearMath/|BulletCollision/|BulletDynamics/)' "$f"; then
      bad "$rel ($layer) includes Bullet (only sim may)"
    fi
    if [ "$layer" != mpi ] && grep -qE '^#include <mpi\.h>' "$f"; then bad "$rel ($layer) includes <mpi.h>"; fi
    case "$layer" in
      spatial | model | dynamics)
        if grep -qE '^#include <yaml-cpp' "$f"; then bad "$rel ($layer) includes yaml-cpp"; fi ;;
    esac
  done
done
[ "$fail" = 0 ] || exit 1
echo "layer_check: every layer includes only the layers below it"
