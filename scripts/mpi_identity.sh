#!/usr/bin/env bash
# The MPI run farm against the single-process run (ctest mpi_identity; docs/throughput.md):
#  1. the tests' tiny problem (three runs per evaluation) tuned by the plain process and by mpirun -np 2: the stored
#     evaluations (objective, score, terms, every run's score and terms, bit for bit), convergence.csv and best.yaml
#     must be identical;
#     the same with the limit-cycle score in the objective, on 3 ranks;
#     the same problem as two independent searches (optimizer.starts: 2) on groups of ranks, on 2, 3 and 4 ranks,
#     the ranks of the search that ends first joining the other;
#  2. mpirun -np 3 with one worker rank killed (kill -9) mid-search: the job must stop, rank 0 gracefully (its
#     outputs written, the resume command printed), the study store intact (integrity_check) with the evaluations
#     finished before the kill; resumed on 2 ranks it must end with the same store, best.yaml and calls as the
#     single-process run;
#  3. more ranks than runs per evaluation: exit 2 with a message.
# Usage: scripts/mpi_identity.sh --bin build/gaittune [--mpirun mpirun] [--evaluations E (12)]
# Exit 0: all identical; 1: a difference (printed); 2: bad usage.
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
bin=build/gaittune mpirun=mpirun evals=12
while (($#)); do
  case "$1" in
    --bin) bin="$2"; shift ;;
    --mpirun) mpirun="$2"; shift ;;
    --evaluations) evals="$2"; shift ;;
    *) echo "mpi_identity: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[[ -x "$bin" ]] || { echo "mpi_identity: no binary $bin (build it, or pass --bin)" >&2; exit 2; }
command -v "$mpirun" >/dev/null || { echo "mpi_identity: no $mpirun (openmpi-bin)" >&2; exit 2; }
command -v sqlite3 >/dev/null || { echo "mpi_identity: no sqlite3 (the sqlite3 package) to read the stores" >&2; exit 2; }
[[ "$evals" =~ ^[0-9]+$ ]] || { echo "mpi_identity: --evaluations: a number" >&2; exit 2; }
bin=$(realpath "$bin")
work=$(mktemp -d "${TMPDIR:-/tmp}/gaittune_mpi_XXXXXX")
[[ -n "${GAITTUNE_KEEP_TEST_DIRS:-}" ]] || trap 'rm -rf "$work"' EXIT
# Root in a container, and more ranks than cores on a small CI machine: both are refused by default.
mpi=("$mpirun" --allow-run-as-root --oversubscribe)

sed -e "s|\.\./models/quadruped.urdf|$src/models/quadruped.urdf|" -e "s|params/hand.yaml|$src/problems/params/hand.yaml|" \
  -e "s|max_evaluations: 6|max_evaluations: $evals|" -e "s|perturb_seeds: \[0, 1\]|perturb_seeds: [0, 1, 2]|" \
  problems/tiny.yaml >"$work/p.yaml"
grep -q "perturb_seeds: \[0, 1, 2\]" "$work/p.yaml" || { echo "mpi_identity: problems/tiny.yaml changed"; exit 1; }

