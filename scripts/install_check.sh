#!/usr/bin/env bash
# The install as a user gets it: `cmake --install` of a build into a fresh temporary prefix, then
#  - the examples/table2 consumer configured (find_package(gaittune), a fresh build folder), built, run on the
#    installed quadruped, its output checked; its object linked again with `pkg-config --libs gaittune` alone;
#  - the installed gaittune, run from another folder on a copied problem: a missing model is reported relative to
#    the problem file (exit 2), then the tune writes ./outputs/<problem> there and nothing into the prefix;
#  - the installed gaittune started through a symlink finds its default model in the prefix.
# Usage: scripts/install_check.sh --build BUILD_DIR [--keep]   (ctest runs it as the test install_consumer)
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
build="" keep=0
while (($#)); do
  case "$1" in
    --build) build="$(cd "$2" && pwd)"; shift ;;
    --keep) keep=1 ;;
    *) echo "install_check: unknown option $1 (usage: --build BUILD_DIR [--keep])" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$build" ] || { echo "install_check: --build BUILD_DIR: the build folder to install" >&2; exit 2; }
[ -x "$build/gaittune" ] || { echo "install_check: $build/gaittune: not built (build first)" >&2; exit 2; }

tmp="$(mktemp -d "${TMPDIR:-/tmp}/gaittune_install_XXXXXX")"
if ((keep)); then echo "install_check: keeping $tmp"; else trap 'rm -rf "$tmp"' EXIT; fi
prefix="$tmp/prefix"
fail() { echo "install_check: FAIL: $*" >&2; exit 1; }
step() { echo "install_check: [$((SECONDS))s] $*"; }
# run CMD...: runs it with its exit code in rc (set -e stays on for everything else)
run() {
  rc=0
  "$@" || rc=$?
}
# The installed binary must find its data by itself, not through the environment.
unset GAITTUNE_HOME

step "install into $prefix"
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log"
pc="$(find "$prefix" -name gaittune.pc -path '*/pkgconfig/*' | head -n 1)"
[ -n "$pc" ] || fail "no gaittune.pc installed"
libdir="$(dirname "$(dirname "$pc")")"
data="$prefix/share/gaittune"
for f in "$prefix/bin/gaittune" "$data/models/quadruped.urdf" "$data/models/quadruped.yaml" "$data/problems/tiny.yaml" \
  "$data/problems/params/hand.yaml" "$data/docs/dynamics.md" "$data/README.md" \
  "$prefix/include/gaittune/dynamics/osc_recursive.hpp" "$libdir/cmake/gaittune/gaittuneConfig.cmake" \
  "$libdir/cmake/gaittune/gaittuneConfigVersion.cmake" "$libdir/cmake/gaittune/gaittuneBullet.cmake"; do
  [ -f "$f" ] || fail "not installed: ${f#"$prefix"/}"
done
for layer in dynamics io sim control tune cycle; do
  [ -f "$libdir/libgaittune_$layer.a" ] || fail "not installed: libgaittune_$layer.a"
done
[ ! -e "$data/models/test" ] || fail "the test models were installed"

step "pkg-config"
export PKG_CONFIG_PATH="$libdir/pkgconfig"
version="$("$prefix/bin/gaittune" --version | tr -d '[:space:]')"
[ "$(pkg-config --modversion gaittune)" = "${version#gaittune}" ] ||
  fail "gaittune.pc version $(pkg-config --modversion gaittune), gaittune --version $version"
pc_include="$(pkg-config --variable=includedir gaittune)"
[ -f "$pc_include/gaittune/dynamics/osc_recursive.hpp" ] || fail "gaittune.pc includedir $pc_include has no headers"
pc_libs="$(pkg-config --libs gaittune)"
[[ "$pc_libs" == *-lgaittune_dynamics* && "$pc_libs" == *-lurdfdom_model* && "$pc_libs" == *-lassimp* ]] ||
  fail "pkg-config --libs gaittune: $pc_libs"

step "configure and build examples/table2 against the install"
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Paths inside $tmp hashed relative to it: the next run's fresh prefix and build folder reuse the cache.
  export CCACHE_BASEDIR="$tmp"
fi
exbuild="$tmp/table2-build"
cmake -S "$src/examples/table2" -B "$exbuild" "${generator[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$tmp/configure.log" 2>&1 ||
  { cat "$tmp/configure.log" >&2; fail "examples/table2 does not configure against the install"; }
found="$(sed -n 's/^gaittune_DIR:PATH=//p' "$exbuild/CMakeCache.txt")"
[ "$(cd "$found" && pwd)" = "$(cd "$libdir/cmake/gaittune" && pwd)" ] || fail "find_package(gaittune) found $found"
cmake --build "$exbuild" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log" >&2; fail "examples/table2 does not build"; }

