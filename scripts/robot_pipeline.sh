#!/usr/bin/env bash
# A robot through the whole pipeline, as a new user runs it: robot init (from a URDF) and robot check, problem init
# --speed max (stages of rising speed from where the scaled defaults trot), tune, then per stage the full cycle
# analysis, a replay and perturbed replays; writes WORK/pipeline.md (per stage: feasible, cycle, replay, perturbed
# survival, and the fastest stable, robust trot) from what the verbs wrote (scripts/results_report.py --pipeline).
# Usage: scripts/robot_pipeline.sh ROBOT.urdf|ROBOT.yaml [--work DIR] [--bin BUILD/gaittune] [--budget N]
#        [--seeds K] [--replay S] [--quick] [-- ROBOT_INIT_OPTIONS...]
#   --work    where everything goes (default outputs/pipeline/<robot>); --budget evaluations per stage (default the
#             template's); --seeds perturbed replays per stage (10); --replay their duration in s (30). Options after
#             -- go to robot init (--srdf, --knees, --feet, --foot-radius, ...). --quick: 3 evaluations per stage,
#             2 replays of 4 s, the quick cycle analysis (checks the pipeline, not the robot).
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
[ $# -ge 1 ] || { sed -n '6,12p' "$0" >&2; exit 2; }
robot_in="$1"
shift
bin="$src/build/gaittune" work="" budget="" seeds=10 replay_s=30 init_args=() cq=()
while (($#)); do
  case "$1" in
    --work) work="$2"; shift ;;
    --bin) bin="$2"; shift ;;
    --budget) budget="$2"; shift ;;
    --seeds) seeds="$2"; shift ;;
    --replay) replay_s="$2"; shift ;;
    --quick) budget=3 seeds=2 replay_s=4 cq=(--quick) ;;
    --) shift; init_args=("$@"); break ;;
    *) echo "robot_pipeline: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$bin" ] || { echo "robot_pipeline: $bin: not built (bash scripts/setup.sh)" >&2; exit 2; }
[ -f "$robot_in" ] || { echo "robot_pipeline: $robot_in: no such file (a URDF or a robot YAML)" >&2; exit 2; }
name=$(basename "${robot_in%.*}")
work="${work:-$src/outputs/pipeline/$name}"
mkdir -p "$work"
say() { echo "robot_pipeline: $name: $*" >&2; }
g() { "$bin" "$@"; }

robot="$work/robot.yaml"
case "$robot_in" in
  *.urdf)
    say "robot init"
    g robot init "$robot_in" -o "$robot" --force "${init_args[@]}" >"$work/init.log" 2>&1 ||
      { cat "$work/init.log" >&2; exit 2; }
    ;;
  *) robot="$(cd "$(dirname "$robot_in")" && pwd)/$(basename "$robot_in")" ;;
esac
say "robot check"
g robot check "$robot" --json >"$work/check.json" 2>"$work/check.log" || true
say "problem init --speed max"
g problem init --robot "$robot" --speed max --name "$name" -o "$work/problem.yaml" --force >"$work/problem.log" 2>&1
grep -v '^warning' "$work/problem.log" | sed 's/^/  /' >&2
t="$work/tune"
say "tune${budget:+ ($budget evaluations per stage)}"
g tune "$work/problem.yaml" --fresh --quiet --out "$t" ${budget:+--budget "$budget"} >"$work/tune.log" 2>&1 || true
[ -f "$t/best.yaml" ] || { say "no best.yaml (see $work/tune.log)"; exit 1; }
# The stages' speeds and feasibility, as export writes them (marked where infeasible).
g export "$t/best.yaml" --format json --force -o "$t/gains.json" >/dev/null 2>&1
n=$(python3 -c "import json, sys; print(len(json.load(open(sys.argv[1]))['feasible']))" "$t/gains.json")
for ((k = 0; k < n; ++k)); do
  say "stage $k: cycle, replay, $seeds perturbed ${replay_s} s replays"
  g cycle "$t/best.yaml" --stage "$k" "${cq[@]}" --json --no-plots --out "$t/cycle_$k" >"$t/cycle_$k.json.out" \
    2>"$t/cycle_$k.log" || true
  g replay "$t/best.yaml" --stage "$k" --duration "$replay_s" --out "$t/replay_$k/replay_nominal" --no-report \
    >/dev/null 2>&1 || true
  for s in $(seq 1 "$seeds"); do
    g replay "$t/best.yaml" --stage "$k" --duration "$replay_s" --perturb-seed "$s" --out "$t/replay_$k/replay_seed$s" \
      --no-report >/dev/null 2>&1 || true
  done
done
python3 "$src/scripts/results_report.py" --pipeline "$work" >"$work/pipeline.md"
cat "$work/pipeline.md"
# An unstable cycle or a fall is a result; a verb that wrote nothing is a failure of the pipeline.
for ((k = 0; k < n; ++k)); do
  python3 -c "import json, sys; json.load(open(sys.argv[1]))" "$t/cycle_$k.json.out" 2>/dev/null ||
    { say "stage $k: cycle wrote no JSON (see $t/cycle_$k.log)"; exit 1; }
  for r in "$t/replay_$k"/replay_*; do
    [ -s "$r/summary.json" ] || { say "stage $k: $(basename "$r") wrote no summary.json"; exit 1; }
  done
done
