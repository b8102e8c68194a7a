#!/usr/bin/env bash
# Re-measures every figure the documentation quotes and writes docs/results.md and docs/results.json from what the
# verbs wrote (scripts/results_report.py). A second run writes the same file but for the timing lines: everything
# else is a deterministic function of the code and the inputs. About three hours on 2 cores.
# Usage: scripts/results.sh [--bin BUILD/gaittune] [--work DIR] [--docs DIR] [--only SECTION[,SECTION...]] [--quick]
#   --work   where the runs write (default outputs/results); --docs where results.md/.json go (default docs/)
#   --only   main, trot36, hip, second, hand, steering, envelope, envelope_second, figures, simulation, dynamics,
#            robots, pipelines, timings (default: all); the other sections of --docs' files stay as they are
#   --quick  shortened runs (budgets of a few evaluations): checks the pipeline, not the figures
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
bin="$src/build/gaittune" work="$src/outputs/results" docs="$src/docs" only="" quick=0
while (($#)); do
  case "$1" in
    --bin) bin="$2"; shift ;;
    --work) work="$2"; shift ;;
    --docs) docs="$2"; shift ;;
    --only) only=",$2,"; shift ;;
    --quick) quick=1 ;;
    *) echo "results: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$bin" ] || { echo "results: $bin: not built (bash scripts/setup.sh)" >&2; exit 2; }
mkdir -p "$work"
want() { [ -z "$only" ] || [[ "$only" == *",$1,"* ]]; }
say() { echo "results: $*" >&2; }
g() { "$bin" "$@"; }
budget() { ((quick)) && echo "--budget $1" || true; }
seeds=10 replay_s=30
# Evaluations per stage of the test robots' pipelines: the template's 300 would take hours per robot.
pipeline_budget=100
((quick)) && seeds=2 replay_s=4 pipeline_budget=3

# tuned NAME PROBLEM [BUDGET_IF_QUICK]: tune, its full cycle analysis and perturbed replays of the best.
tuned() {
  local name="$1" problem="$2" d="$work/$1"
  say "$name: tune $problem"
  # shellcheck disable=SC2046
  g tune "$problem" --fresh --quiet --out "$d" $(budget "${3:-3}") >"$d.tune.log" 2>&1 || true
  [ -f "$d/best.yaml" ] || { say "$name: no best.yaml (see $d.tune.log)"; return 0; }
  g study "$d" --top 1 --json >"$d/study_top.json"
  say "$name: cycle"
  g cycle "$d/best.yaml" --json --no-plots >"$d/cycle.json.out" 2>"$d.cycle.log" || true
  say "$name: $seeds perturbed ${replay_s} s replays"
  g replay "$d/best.yaml" --duration "$replay_s" --out "$d/replay_nominal" --no-report >/dev/null 2>&1 || true
  for k in $(seq 1 "$seeds"); do
    g replay "$d/best.yaml" --duration "$replay_s" --perturb-seed "$k" --out "$d/replay_seed$k" --no-report \
      >/dev/null 2>&1 || true
  done
}

if want main; then tuned main "$src/problems/trot-2.yaml"; fi
if want trot36; then
  tuned trot36 "$src/problems/trot-3.6.yaml"
  if [ -f "$work/trot36/best.yaml" ]; then
    say "trot36: robustness"
    rk=""
    ((quick)) && rk="--kinds lateral_push,uphill --duration 2 --tolerance 0.3"
    # shellcheck disable=SC2086
    g robustness "$work/trot36/best.yaml" --no-plots --out "$work/trot36/robustness" $rk >"$work/trot36.robustness.log" \
      2>&1 || true
  fi
fi
if want hip; then tuned hip "$src/problems/trot-3.6-hip.yaml"; fi
if want second; then
  # The second built-in robot through the template's top-speed mode: stages rising to the Froude number of 3.6 m/s
  # on the built-in robot's legs (or what its actuators allow).
  say "second: scripts/robot_pipeline.sh models/quadruped_b.yaml"
  # shellcheck disable=SC2046
  bash "$src/scripts/robot_pipeline.sh" "$src/models/quadruped_b.yaml" --work "$work/second" --bin "$bin" \
    $( ((quick)) && echo --quick) >"$work/second.log" 2>&1 || true
fi
if want steering; then
  # The steering gains tuned (problems/steer-2.yaml); the shipped steering trot (params/steer.yaml) on every course
  # from ten perturbed starts (problems/drive-courses.yaml, one evaluation); steady-turn cycles.
  tuned steer "$src/problems/steer-2.yaml"
  say "steering: the courses, 10 perturbed starts each"
  g tune "$src/problems/drive-courses.yaml" --fresh --quiet --out "$work/courses" >"$work/courses.tune.log" 2>&1 || true
  cq=""
  ((quick)) && cq="--quick"
  mkdir -p "$work/steer"
  for c in 1,0,0.1 2,0,0.5 2,0.3,0; do
    # shellcheck disable=SC2086
    g cycle --params "$src/problems/params/steer.yaml" --command "$c" $cq --json --no-plots \
      --out "$work/steer/cycle_$c" >"$work/steer/cycle_$c.json.out" 2>/dev/null || true
  done
