#!/bin/bash
# One task of an `ics fixture` job array: task I of N enumerates shard I/N
# into $SHARDS/shard-I.jsonl. Submit with (see README.md):
#   sbatch --array=0-99 --export=ALL,ICS=$(which ics),SHARDS=$PWD/shards,ICS_ARGS="part.stl --grid 8 --pitch 25 --heights 6 --height-step 10 --locator-radius 6" fixture-array.sbatch
#SBATCH --job-name=ics-fixture
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${ICS:=ics}"
: "${SHARDS:=shards}"
: "${ICS_ARGS:?set ICS_ARGS to the part and the device options of ics fixture}"
I=${SLURM_ARRAY_TASK_ID:?run this as a job array (sbatch --array=0-N)}
# The array's size: SLURM_ARRAY_TASK_COUNT, or max - min + 1 on older Slurm.
N=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
mkdir -p "$SHARDS"
export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
# shellcheck disable=SC2086 # ICS_ARGS is a list of words
exec "$ICS" fixture $ICS_ARGS --quiet --shard "$I/$N" --jsonl "$SHARDS/shard-$I.jsonl"
