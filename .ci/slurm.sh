#!/usr/bin/env bash
# A real single-node Slurm on localhost (Debian's slurm-wlm and munge):
# runs `ics fixture` as a 4-task job array (examples/slurm/fixture-array.sbatch),
# merges the shards with `ics fixture merge` and compares the result with a
# single-machine run, byte for byte after sorting. Installs what it needs,
# starts its own munged, slurmctld and slurmd under a private state folder
# and stops exactly those daemons on exit. Usage: bash .ci/slurm.sh [ICS]
# (default target/release/ics, built by .ci/run). Takes well under 2 minutes
# once the packages are installed.
set -euo pipefail
cd "$(dirname "$0")/.."
ICS="$(realpath "${1:-target/release/ics}")"
[ -x "$ICS" ] || { echo "slurm.sh: $ICS is not built" >&2; exit 1; }

if [ "$(id -u)" != 0 ]; then
  echo "slurm.sh: slurmd must run as root (run .ci/run as root, as on CI)" >&2
  exit 1
fi
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi

D="$(mktemp -d /tmp/ics-slurm.XXXXXX)"
chmod 755 "$D"
stop() {
  # Stop only the daemons started here, by their pid files.
  for f in "$D/slurmd.pid" "$D/slurmctld.pid" "$D/munged.pid"; do
    if [ -s "$f" ]; then kill "$(cat "$f")" 2>/dev/null || true; fi
  done
  sleep 1
  for f in "$D/slurmd.pid" "$D/slurmctld.pid" "$D/munged.pid"; do
    if [ -s "$f" ] && kill -0 "$(cat "$f")" 2>/dev/null; then kill -9 "$(cat "$f")" || true; fi
  done
  rm -rf "$D"
}
trap stop EXIT

# munge: a private key, socket and pid file.
mkdir -p "$D/munge"
dd if=/dev/urandom of="$D/munge/munge.key" bs=1024 count=1 status=none
chown -R munge:munge "$D/munge" 2>/dev/null || true
chmod 755 "$D/munge"
chmod 400 "$D/munge/munge.key"
runuser -u munge -- /usr/sbin/munged --key-file="$D/munge/munge.key" --socket="$D/munge/munge.socket" \
  --pid-file="$D/munge/munged.pid" --log-file="$D/munge/munged.log" --seed-file="$D/munge/seed"
for _ in $(seq 50); do [ -s "$D/munge/munged.pid" ] && break; sleep 0.1; done
cp "$D/munge/munged.pid" "$D/munged.pid"

CPUS=$(nproc)
mkdir -p "$D/state" "$D/spool" "$D/work"
cat > "$D/slurm.conf" <<CONF
ClusterName=ics-ci
SlurmctldHost=localhost
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$D/munge/munge.socket
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/slurmctld.log
SlurmdLogFile=$D/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$CPUS State=UNKNOWN
PartitionName=ci Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$D/slurm.conf"
slurmctld
slurmd -N localhost
for i in $(seq 60); do
  if sinfo -h -o '%T' 2>/dev/null | grep -qx idle; then break; fi
  [ "$i" = 60 ] && { echo "slurm.sh: the node did not become idle" >&2; sinfo || true; cat "$D"/*.log >&2; exit 1; }
  sleep 1
done
echo "slurm.sh: node idle: $(sinfo -h -o '%N %T %c')"

# The case: small enough for CI, with thousands of fixtures.
ARGS=(tetrahedron --grid 3 --heights 3)
"$ICS" fixture "${ARGS[@]}" --quiet --jsonl "$D/work/single.jsonl" >/dev/null
jid=$(sbatch --parsable --array=0-3 --chdir="$D/work" --output="$D/work/task-%a.log" \
  --export=ALL,ICS="$ICS",SHARDS="$D/work/shards",ICS_ARGS="${ARGS[*]}" \
  examples/slurm/fixture-array.sbatch)
echo "slurm.sh: submitted job array $jid"
for i in $(seq 120); do
  left=$(squeue -h -j "$jid" 2>/dev/null | wc -l)
  [ "$left" = 0 ] && break
  [ "$i" = 120 ] && { echo "slurm.sh: the job array did not finish in 2 minutes" >&2; squeue; exit 1; }
  sleep 1
done
n=$(ls "$D"/work/shards/shard-*.jsonl 2>/dev/null | wc -l)
[ "$n" = 4 ] || { echo "slurm.sh: $n of 4 shard files written" >&2; cat "$D"/work/task-*.log >&2; exit 1; }
"$ICS" fixture merge "$D"/work/shards/shard-*.jsonl --jsonl "$D/work/merged.jsonl"
if cmp -s <(sort "$D/work/single.jsonl") <(sort "$D/work/merged.jsonl"); then
  echo "slurm.sh: the merged 4-shard Slurm run equals the single run ($(wc -l < "$D/work/merged.jsonl") fixtures)"
else
  echo "slurm.sh: the merged shards differ from the single run" >&2
  exit 1
fi
