#!/usr/bin/env bash
# Throughput of `gaittune tune` on 1 and K ranks (docs/throughput.md), and for comparison one process with K
# threads: each configuration tuned R times, the configurations interleaved (1 rank, K ranks, K threads, 1 rank,
# ...) so that a shared machine's load hits them alike; one thread per rank, ranks not bound to cores.
# Per tune it prints the evaluations stored, the tune's wall time (the brief report's: without process startup and
# the outputs), the evaluations per minute, the serial fraction -- the share of that wall time outside the
# evaluations (optimizer, study store), which is what Amdahl's law needs when measured on 1 rank -- with its
# seconds per evaluation, the seconds per evaluation, and sim, the share of the ranks' evaluation time spent in
# simulate() (below 1: load imbalance, messages, and the limit-cycle hook, which runs beside simulate()).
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
echo "mpi_scaling: in $work (load average: $(cut -d" " -f1-3 /proc/loadavg))" >&2
dir=$(cd "$(dirname "$problem")" && pwd)
# The problem with its relative paths made absolute, the budget cut to E evaluations and no time limit.
sed -e "s|: \.\./|: $dir/../|" -e "s|base_params: params/|base_params: $dir/params/|" \
  -e "s|max_evaluations: [0-9]*|max_evaluations: $evals|" -e "/max_time_s:/d" "$problem" >"$work/p.yaml"

printf "%-4s %-9s %5s %8s %9s %7s %9s %8s %5s\n" run config evals wall_s evals/min serial serial_s eval_s sim
for ((r = 1; r <= repeats; ++r)); do
  for config in 1 "$ranks" "t$ranks"; do
    out="$work/r$r-$config"
    k=${config#t}
    if [[ "$config" == t* ]]; then
      label="${k}threads"
      "$bin" tune "$work/p.yaml" --out "$out" --threads "$k" --quiet >"$out.log" 2>&1
    elif ((k == 1)); then
      label="1rank"
      "$bin" tune "$work/p.yaml" --out "$out" --threads 1 --quiet >"$out.log" 2>&1
    else
      label="${k}ranks"
      "$mpirun" --allow-run-as-root --oversubscribe --bind-to none -np "$k" "$bin" tune "$work/p.yaml" --out "$out" \
        --threads 1 --quiet >"$out.log" 2>&1
    fi
    wall=$(sed -n 's/^tune: .* calls (\([0-9]*\) simulated.* in \([0-9.e+-]*\) s.*/\2/p' "$out.log")
    n=$(sqlite3 "file:$out/study.sqlite?mode=ro" "SELECT count(*) FROM evaluations")
    runs=$(sqlite3 "file:$out/study.sqlite?mode=ro" "SELECT sum(json_extract(summary, '\$.wall_s')) FROM runs")
    ev=$(sqlite3 "file:$out/study.sqlite?mode=ro" "SELECT sum(wall_s) FROM evaluations")
    awk -v r="$r" -v c="$label" -v k="$k" -v n="$n" -v w="$wall" -v s="$runs" -v e="$ev" 'BEGIN {
      printf "%-4d %-9s %5d %8.1f %9.2f %7.4f %9.3f %8.2f %5.3f\n", r, c, n, w, 60 * n / w, 1 - e / w, (w - e) / n,
        e / n, s / (k * e) }'
  done
done
