#!/usr/bin/env bash
# Fuzzes the input readers with libFuzzer (clang) + AddressSanitizer + UndefinedBehaviorSanitizer: every target of
# fuzz/ for SECONDS each (default 60), starting from its seed corpus (the folders the CMakeLists names for it).
# A crash leaves the input under build-fuzz/findings/<target>/; copy it to fuzz/regressions/<kind>/ with the fix,
# and the ordinary build's ctest replays it from then on.
# Usage: scripts/fuzz.sh [--seconds N] [--targets "params urdf state problem"] [--jobs J]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=60 targets="params urdf state problem" jobs=1
while (($#)); do
  case "$1" in
    --seconds) seconds="$2"; shift ;;
    --targets) targets="$2"; shift ;;
    --jobs) jobs="$2"; shift ;;
    *) echo "fuzz: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
command -v clang++ >/dev/null || { echo "fuzz: clang++ is needed (apt-get install clang)" >&2; exit 1; }
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGAITTUNE_FUZZ=ON \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
fuzzers=()
for t in $targets; do fuzzers+=("${t}_fuzz"); done
cmake --build build-fuzz -j"$(nproc)" --target "${fuzzers[@]}"

# Seed corpus folders per target: the same as the replay tests' (CMakeLists.txt, fuzz_corpus_<kind>).
declare -A seeds=(
  [params]="problems/params tests/cli/bad_input/params"
  [urdf]="models tests/model/data tests/cli/bad_input/urdf"
  [state]="tests/cli/bad_input/state"
  [problem]="problems tests/cli/bad_input/problem"
)
export ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for t in $targets; do
  work="build-fuzz/corpus/$t" findings="build-fuzz/findings/$t"
  mkdir -p "$work" "$findings"
  dirs=("$work")
  for d in ${seeds[$t]}; do dirs+=("$d"); done
  [ -d "fuzz/regressions/$t" ] && dirs+=("fuzz/regressions/$t")
  echo "fuzz: $t for ${seconds} s" >&2
  # -max_len: the largest seed (a URDF of ~60 kB) plus room to grow; -timeout: a hang is a finding too.
  # With several jobs libFuzzer forks workers that log to fuzz-N.log in the current folder: build-fuzz/$t/.
  parallel=()
  ((jobs > 1)) && parallel=(-jobs="$jobs" -workers="$jobs")
  abs=()
  for d in "${dirs[@]}"; do abs+=("$PWD/$d"); done
  if ! (mkdir -p "build-fuzz/$t" && cd "build-fuzz/$t" && "../${t}_fuzz" -max_total_time="$seconds" -max_len=131072 \
      -timeout=10 "${parallel[@]}" -artifact_prefix="$OLDPWD/$findings/" -print_final_stats=1 "${abs[@]}") \
      2> "build-fuzz/$t.log"; then
    echo "fuzz: $t FOUND A FAILURE (build-fuzz/$t.log, inputs in $findings/)" >&2
    tail -n 40 "build-fuzz/$t.log" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|cov:" "build-fuzz/$t.log" | tail -n 2 >&2
  fi
done
exit $status