# Everything stored that the search computed, doubles printed with 17 digits (exact); not the wall-clock columns.
evaluations() {
  sqlite3 "file:$1?mode=ro" "SELECT id, stage, x_key, printf('%!.17g', objective), printf('%!.17g', score), feasible,
    terms FROM evaluations ORDER BY id"
  sqlite3 "file:$1?mode=ro" "SELECT evaluation, run, scenario, seed, fell, printf('%!.17g', score), terms FROM runs
    ORDER BY evaluation, run"
}
# The same, by point instead of id: independent searches on groups of ranks commit in the order their calls finish.
by_point() {
  sqlite3 "file:$1?mode=ro" "SELECT stage, x_key, printf('%!.17g', objective), printf('%!.17g', score), feasible,
    terms FROM evaluations ORDER BY stage, x_key"
  sqlite3 "file:$1?mode=ro" "SELECT e.stage, e.x_key, r.run, r.scenario, r.seed, r.fell, printf('%!.17g', r.score),
    r.terms FROM runs r JOIN evaluations e ON r.evaluation = e.id ORDER BY e.stage, e.x_key, r.run"
}
count() { sqlite3 "file:$1?mode=ro" "SELECT count(*) FROM evaluations" 2>/dev/null || echo 0; }
# convergence.csv without the columns that may differ between identical searches: cached (a resumed run reads its
# calls from the store) and wall_s; by name, so added columns (the parameters) are compared too.
calls() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = ($i != "cached" && $i != "wall_s") }
    { line = ""; for (i = 1; i <= NF; i++) if (keep[i]) line = line (line == "" ? "" : ",") $i; print line }' "$1"
}
stages() { sed -n '/^stages:/,$p' "$1" | grep -Ev '^ *(real_time_factor|wall_s|bullet_us_per_step|controller_us_per_step):'; }
# The pid of rank R of the mpirun job J, once the store S holds N evaluations (empty if the job ends first; up to
# 60 s). mpirun's children are the ranks; each knows its rank from its environment.
rank_pid() {
  local job=$1 rank=$2 store=$3 n=$4 k p
  for ((k = 0; k < 600; ++k)); do
    if (($(count "$store") >= n)); then
      for p in $(pgrep -P "$job" || true); do
        if tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$rank"; then echo "$p"; fi
      done
      return
    fi
    kill -0 "$job" 2>/dev/null || return
    sleep 0.1
  done
}
fail=0
same() {  # label, file a, file b
  if ! diff "$2" "$3" >"$work/diff"; then
    echo "mpi_identity: $1 differ:"; head -20 "$work/diff"; fail=1
  fi
}

t0=$(date +%s.%N)
"$bin" tune "$work/p.yaml" --out "$work/ref" --quiet --threads 1 >/dev/null 2>"$work/ref.log" ||
  { echo "mpi_identity: the single-process run failed:"; cat "$work/ref.log"; exit 1; }
ref_s=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
ref_n=$(count "$work/ref/study.sqlite")
echo "mpi_identity: single process: $ref_n evaluations in $ref_s s"
evaluations "$work/ref/study.sqlite" >"$work/ref.evals"
stages "$work/ref/best.yaml" >"$work/ref.best"
calls "$work/ref/convergence.csv" >"$work/ref.calls"

# 1. Two ranks, one thread each.
t0=$(date +%s.%N)
"${mpi[@]}" -np 2 "$bin" tune "$work/p.yaml" --out "$work/np2" --quiet --threads 1 >/dev/null 2>"$work/np2.log" ||
  { echo "mpi_identity: mpirun -np 2 failed:"; cat "$work/np2.log"; exit 1; }
np2_s=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
grep -q "2 MPI ranks" "$work/np2.log" || { echo "mpi_identity: -np 2 did not run on 2 ranks:"; cat "$work/np2.log"; exit 1; }
evaluations "$work/np2/study.sqlite" >"$work/np2.evals"
same "the stored evaluations (-np 2)" "$work/ref.evals" "$work/np2.evals"
stages "$work/np2/best.yaml" >"$work/np2.best"
same "best.yaml (-np 2)" "$work/ref.best" "$work/np2.best"
calls "$work/np2/convergence.csv" >"$work/np2.calls"
same "convergence.csv (-np 2)" "$work/ref.calls" "$work/np2.calls"
echo "mpi_identity: -np 2: $(count "$work/np2/study.sqlite") evaluations in $np2_s s, compared"

# 1b. The limit-cycle score (computed once per speed by one rank and sent to the others): a few evaluations of the
# same problem scoring it, on 1 process and on 3 ranks.
sed -e "s|max_evaluations: $evals|max_evaluations: 3|" -e "s|  tof_height: 1|  tof_height: 1\n  limit_cycle: 1|" \
  "$work/p.yaml" >"$work/cycle.yaml"
