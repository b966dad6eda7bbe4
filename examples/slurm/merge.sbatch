#!/bin/bash
# Merge the shards of a finished job array into what one run writes.
# Submit after the array: sbatch --dependency=afterok:JOBID --export=ALL,ICS=$(which ics),SHARDS=$PWD/shards merge.sbatch
#SBATCH --job-name=ics-fixture-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${ICS:=ics}"
: "${SHARDS:=shards}"
exec "$ICS" fixture merge "$SHARDS"/shard-*.jsonl --jsonl "${OUT:-fixtures.jsonl}"
