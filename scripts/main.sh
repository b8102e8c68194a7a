#!/usr/bin/env bash
# Sets everything up and runs the main job: tune the operational-space trot at 2 m/s (problems/trot-2.yaml,
# a few minutes), then replay the best, which re-simulates it and checks the stored objective bit for bit, then
# its limit cycle (stride-map fixed point, Floquet multipliers, orbit fit): the job's exit code is cycle's, 0 for a
# stable cycle, 3 when there is none (the tuning problem asks for one, so that is a failure of the job); and last
# the browser report of it all (outputs/trot-2/report.html).
set -euo pipefail
cd "$(dirname "$0")/.."
# Only the tool: the tests, benchmarks and fuzzers are test.sh's (a cold build of everything takes several times
# as long on 2 cores).
bash scripts/setup.sh --targets gaittune
# --fresh: a re-run tunes again and keeps an earlier study as outputs/trot-2/study.sqlite.N (tune says so).
./build/gaittune tune problems/trot-2.yaml --fresh
./build/gaittune replay outputs/trot-2/best.yaml
status=0
./build/gaittune cycle outputs/trot-2/best.yaml || status=$?
# The browser report again, now with the cycle's multipliers (tune and replay wrote theirs before the cycle
# existed): outputs/trot-2/report.html. The job's exit code stays cycle's.
./build/gaittune report outputs/trot-2 || echo "main: report.html not written (see above)" >&2
exit "$status"