grep -q "limit_cycle: 1" "$work/cycle.yaml" || { echo "mpi_identity: no limit_cycle in the cycle problem"; exit 1; }
"$bin" tune "$work/cycle.yaml" --out "$work/cref" --quiet --threads 1 >/dev/null 2>"$work/cref.log" ||
  { echo "mpi_identity: the single-process cycle run failed:"; cat "$work/cref.log"; exit 1; }
"${mpi[@]}" -np 3 "$bin" tune "$work/cycle.yaml" --out "$work/cnp3" --quiet --threads 1 >/dev/null \
  2>"$work/cnp3.log" || { echo "mpi_identity: the cycle run on 3 ranks failed:"; cat "$work/cnp3.log"; exit 1; }
evaluations "$work/cref/study.sqlite" >"$work/cref.evals"
evaluations "$work/cnp3/study.sqlite" >"$work/cnp3.evals"
grep -Eq '"limit_cycle":(0\.0*[1-9]|[1-9])' "$work/cref.evals" || { echo "mpi_identity: the cycle score was not computed"; fail=1; }
same "the stored evaluations with the cycle score (-np 3)" "$work/cref.evals" "$work/cnp3.evals"
echo "mpi_identity: limit cycle on 3 ranks: $(count "$work/cnp3/study.sqlite") evaluations, compared"

# 1c. Two independent searches (optimizer.starts: 2) on groups of ranks: on 2 ranks one rank each (rank 0 simulates
# the first search's runs while rank 1 simulates the second's), on 3 ranks {0} and {1, 2}, on 4 (more ranks than an
# evaluation has runs: groups of 2); against one process on one thread, where they run one after the other.
# 11 evaluations: 6 and 5 calls, so the searches end apart, and the first to end gives its ranks to the other
# (checked below).
sed -e "s|  seed: 3|  seed: 3\n  starts: 2|" -e "s|max_evaluations: $evals|max_evaluations: 11|" "$work/p.yaml" \
  >"$work/starts.yaml"
grep -q "starts: 2" "$work/starts.yaml" || { echo "mpi_identity: no starts in the two-search problem"; exit 1; }
"$bin" tune "$work/starts.yaml" --out "$work/sref" --quiet --threads 1 >/dev/null 2>"$work/sref.log" ||
  { echo "mpi_identity: the single-process two-search run failed:"; cat "$work/sref.log"; exit 1; }
by_point "$work/sref/study.sqlite" >"$work/sref.evals"
stages "$work/sref/best.yaml" >"$work/sref.best"
calls "$work/sref/convergence.csv" >"$work/sref.calls"
starts=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "start") c = i; next } c { print $c }' \
  "$work/sref/convergence.csv" | sort -u | tr '\n' ' ')
[[ "$starts" == "1 2 " ]] || { echo "mpi_identity: the two-search run logged starts '$starts' (1 2 expected)"; fail=1; }
for np in 2 3 4; do
  "${mpi[@]}" -np $np "$bin" tune "$work/starts.yaml" --out "$work/snp$np" --quiet --threads 1 >/dev/null \
    2>"$work/snp$np.log" || { echo "mpi_identity: two searches on $np ranks failed:"; cat "$work/snp$np.log"; exit 1; }
  grep -q "2 independent searches, 2 at a time on 2 groups of ranks" "$work/snp$np.log" ||
    { echo "mpi_identity: -np $np did not run the searches on 2 groups:"; cat "$work/snp$np.log"; fail=1; }
  grep -q "1 time(s) the ranks of a finished search joined a search still running" "$work/snp$np.log" ||
    { echo "mpi_identity: -np $np: the finished search's ranks did not join the other:"; cat "$work/snp$np.log"; fail=1; }
  by_point "$work/snp$np/study.sqlite" >"$work/snp$np.evals"
  same "the stored evaluations of two searches (-np $np)" "$work/sref.evals" "$work/snp$np.evals"
  stages "$work/snp$np/best.yaml" >"$work/snp$np.best"
  same "best.yaml of two searches (-np $np)" "$work/sref.best" "$work/snp$np.best"
  calls "$work/snp$np/convergence.csv" >"$work/snp$np.calls"
  same "convergence.csv of two searches (-np $np)" "$work/sref.calls" "$work/snp$np.calls"
  echo "mpi_identity: two searches on $np ranks: $(count "$work/snp$np/study.sqlite") evaluations, compared"
