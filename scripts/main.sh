#!/usr/bin/env bash
# Sets everything up and runs the main job: tune the operational-space trot at 2 m/s (problems/trot-2.yaml, a few
# minutes), replay the best (it re-simulates it and checks the stored objective bit for bit), find its limit cycle
# (stride-map fixed point, Floquet multipliers, orbit fit) and write the browser report (outputs/trot-2/report.html).
# The job's exit code is cycle's: 0 for a stable cycle, 3 when there is none (the problem asks for one, so that is a
# failure of the job).
# Usage: scripts/main.sh [--problem FILE] [--budget N] [--out DIR]   (CI runs a shortened job with these)
set -euo pipefail
cd "$(dirname "$0")/.."
problem=problems/trot-2.yaml budget="" out=""
while (($#)); do
  case "$1" in
    --problem) problem="$2"; shift ;;
    --budget) budget="--budget $2"; shift ;;
    --out) out="$2"; shift ;;
    *) echo "main: unknown option $1 (usage: [--problem FILE] [--budget N] [--out DIR])" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$out" ] || out="outputs/$(basename "$problem" .yaml)"
# Only the tool: the tests, benchmarks and fuzzers are test.sh's (a cold build of everything takes several times
# as long on 2 cores).
bash scripts/setup.sh --targets gaittune
# --fresh: a re-run tunes again and keeps an earlier study as study.sqlite.N (tune says so).
# shellcheck disable=SC2086
./build/gaittune tune "$problem" --fresh --out "$out" $budget
./build/gaittune replay "$out/best.yaml"
status=0
./build/gaittune cycle "$out/best.yaml" || status=$?
# The browser report again, now with the cycle's multipliers (tune and replay wrote theirs before the cycle
# existed). The job's exit code stays cycle's.
./build/gaittune report "$out" || echo "main: report.html not written (see above)" >&2
exit "$status"