step "run table2 on the installed quadruped"
run "$exbuild/table2" "$data/models/quadruped.urdf" >"$tmp/table2.out"
cat "$tmp/table2.out"
[ "$rc" = 0 ] || fail "table2 exit $rc"
grep -q "^task body lf_shank_link, n = 18, 3 feet pinned$" "$tmp/table2.out" || fail "table2: no task-body line"
# Lambda~: 6 rows of 6 numbers, with a positive diagonal (a task-space inertia)
awk '/^Lambda~/ {r = 1; next} r >= 1 && r <= 6 {if (NF != 6 || $r + 0 <= 0) bad = 1; r++} END {exit bad || r != 7}' \
  "$tmp/table2.out" || fail "table2: Lambda~ is not 6 x 6 with a positive diagonal"
# the differences to the closed form as printed, each a number below its bound
awk '$1 == "Table" && $2 == "2" {n++; if (!($4 + 0 < 1e-5 && $6 + 0 < 1e-4 && $4 ~ /^[0-9]/ && $6 ~ /^[0-9]/)) bad = 1}
     $1 == "Table" && $2 == "1" {n++; if (!($4 + 0 < 1e-9 && $6 + 0 < 1e-9 && $4 ~ /^[0-9]/ && $6 ~ /^[0-9]/)) bad = 1}
     END {exit bad || n != 2}' "$tmp/table2.out" || fail "table2: differences to the closed form missing or too large"
grep -q "^agrees with the closed form$" "$tmp/table2.out" || fail "table2: no verdict"
# bad input: the file named, exit 2
run "$exbuild/table2" "$tmp/nothing.urdf" >/dev/null 2>"$tmp/table2.err"
if [ "$rc" != 2 ] || ! grep -q "nothing.urdf" "$tmp/table2.err"; then
  fail "table2 on a missing URDF: exit $rc, $(cat "$tmp/table2.err")"
fi

step "link table2 with pkg-config --libs alone"
obj="$(find "$exbuild" -name 'main.cpp.o' | head -n 1)"
# shellcheck disable=SC2086
c++ "$obj" $pc_libs -o "$tmp/table2-pc" || fail "the table2 object does not link with pkg-config --libs gaittune"
"$tmp/table2-pc" "$data/models/quadruped.urdf" | grep -q "^agrees with the closed form$" || fail "table2-pc"

step "installed gaittune on a copied problem, from another folder"
work="$tmp/work"
mkdir -p "$work"
cp "$data/problems/tiny.yaml" "$work/"
cp -r "$data/problems/params" "$work/"
cd "$work"
run "$prefix/bin/gaittune" tune tiny.yaml --quiet >/dev/null 2>"$tmp/tune.err"
cat "$tmp/tune.err"
# tiny.yaml says model: ../models/quadruped.urdf, which from $work is $tmp/models/quadruped.urdf (no such file)
[ "$rc" = 2 ] || fail "a copied problem without its model: exit $rc (expected 2)"
for s in "tiny.yaml: model:" "'../models/quadruped.urdf' is relative to the problem file's folder $work" \
  "$tmp/models/quadruped.urdf"; do
  grep -qF "$s" "$tmp/tune.err" || fail "the missing-model error does not say: $s"
done
[ ! -e "$work/outputs" ] || fail "a refused tune wrote $work/outputs"
# The model given as the installed one, a budget of 3 evaluations: a few seconds.
sed -i -e "s|^model: .*|model: $data/models/quadruped.urdf|" -e "s|max_evaluations: .*|max_evaluations: 3|" tiny.yaml
run "$prefix/bin/gaittune" tune tiny.yaml >"$tmp/tune.out" 2>"$tmp/tune.err"
[ "$rc" = 0 ] || { cat "$tmp/tune.out" "$tmp/tune.err"; fail "installed gaittune tune: exit $rc"; }
for f in best.yaml study.sqlite summary.md convergence.csv; do
  [ -s "$work/outputs/tiny/$f" ] || fail "tune did not write ./outputs/tiny/$f"
done
grep -q "^ *stance.k_roll: [0-9]" "$work/outputs/tiny/best.yaml" || fail "best.yaml has no tuned parameter"
[ -z "$(find "$prefix" -name outputs)" ] || fail "tune wrote into the prefix: $(find "$prefix" -name outputs)"

step "installed gaittune through a symlink: the default model is the prefix's"
ln -s "$prefix/bin/gaittune" "$tmp/gt"
"$tmp/gt" simulate --duration 0.05 --out sim --no-plots >/dev/null
grep -qF "\"model\": \"$data/models/quadruped.urdf\"" sim/summary.json ||
  fail "simulate's default model is not the installed one: $(grep '"model"' sim/summary.json)"

step "OK (install $(du -sh "$prefix" | cut -f1))"