done

# 2. Three ranks, rank 1 killed once a few evaluations are stored; resumed on two ranks.
# mpirun sends SIGTERM to the other ranks when one dies and SIGKILL odls_base_sigkill_timeout seconds later
# (default 1): with 20 s, rank 0 has the time to stop gracefully and write its outputs.
"${mpi[@]}" --mca odls_base_sigkill_timeout 20 -np 3 "$bin" tune "$work/p.yaml" --out "$work/kill" --quiet \
  --threads 1 >/dev/null 2>"$work/kill.log" &
job=$!
victim=$(rank_pid "$job" 1 "$work/kill/study.sqlite" 3)
[[ -n "$victim" ]] || { echo "mpi_identity: no rank 1 to kill (did the job end early?)"; cat "$work/kill.log"; exit 1; }
before=$(count "$work/kill/study.sqlite")
kill -9 "$victim"
rc=0
wait "$job" || rc=$?
after=$(count "$work/kill/study.sqlite")
echo "mpi_identity: -np 3: rank 1 killed with $before evaluations stored; mpirun exit $rc, $after stored"
((rc != 0)) || { echo "mpi_identity: the job with a dead rank exited 0"; fail=1; }
((after >= before && after < ref_n)) || { echo "mpi_identity: $after stored after the kill ($before before, $ref_n in all)"; fail=1; }
grep -q "tune: interrupted (SIGTERM); everything so far is saved. Continue with: " "$work/kill.log" &&
  [[ -f "$work/kill/best.yaml" ]] || { echo "mpi_identity: rank 0 did not stop gracefully:"; cat "$work/kill.log"; fail=1; }
[[ "$(sqlite3 "$work/kill/study.sqlite" "PRAGMA integrity_check")" == ok ]] ||
  { echo "mpi_identity: the store is damaged after the kill"; fail=1; }
"${mpi[@]}" -np 2 "$bin" tune "$work/p.yaml" --out "$work/kill" --resume --quiet --threads 1 >/dev/null \
  2>>"$work/kill.log" || { echo "mpi_identity: the resume on 2 ranks failed:"; tail -20 "$work/kill.log"; exit 1; }
stages "$work/kill/best.yaml" >"$work/kill.best"
same "best.yaml (killed on 3 ranks, resumed on 2)" "$work/ref.best" "$work/kill.best"
calls "$work/kill/convergence.csv" >"$work/kill.calls"
same "convergence.csv (killed on 3 ranks, resumed on 2)" "$work/ref.calls" "$work/kill.calls"
# The lost evaluation was never committed, so the resume redoes it under the next id: the stores are the same.
evaluations "$work/kill/study.sqlite" >"$work/kill.evals"
same "the stored evaluations (killed on 3 ranks, resumed on 2)" "$work/ref.evals" "$work/kill.evals"

# 2b. SIGTERM to rank 0 (what Slurm sends at a time limit, docs/slurm/tune.sbatch) once a few evaluations are
# stored: it finishes the evaluation in progress, releases the workers, writes the outputs and exits 143 with the
# command to continue; the resume, here without MPI, ends on the uninterrupted study.
"${mpi[@]}" -np 2 "$bin" tune "$work/p.yaml" --out "$work/term" --quiet --threads 1 >/dev/null 2>"$work/term.log" &
job=$!
root=$(rank_pid "$job" 0 "$work/term/study.sqlite" 3)
[[ -n "$root" ]] || { echo "mpi_identity: no rank 0 to signal (did the job end early?)"; cat "$work/term.log"; exit 1; }
kill -TERM "$root"
rc=0
wait "$job" || rc=$?
echo "mpi_identity: -np 2: SIGTERM to rank 0 with $(count "$work/term/study.sqlite") stored; mpirun exit $rc"
((rc == 143)) || { echo "mpi_identity: SIGTERM to rank 0: exit $rc (143 expected)"; cat "$work/term.log"; fail=1; }
grep -q "tune: interrupted (SIGTERM); everything so far is saved. Continue with: " "$work/term.log" &&
  [[ -f "$work/term/best.yaml" ]] || { echo "mpi_identity: rank 0 did not stop gracefully:"; cat "$work/term.log"; fail=1; }
