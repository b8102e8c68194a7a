#!/usr/bin/env bash
# Throughput of `gaittune tune` on 1 and K ranks (docs/throughput.md): each configuration tuned R times, the
# configurations interleaved (1, K, 1, K, ...) so that a shared machine's load hits them alike; one thread per rank.
# Per run it prints the evaluations, the tune's wall time (the brief report's, without startup and outputs), the
# evaluations per minute, and the serial fraction of rank 0's wall time: 1 - (run time in all ranks) / (ranks x wall)
# -- on one rank, the share of the wall time not spent simulating (optimizer, study store, messages, combining).
# Usage: scripts/mpi_scaling.sh --bin build/gaittune --problem P.yaml [--evaluations E (6)] [--ranks K (2)]
#        [--repeats R (2)] [--mpirun mpirun]
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
bin=build/gaittune problem="" evals=6 ranks=2 repeats=2 mpirun=mpirun
while (($#)); do
  case "$1" in
    --bin) bin="$2"; shift ;;
    --problem) problem="$2"; shift ;;
    --evaluations) evals="$2"; shift ;;
    --ranks) ranks="$2"; shift ;;
    --repeats) repeats="$2"; shift ;;
    --mpirun) mpirun="$2"; shift ;;
    *) echo "mpi_scaling: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[[ -x "$bin" && -f "$problem" ]] || { echo "mpi_scaling: --bin BINARY --problem FILE" >&2; exit 2; }
[[ "$evals" =~ ^[0-9]+$ && "$ranks" =~ ^[0-9]+$ && "$repeats" =~ ^[0-9]+$ ]] || { echo "mpi_scaling: numbers" >&2; exit 2; }
bin=$(realpath "$bin")
work=$(mktemp -d "${TMPDIR:-/tmp}/gaittune_scaling_XXXXXX")
[[ -n "${GAITTUNE_KEEP_TEST_DIRS:-}" ]] || trap 'rm -rf "$work"' EXIT
dir=$(cd "$(dirname "$problem")" && pwd)
# The problem with its relative paths made absolute, the budget cut to E evaluations and no time limit.
sed -e "s|: \.\./|: $dir/../|" -e "s|base_params: params/|base_params: $dir/params/|" \
  -e "s|max_evaluations: [0-9]*|max_evaluations: $evals|" -e "/max_time_s:/d" "$problem" >"$work/p.yaml"

printf "%-6s %-6s %6s %8s %9s %8s %10s\n" run ranks evals wall_s evals/min serial run_s/eval
for ((r = 1; r <= repeats; ++r)); do
  for k in 1 "$ranks"; do
    out="$work/r$r-k$k"
    if ((k == 1)); then
      "$bin" tune "$work/p.yaml" --out "$out" --threads 1 --quiet >"$out.log" 2>&1
    else
      "$mpirun" --allow-run-as-root --oversubscribe -np "$k" "$bin" tune "$work/p.yaml" --out "$out" --threads 1 \
        --quiet >"$out.log" 2>&1
    fi
    wall=$(sed -n 's/^tune: .* calls (\([0-9]*\) simulated.* in \([0-9.e+-]*\) s.*/\2/p' "$out.log")
    n=$(sqlite3 "file:$out/study.sqlite?mode=ro" "SELECT count(*) FROM evaluations")
    runs=$(sqlite3 "file:$out/study.sqlite?mode=ro" "SELECT sum(json_extract(summary, '\$.wall_s')) FROM runs")
    awk -v r="$r" -v k="$k" -v n="$n" -v w="$wall" -v s="$runs" 'BEGIN {
      printf "%-6d %-6d %6d %8.1f %9.2f %8.4f %10.2f\n", r, k, n, w, 60 * n / w, 1 - s / (k * w), s / n }'
  done
done
