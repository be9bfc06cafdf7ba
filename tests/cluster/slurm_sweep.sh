#!/usr/bin/env bash
# A sweep on a real one-node Slurm (Debian's slurm-wlm and munge; the recipe of
# ../shared/docs/slurm-one-node.md): munged, slurmctld and slurmd started on this host from a
# generated slurm.conf (ports of their own, state in a scratch folder), tools/slurm/sweep.sbatch
# submitted as a 3-task job array and a merge job that depends on it; the merged JSON, table and
# figure must be byte-identical to the unsharded sweep's. The daemons are stopped at the end.
#   tests/cluster/slurm_sweep.sh path/to/hallway
# Exit 77 (CTest: skipped) without root or Slurm, unless HALLWAY_REQUIRE_CLUSTER=1 (tools/test.sh,
# which installs them: there a missing cluster is a failure, not a skip).
set -euo pipefail
hallway=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
cd "$(dirname "$0")/../.."
skip() {
  if [ "${HALLWAY_REQUIRE_CLUSTER:-0}" = 1 ]; then echo "slurm_sweep: $1" >&2; exit 1; fi
  echo "slurm_sweep: skipped: $1"
  exit 77
}
[ "$(id -u)" = 0 ] || skip "the daemons need root"
for b in slurmctld slurmd sbatch squeue sinfo munged munge unmunge; do
  command -v "$b" >/dev/null || skip "$b is not installed (tools/setup.sh --cluster)"
done
work=$(mktemp -d)
started_munge=""
stop_daemons() {
  local f
  for f in "$work/slurmd.pid" "$work/slurmctld.pid"; do
    [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  if [ -n "$started_munge" ] && [ -s /run/munge/munged.pid ]; then kill "$(cat /run/munge/munged.pid)" 2>/dev/null || true; fi
  sleep 1
  rm -rf "$work"
}
trap stop_daemons EXIT
fail() {
  echo "slurm_sweep: $1" >&2
  for f in "$work"/*.log; do echo "--- $f" >&2; tail -20 "$f" >&2; done
  exit 1
}

# munge: a key and the daemon, unless one already answers.
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  mkdir -p /etc/munge /run/munge /var/log/munge /var/lib/munge
  if [ ! -s /etc/munge/munge.key ]; then
    dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2>/dev/null
    chmod 400 /etc/munge/munge.key
  fi
  chown -R munge:munge /etc/munge /run/munge /var/log/munge /var/lib/munge
  su -s /bin/sh munge -c munged
  started_munge=1
  munge -n | unmunge >/dev/null || fail "munged does not answer"
fi

host=$(hostname -s)
mem=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
mkdir -p "$work/state" "$work/spool"
export SLURM_CONF=$work/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=hallwaytest
SlurmctldHost=$host
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
NodeName=$host CPUs=$(nproc) RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for _ in $(seq 1 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o %T | grep -q idle || fail "the node did not become idle within 30 s"

# The sweep of tests/sweep_shards.sh, smaller: 2 x 2 runs of a short drive.
cat >"$work/short.yaml" <<YAML
world: $PWD/worlds/office_loop.yaml
start: [2.0, 2.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[8.0, 2.0], [8.0, 2.5]]
variants: [odometry, csm]
YAML
grid=(--set localizer.fusion.p=1.0,0.3 --seeds 2 --variants csm,csm_linefit)
"$hallway" sweep "$work/short.yaml" "${grid[@]}" --jobs 1 --out "$work/whole.json" --figure "$work/whole.png" \
  >"$work/whole.txt"
array=$(HALLWAY="$hallway" sbatch --parsable --array=1-3 --cpus-per-task=1 --chdir="$work" \
  --output="$work/task-%a.log" tools/slurm/sweep.sbatch "$work/short.yaml" "$work/out" "${grid[@]}") ||
  fail "sbatch of the array was refused"
merge=$(sbatch --parsable --dependency="afterok:$array" --chdir="$work" --output="$work/merge.log" \
  --wrap "'$hallway' merge '$work'/out/shard-*-of-3.json --out '$work/merged.json' --figure '$work/merged.png' \
  > '$work/merged.txt'") || fail "sbatch of the merge was refused"
for _ in $(seq 1 600); do
  [ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] && break
  sleep 0.5
done
[ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] && [ -s "$work/merged.json" ] ||
  fail "the jobs did not finish within 5 minutes, or the merge wrote nothing"
cmp "$work/whole.json" "$work/merged.json" || fail "merged JSON differs from the unsharded sweep's"
cmp "$work/whole.txt" "$work/merged.txt" || fail "merged table differs"
cmp "$work/whole.png" "$work/merged.png" || fail "merged figure differs"
echo "slurm_sweep: job array $array (3 tasks) and merge job $merge on a one-node Slurm equal the unsharded sweep"
