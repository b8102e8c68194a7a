#!/usr/bin/env bash
# kill -9 a small tune at N random moments (seeded), resuming it each time, and check that the final best.yaml is
# bit-identical to an uninterrupted run's (its stages, minus the wall-clock timings of each run: see stages()) and
# that the
# search made exactly the uninterrupted run's calls, in the same order, with the same objectives (convergence.csv).
# Usage: scripts/kill9_resume.sh [--bin build/gaittune] [--trials N (5)] [--seed S (1)] [--evaluations E (30)]
#                                [--kind plain|schedule|cycle (plain)]
# --kind schedule tunes two stages (speeds 1 and 1.5 m/s, the second warm-started from the first's best: a kill
# between stages must resume the right stage); --kind cycle scores the limit cycle in every evaluation (Ceres runs
# inside the evaluation the kill interrupts).
# Exit 0: every trial identical; 1: a difference (printed); 2: bad usage.
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
bin=build/gaittune trials=5 seed=1 evals=30 kind=plain
while (($#)); do
  case "$1" in
    --bin) bin="$2"; shift ;;
    --trials) trials="$2"; shift ;;
    --seed) seed="$2"; shift ;;
    --evaluations) evals="$2"; shift ;;
    --kind) kind="$2"; shift ;;
    *) echo "kill9_resume: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[[ -x "$bin" ]] || { echo "kill9_resume: no binary $bin (build it, or pass --bin)" >&2; exit 2; }
[[ "$trials" =~ ^[0-9]+$ && "$seed" =~ ^[0-9]+$ && "$evals" =~ ^[0-9]+$ ]] || { echo "kill9_resume: numbers" >&2; exit 2; }
[[ "$kind" =~ ^(plain|schedule|cycle)$ ]] || { echo "kill9_resume: --kind plain, schedule or cycle (got $kind)" >&2; exit 2; }
bin=$(realpath "$bin")
work=$(mktemp -d "${TMPDIR:-/tmp}/gaittune_kill9_XXXXXX")
[[ -n "${GAITTUNE_KEEP_TEST_DIRS:-}" ]] || trap 'rm -rf "$work"' EXIT

# The tests' tiny problem (problems/tiny.yaml) with absolute paths and E evaluations.
sed -e "s|\.\./models/quadruped.urdf|$src/models/quadruped.urdf|" -e "s|params/hand.yaml|$src/problems/params/hand.yaml|" \
  -e "s|max_evaluations: 6|max_evaluations: $evals|" problems/tiny.yaml >"$work/p.yaml"
case "$kind" in
  schedule)  # one stage per speed; the scenario then carries no speed
    sed -i -e "s|^base_params:\(.*\)|base_params:\1\nspeeds: [1.0, 1.5]|" -e "/speed_m_s: 1.0/d" "$work/p.yaml"
    grep -q "^speeds:" "$work/p.yaml" || { echo "kill9_resume: problems/tiny.yaml changed (no base_params)"; exit 1; } ;;
  cycle)
    sed -i -e "s|  tof_height: 1|  tof_height: 1\n  limit_cycle: 1|" "$work/p.yaml"
    grep -q "limit_cycle: 1" "$work/p.yaml" || { echo "kill9_resume: problems/tiny.yaml changed (no tof_height)"; exit 1; } ;;
esac

stored() {  # evaluations in the store (sqlite3's shell if installed; only for the log)
  if [[ -f "$1" ]] && command -v sqlite3 >/dev/null; then
    sqlite3 "file:$1?mode=ro" "SELECT count(*) FROM evaluations" 2>/dev/null || echo "?"
  else
    echo "?"
  fi
}
calls() {  # convergence.csv without the cached and wall_s columns (found by name: the columns vary by problem)
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = $i != "cached" && $i != "wall_s" }
           { s = ""; for (i = 1; i <= NF; i++) if (keep[i]) s = s (s == "" ? "" : ",") $i; print s }' "$1"
}
# best.yaml from its stages on, without the four wall-clock measurements of each run's summary (real_time_factor,
# wall_s, bullet/controller_us_per_step: how fast this machine was, not what was simulated). Everything else
# (parameters, objectives, terms, every other metric) must match bit for bit.
stages() {
  sed -n '/^stages:/,$p' "$1" | grep -Ev '^ *(real_time_factor|wall_s|bullet_us_per_step|controller_us_per_step):'
}