fi
if want envelope; then
  # The command envelope (problems/envelope.yaml): a gain schedule over the command grid, each point scored by its own
  # cycle; then the schedule (interpolated) on every shipped course from ten perturbed starts.
  say "envelope: tune problems/envelope.yaml"
  # shellcheck disable=SC2046
  g tune "$src/problems/envelope.yaml" --fresh --quiet --out "$work/envelope" $(budget 2) >"$work/envelope.tune.log" \
    2>&1 || true
  if [ -f "$work/envelope/best.yaml" ]; then
    say "envelope: the schedule on the courses, $seeds perturbed starts each"
    for c in "$src"/problems/courses/*.yaml; do
      n=$(basename "$c" .yaml)
      dur=()
      ((quick)) && dur=(--duration 2)
      for k in $(seq 1 "$seeds"); do
        g simulate --params "$work/envelope/best.yaml" --commands "$c" --perturb-seed "$k" "${dur[@]}" --no-plots \
          --out "$work/envelope/course_${n}_seed$k" >/dev/null 2>&1 || true
      done
    done
  fi
fi
if want envelope_second; then
  # The same envelope made for the second quadruped (problem init --envelope: its commands scaled by Froude number).
  say "envelope_second: problem init --envelope, tune"
  g problem init --robot "$src/models/quadruped_b.yaml" --envelope --name envelope_second --force \
    -o "$work/envelope_second.yaml" >"$work/envelope_second.init.log" 2>&1 || true
  # shellcheck disable=SC2046
  g tune "$work/envelope_second.yaml" --fresh --quiet --out "$work/envelope_second" $(budget 2) \
    >"$work/envelope_second.tune.log" 2>&1 || true
fi
if want hand; then
  say "hand: cycle at 1.5 m/s, 30 s at each speed"
  mkdir -p "$work/hand"
  g cycle --params "$src/problems/params/hand.yaml" --speed 1.5 --json --no-plots --out "$work/hand/cycle" \
    >"$work/hand/cycle.json.out" 2>/dev/null || true
  g cycle --params "$src/problems/params/hand.yaml" --speed 1.5 --quick --json --no-plots --out "$work/hand/quick" \
    >"$work/hand/quick.json.out" 2>/dev/null || true
  for c in osc-closed osc-open hip-torque; do
    for v in 1.5 2.5 3.6; do
      g simulate --params "$src/problems/params/hand.yaml" --controller "$c" --speed "$v" --duration "$replay_s" \
        --no-plots --out "$work/hand/$c-$v" >/dev/null 2>&1 || true
    done
  done
fi
if want figures; then
  say "figures: the paper's Fig. 10 and Fig. 11 on the hand-set trot at 1.5 m/s"
  g figures --params "$src/problems/params/hand.yaml" --speed 1.5 --no-plots --out "$work/figures" >/dev/null 2>&1 ||
    true
fi
if want simulation; then
  say "simulation: standing 10 s, drops of 0.2 m onto the stand controller (soft, rigid, half the time step)"
  mkdir -p "$work/sim"
  g simulate --controller stand --duration 10 --no-plots --out "$work/sim/stand" >/dev/null 2>&1 || true
  g simulate --controller stand --duration 5 --drop 0.2 --no-plots --out "$work/sim/drop_soft" >/dev/null 2>&1 || true
  g simulate --controller stand --duration 5 --drop 0.2 --rigid --no-plots --out "$work/sim/drop_rigid" >/dev/null \
    2>&1 || true
  g simulate --controller stand --duration 5 --drop 0.2 --dt 0.0005 --rate 2000 --no-plots --out "$work/sim/drop_dt05" \
    >/dev/null 2>&1 || true
fi
if want dynamics; then
  say "dynamics: verify"
  g verify --json --out "$work/verify" >"$work/verify.json" 2>/dev/null
fi
if want robots; then
  say "robots: robot init and robot check of the test robots"
  mkdir -p "$work/robots"
  for u in "$src"/models/test/*.urdf; do
    n=$(basename "$u" .urdf)
    args=()
    [ -f "${u%.urdf}.srdf" ] && args+=(--srdf "${u%.urdf}.srdf")
    if g robot init "$u" -o "$work/robots/$n.yaml" "${args[@]}" >"$work/robots/$n.init.log" 2>&1; then
      g robot check "$work/robots/$n.yaml" --json >"$work/robots/$n.check.json" 2>/dev/null || true
    fi
  done
fi
if want pipelines; then
  # The test robots of every convention through the template's top-speed mode, as a user runs them.
  for r in calf_end hydraulic offset_foot symmetric_knees tiny_mesh; do
    say "pipelines: scripts/robot_pipeline.sh models/test/$r.urdf --budget $pipeline_budget"
    args=()
    [ -f "$src/models/test/$r.srdf" ] && args=(-- --srdf "$src/models/test/$r.srdf")
    # shellcheck disable=SC2046
    bash "$src/scripts/robot_pipeline.sh" "$src/models/test/$r.urdf" --work "$work/pipelines/$r" --bin "$bin" \
      --budget "$pipeline_budget" $( ((quick)) && echo --quick) "${args[@]}" >"$work/pipelines.$r.log" 2>&1 || true
  done
fi
if want timings; then
  say "timings: bench, real-time factors"
  g bench --json --no-family --out "$work/bench" >"$work/bench.json" 2>/dev/null
  g simulate --params "$src/problems/params/hand.yaml" --speed 1.5 --duration 10 --no-plots --out "$work/rtf_trot" \
    >/dev/null 2>&1 || true
  g simulate --controller stand --duration 10 --out "$work/rtf_stand" >/dev/null 2>&1 || true
fi
# With --only, the other sections of the existing results.md and results.json stay as they are.
sections="${only#,}"
# shellcheck disable=SC2046
python3 "$src/scripts/results_report.py" --work "$work" --out "$docs" --pipeline-budget "$pipeline_budget" \
  $( ((quick)) && echo --quick) ${sections:+--sections "${sections%,}"}
say "-> $docs/results.md, $docs/results.json"