"$bin" tune "$work/p.yaml" --out "$work/term" --resume --quiet --threads 1 >/dev/null 2>>"$work/term.log" ||
  { echo "mpi_identity: the resume after SIGTERM failed:"; tail -20 "$work/term.log"; exit 1; }
stages "$work/term/best.yaml" >"$work/term.best"
same "best.yaml (SIGTERM to rank 0, resumed without MPI)" "$work/ref.best" "$work/term.best"
calls "$work/term/convergence.csv" >"$work/term.calls"
same "convergence.csv (SIGTERM to rank 0, resumed without MPI)" "$work/ref.calls" "$work/term.calls"

# 2c. A rank that loaded another problem (mpirun's MPMD form gives rank 1 a copy with one bound changed): refused
# with exit 2 naming the rank and the two hashes, before anything is stored.
sed -e "s|bounds: \[100, 5000\]|bounds: [100, 4000]|" "$work/p.yaml" >"$work/other.yaml"
cmp -s "$work/p.yaml" "$work/other.yaml" && { echo "mpi_identity: problems/tiny.yaml changed (no [100, 5000])"; exit 1; }
rc=0
"${mpi[@]}" -np 1 "$bin" tune "$work/p.yaml" --out "$work/mix" --quiet --threads 1 : \
  -np 1 "$bin" tune "$work/other.yaml" --out "$work/mix" --quiet --threads 1 >"$work/mix.log" 2>&1 || rc=$?
if ((rc != 2)) || ! grep -q "rank 1: it loaded a different problem" "$work/mix.log"; then
  echo "mpi_identity: a rank with another problem: exit $rc (2 expected) with:"; cat "$work/mix.log"; fail=1
fi
[[ "$(count "$work/mix/study.sqlite")" == 0 ]] || { echo "mpi_identity: evaluations stored with mismatched ranks"; fail=1; }
echo "mpi_identity: a rank with another problem: exit $rc"

# 3. Four ranks for three runs per evaluation: refused (and 7 for two searches of three runs).
rc=0
"${mpi[@]}" -np 4 "$bin" tune "$work/p.yaml" --out "$work/np4" --quiet >"$work/np4.log" 2>&1 || rc=$?
if ((rc != 2)) || ! grep -q "at most 3 ranks" "$work/np4.log"; then
  echo "mpi_identity: -np 4 for 3 runs: exit $rc (2 expected) with:"; cat "$work/np4.log"; fail=1
fi

rc=0
"${mpi[@]}" -np 7 "$bin" tune "$work/starts.yaml" --out "$work/snp7" --quiet >"$work/snp7.log" 2>&1 || rc=$?
if ((rc != 2)) || ! grep -q "at most 6 ranks: an evaluation has 3 runs (scenarios x seeds) and 2 independent searches" \
  "$work/snp7.log" || [[ -e "$work/snp7/study.sqlite" ]]; then
  echo "mpi_identity: -np 7 for two searches of 3 runs: exit $rc (2 expected, nothing stored) with:"
  cat "$work/snp7.log"; fail=1
fi

((fail == 0)) && echo "mpi_identity: -np 2 bit-identical; two searches on groups of 2, 3 and 4 ranks bit-identical (7 refused); killed on 3 ranks and resumed on 2 bit-identical; SIGTERM to rank 0 resumed bit-identical; a rank with another problem refused; -np 4 refused"
exit $fail