t0=$(date +%s.%N)
"$bin" tune "$work/p.yaml" --out "$work/ref" --quiet --threads 1 >/dev/null 2>"$work/ref.log" ||
  { echo "kill9_resume: the uninterrupted run failed:"; cat "$work/ref.log"; exit 1; }
ref_s=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
ref_calls=$(($(wc -l <"$work/ref/convergence.csv") - 1))
ref_n=$(stored "$work/ref/study.sqlite")  # distinct points (a call at a point already evaluated is not stored again)
[[ "$ref_n" =~ ^[0-9]+$ ]] || ref_n=$ref_calls
echo "kill9_resume ($kind): uninterrupted: $ref_calls calls, $ref_n evaluations stored, in ${ref_s} s; $trials kill -9 trials (seed $seed)"

# Where the kills land: trial k waits until the store holds target[k] evaluations, then a random fraction of one
# evaluation's time (the reference's mean), so the kills are spread over the whole search, each inside an
# evaluation (the one being simulated or scored, or its commit), and a target of all evaluations kills while the
# outputs are written. The targets are drawn uniformly and sorted, so the search moves on between trials. $RANDOM is
# drawn in this shell, not in a subshell (bash reseeds it in subshells). Without sqlite3's shell the store cannot
# be watched, and the moment is a random fraction of the reference's duration instead.
RANDOM=$seed
targets=()
for ((k = 0; k < trials; ++k)); do targets+=($((RANDOM % (ref_n + 1)))); done
mapfile -t targets < <(printf '%s\n' "${targets[@]}" | sort -n)
per_eval=$(awk -v t="$ref_s" -v n="$ref_calls" 'BEGIN { printf "%.3f", t / (n + 1) }')
watch=0
command -v sqlite3 >/dev/null && watch=1
kills=0
for ((k = 1; k <= trials; ++k)); do
  mode=()
  [[ -f "$work/run/study.sqlite" ]] && mode=(--resume)
  "$bin" tune "$work/p.yaml" --out "$work/run" --quiet --threads 1 "${mode[@]}" >/dev/null 2>>"$work/run.log" &
  pid=$!
  target=${targets[k - 1]} r=$RANDOM
  if ((watch)); then
    while kill -0 "$pid" 2>/dev/null; do
      have=$(stored "$work/run/study.sqlite")
      [[ "$have" =~ ^[0-9]+$ ]] && ((have >= target)) && break
      sleep 0.02
    done
    # Outputs (a target of every evaluation) take about two evaluations' time: the replays of the best.
    delay=$(awk -v e="$per_eval" -v r="$r" -v all=$((target == ref_n)) 'BEGIN { printf "%.3f", e * (1 + all) * r / 32768 }')
  else
    delay=$(awk -v t="$ref_s" -v r="$r" 'BEGIN { printf "%.3f", 0.05 + (t + 0.5) * r / 32768 }')
  fi
  sleep "$delay"
  if kill -9 "$pid" 2>/dev/null; then
    kills=$((kills + 1))
    wait "$pid" 2>/dev/null || true
    echo "  trial $k: kill -9 ${delay} s after $target evaluations were stored, $(stored "$work/run/study.sqlite") stored"
  else
    wait "$pid" || { echo "kill9_resume: trial $k: the tune failed:"; tail -5 "$work/run.log"; exit 1; }
    echo "  trial $k: finished before the kill (target $target evaluations + ${delay} s)"
  fi
done
mode=()
[[ -f "$work/run/study.sqlite" ]] && mode=(--resume)
"$bin" tune "$work/p.yaml" --out "$work/run" --quiet --threads 1 "${mode[@]}" >/dev/null 2>>"$work/run.log" ||
  { echo "kill9_resume: the final resume failed:"; tail -5 "$work/run.log"; exit 1; }

fail=0
if ! diff <(stages "$work/ref/best.yaml") <(stages "$work/run/best.yaml") >"$work/best.diff"; then
  echo "kill9_resume: best.yaml differs from the uninterrupted run's:"; head -20 "$work/best.diff"; fail=1
fi
if ! diff <(calls "$work/ref/convergence.csv") <(calls "$work/run/convergence.csv") >"$work/calls.diff"; then
  echo "kill9_resume: the evaluations (convergence.csv) differ:"; head -10 "$work/calls.diff"; fail=1
fi
((fail == 0)) && echo "kill9_resume ($kind): $kills kill -9 of $trials trials, final best.yaml bit-identical, $ref_calls calls identical"
exit $fail
