#!/usr/bin/env bash
# The same tuning problem searched by several NLopt algorithms with one budget (problems/README.md, "Which
# algorithm"): per algorithm the evaluations simulated and the optimizer's calls (a point asked again is answered
# from the store), the call that found the first feasible point, the best objective and the call that found it, the
# wall time; and one plot of every algorithm's best-so-far objective against the evaluation count
# (infeasible points carry the problem's penalty, so the curves drop by it when a search first finds a feasible one).
# The algorithms run one after the other, each on the same threads, so their wall times compare on a quiet machine.
# --check (ctest compare_algorithms) also checks each table row against the study store of its search (evaluations
# simulated, best objective, by SQL) and that the plot was written; without --out it
# then works in a fresh temporary folder, removed at the end.
# Usage: scripts/compare_algorithms.sh --problem P.yaml [--bin build/gaittune] [--evaluations E (150)]
#        [--algorithms "LN_SBPLX LN_BOBYQA ..."] [--threads T (0: all cores)] [--out DIR (outputs/compare-<name>)]
#        [--check]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/gaittune problem="" evals=150 threads=0 out="" check=0
algorithms="LN_SBPLX LN_BOBYQA LN_NELDERMEAD LN_COBYLA GN_CRS2_LM"
while (($#)); do
  case "$1" in
    --bin) bin="$2"; shift ;;
    --problem) problem="$2"; shift ;;
    --evaluations) evals="$2"; shift ;;
    --algorithms) algorithms="$2"; shift ;;
    --threads) threads="$2"; shift ;;
    --out) out="$2"; shift ;;
    --check) check=1 ;;
    *) echo "compare_algorithms: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[[ -x "$bin" && -f "$problem" ]] || { echo "compare_algorithms: --problem FILE (and --bin BINARY)" >&2; exit 2; }
[[ "$evals" =~ ^[1-9][0-9]*$ && "$threads" =~ ^[0-9]+$ ]] || {
  echo "compare_algorithms: --evaluations and --threads take whole numbers" >&2
  exit 2
}
bin=$(realpath "$bin")
name=$(sed -n 's/^name: *//p' "$problem" | head -1)
if [[ -z "$out" && $check == 1 ]]; then
  out=$(mktemp -d "${TMPDIR:-/tmp}/gaittune_compare_XXXXXX")
  [[ -n "${GAITTUNE_KEEP_TEST_DIRS:-}" ]] || trap 'rm -rf "$out"' EXIT
fi
out=${out:-outputs/compare-$name}
mkdir -p "$out"
out=$(realpath "$out")
dir=$(cd "$(dirname "$problem")" && pwd)

printf "%-14s %6s %6s %15s %10s %9s %8s\n" algorithm evals calls first_feasible@ best best@ wall_s |
  tee "$out/table.txt"
for alg in $algorithms; do
  # The problem with its relative paths made absolute, this algorithm alone, no time limit.
  sed -e "s|: \.\./|: $dir/../|" -e "s|base_params: params/|base_params: $dir/params/|" \
    -e "s|^\(  algorithm:\).*|\1 $alg|" -e "/max_time_s:/d" "$problem" >"$out/$alg.yaml"
  rm -rf "${out:?}/$alg"
  start=$SECONDS
  "$bin" tune "$out/$alg.yaml" --out "$out/$alg" --budget "$evals" --threads "$threads" --quiet >"$out/$alg.log" 2>&1 ||
    { echo "compare_algorithms: $alg failed, see $out/$alg.log" >&2; exit 1; }
  wall=$((SECONDS - start))
  awk -F, -v alg="$alg" -v wall="$wall" 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    {
      calls++
      n += $c["cached"] == 0
      if ($c["feasible"] == 1 && first == "") first = $c["call"]
      if (best == "" || $c["objective"] + 0 < best + 0) { best = $c["objective"]; at = $c["call"] }
    }
    END { printf "%-14s %6d %6d %15s %10.4g %9d %8d\n", alg, n, calls, first == "" ? "none" : first, best, at, wall }' \
    "$out/$alg/convergence.csv" | tee -a "$out/table.txt"
done

# One curve per algorithm: best-so-far objective against the call, log scale (columns by name: a gain
# schedule's convergence.csv has a speed column).
{
  echo "set terminal pngcairo size 1000,600 font ',11'"
  echo "set output '$out/convergence.png'"
  echo "set datafile separator ','"
  echo "set title 'Best objective so far, $name, $evals evaluations each' noenhanced"
  echo "set xlabel 'optimizer call'"
  echo "set ylabel 'best objective (with the penalty while infeasible)'"
  echo "set logscale y"
  echo "set key outside right"
  printf "plot "
  sep=""
  for alg in $algorithms; do
    printf "%s'%s' using 'call':'best_so_far' with steps lw 2 title '%s' noenhanced" "$sep" \
      "$out/$alg/convergence.csv" "$alg"
    sep=", "
  done
  echo
} >"$out/convergence.gnuplot"
gnuplot "$out/convergence.gnuplot"
if ((check)); then
  fail() { echo "compare_algorithms: check: $*" >&2; exit 1; }
  [[ -s "$out/convergence.png" ]] || fail "no plot"
  for alg in $algorithms; do
    row=$(awk -v a="$alg" '$1 == a' "$out/table.txt")
    [[ -n "$row" ]] || fail "$alg: no row"
    db="file:$out/$alg/study.sqlite?mode=ro"
    n=$(sqlite3 "$db" "SELECT count(*) FROM evaluations")
    best=$(sqlite3 "$db" "SELECT printf('%.4g', min(objective)) FROM evaluations")
    read -r _ rn _ _ rbest _ _ <<<"$row"
    [[ "$rn" == "$n" ]] || fail "$alg: table says $rn evaluations, the store holds $n"
    [[ "$rbest" == "$best" ]] || fail "$alg: table says best $rbest, the store $best"
    [[ "$alg" == "$(sqlite3 "$db" "SELECT value FROM study WHERE key = 'problem_file'" | xargs basename -s .yaml)" ]] ||
      fail "$alg: the store is not this algorithm's search"
  done
  echo "compare_algorithms: check passed"
fi
echo "compare_algorithms: $out/table.txt, $out/convergence.png"
