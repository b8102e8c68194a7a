#!/bin/bash
# A Slurm batch job for `gaittune tune` on several nodes with Open MPI (docs/throughput.md). Submit from the
# checkout (every node must see the same checkout, binary, problem and parameter files):
#   sbatch docs/slurm/tune.sbatch                                   # problems/farm-64.yaml, 64 ranks
#   PROBLEM=problems/trot-3.6.yaml OUT=outputs/trot-3.6 sbatch --ntasks=16 docs/slurm/tune.sbatch
#   STARTS=4 PROBLEM=problems/trot-3.6.yaml sbatch --ntasks=56 docs/slurm/tune.sbatch   # 4 searches, 14 ranks each
# Resubmitting the same job continues the study (--resume when the store exists), on any number of ranks, so a
# chain of shorter jobs (sbatch --dependency=afterany:JOBID ...) is as good as one long one.
#SBATCH --job-name=gaittune-tune
#SBATCH --ntasks=64
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=gaittune-tune-%j.log
# SIGTERM to this script 5 minutes before the time limit: rank 0 stops, with every finished evaluation stored.
#SBATCH --signal=B:TERM@300
set -euo pipefail

PROBLEM=${PROBLEM:-problems/farm-64.yaml}
OUT=${OUT:-outputs/$(basename "$PROBLEM" .yaml)}
GAITTUNE=${GAITTUNE:-build/gaittune}

# mpirun answers a rank's death (or a signal to mpirun itself) with SIGTERM to every rank and SIGKILL this many
# seconds later (Open MPI's default is 1): rank 0 needs the time to cancel the evaluation in progress and write its
# outputs.
export OMPI_MCA_odls_base_sigkill_timeout=60

resume=()
[[ -f "$OUT/study.sqlite" ]] && resume=(--resume)
# STARTS: independent searches per stage (tune --starts), each on a group of SLURM_NTASKS / STARTS ranks; a resumed
# study keeps its own (the same STARTS may be given again).
starts=()
[[ -n "${STARTS:-}" ]] && starts=(--starts "$STARTS")
# One rank per task, --cpus-per-task threads each. Rank 0 alone opens the study store in $OUT: put it on a file
# system with working flock(2) and SQLite locking (a node-local or a cluster file system, not plain NFS).
# --bind-to none: each rank's threads may use all of its cpus (Open MPI would otherwise bind a rank to one core).
mpirun --bind-to none -np "$SLURM_NTASKS" "$GAITTUNE" tune "$PROBLEM" --out "$OUT" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet "${resume[@]}" "${starts[@]}" &
pid=$!
# The clean stop is SIGTERM to rank 0 alone (it runs on this, the allocation's first node, and its pid is in the
# study's lock file): it cancels the evaluation on every rank, writes its outputs, releases the workers and exits
# 143. A signal to mpirun instead also works, but mpirun stops forwarding the ranks' output.
trap 'kill -TERM "$(cat "$OUT/study.sqlite.lock" 2>/dev/null)" 2>/dev/null || kill -TERM "$pid" 2>/dev/null || true' TERM
# The first wait returns when the trap fires; the second waits for mpirun's exit (143 after a stop).
rc=0
wait "$pid" || rc=$?
if kill -0 "$pid" 2>/dev/null; then
  rc=0
  wait "$pid" || rc=$?
fi
echo "gaittune-tune: exit $rc; study in $OUT/study.sqlite (resubmit to continue)"
exit "$rc"
