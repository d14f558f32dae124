#!/usr/bin/env bash
# `mpirun -n K griplab run ...` writes the same trials.csv (except wall_s) as one process, with
# one or two workers, per shard + merge, and when resuming a run interrupted by SIGINT; ranks
# other than 0 print nothing.
#
# usage: mpi_compare.sh MPIEXEC GRIPLAB
# Runs the real critical_mu experiment (30 trials) with a 0.5 s hold instead of 5 s. As root, Open MPI needs
# OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 (set by the CTest test).
set -euo pipefail

mpiexec=$1
griplab=$2
short=(critical_mu --set protocol.hold_s=0.5)
work=$(mktemp -d "${TMPDIR:-/tmp}/griplab_mpi_compare.XXXXXX")
trap 'rm -rf "$work"' EXIT

mpi() {  # mpi K ARGS...: griplab under mpirun with K ranks
  local ranks=$1
  shift
  "$mpiexec" -n "$ranks" --oversubscribe "$griplab" "$@"
}

# trials.csv without its wall_s column (the data has no quoted commas).
without_wall_s() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "wall_s") w = i }
            { line = ""; sep = ""
              for (i = 1; i <= NF; ++i) if (i != w) { line = line sep $i; sep = "," }
              print line }' "$1"
}

failed=0
expect_same() {  # expect_same NAME DIR: DIR's trials.csv equals the single-process one
  if cmp -s <(without_wall_s "$work/single/trials.csv") <(without_wall_s "$2/trials.csv"); then
    echo "ok: $1"
  else
    echo "FAILED: $1: trials.csv differs from the single-process run:"
    diff <(without_wall_s "$work/single/trials.csv") <(without_wall_s "$2/trials.csv") | head -20
    failed=1
  fi
}

"$griplab" run "${short[@]}" --jobs 2 --quiet --out "$work/single"
rows=$(($(wc -l < "$work/single/trials.csv") - 1))
[[ $rows -eq 30 ]] || { echo "FAILED: single-process run has $rows rows, expected 30"; exit 1; }

# Two ranks (one worker), not quiet: rank 0 prints the table and the closing line once.
mpi 2 run "${short[@]}" --out "$work/mpi2" > "$work/mpi2.out" 2> "$work/mpi2.err"
expect_same "mpirun -n 2" "$work/mpi2"
headings=$(grep -c '^## Object' "$work/mpi2.out" || true)
closing=$(grep -c '^griplab: 30/30 trials' "$work/mpi2.err" || true)
if [[ $headings -eq 1 && $closing -eq 1 ]]; then
  echo "ok: only rank 0 prints"
else
  echo "FAILED: expected one summary and one closing line, got $headings and $closing"
  failed=1
fi

mpi 3 run "${short[@]}" --quiet --out "$work/mpi3"
expect_same "mpirun -n 3" "$work/mpi3"

mpi 2 run "${short[@]}" --quiet --shard 0/2 --out "$work/shard0"
mpi 3 run "${short[@]}" --quiet --shard 1/2 --out "$work/shard1"
"$griplab" merge "$work/merged" "$work/shard0" "$work/shard1" > /dev/null
expect_same "mpirun per shard, then merge" "$work/merged"

# Interrupt a single-process run with SIGINT, then finish it under mpirun with --resume.
"$griplab" run "${short[@]}" --jobs 1 --quiet --out "$work/resumed" &
pid=$!
sleep 2
kill -INT "$pid" 2> /dev/null || true
wait "$pid" || true  # 130 when interrupted, 0 if it had already finished
echo "interrupted run kept $(($(wc -l < "$work/resumed/trials.csv") - 1)) of 30 trials"
mpi 3 run "${short[@]}" --quiet --resume --out "$work/resumed"
expect_same "SIGINT, then mpirun --resume" "$work/resumed"

exit "$failed"
