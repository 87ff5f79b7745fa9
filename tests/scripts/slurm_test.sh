#!/bin/sh
# The sweep's Slurm job array on a real one-node Slurm cluster that this test starts on
# localhost (munged, slurmctld, slurmd as root, no cgroups) and stops: `sbatch --wait` of a
# two-seed smoke sweep, two tasks at a time, must leave both runs complete. Needs root (exit 77:
# skipped, otherwise).
set -eu
causact=$1
[ "$(id -u)" -eq 0 ] || { echo "not root: the one-node Slurm cannot be started"; exit 77; }
for b in munged slurmctld slurmd sbatch sinfo; do
  command -v "$b" > /dev/null || { echo "FAIL: $b is not installed (slurm-wlm, munge)"; exit 1; }
done
dir=$(mktemp -d)
host=$(hostname -s)
started_munge=""
cleanup() {
  for p in "$dir/slurmd.pid" "$dir/slurmctld.pid"; do
    [ -f "$p" ] && kill "$(cat "$p")" 2> /dev/null || true
  done
  [ -n "$started_munge" ] && [ -f /run/munge/munged.pid ] && kill "$(cat /run/munge/munged.pid)" 2> /dev/null || true
  sleep 1
  rm -rf "$dir"
}
trap cleanup EXIT

# munge: a key once, the daemon unless one answers already
if ! munge -n 2> /dev/null | unmunge > /dev/null 2>&1; then
  if [ ! -f /etc/munge/munge.key ]; then
    dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 2> /dev/null
    chown munge:munge /etc/munge/munge.key
    chmod 400 /etc/munge/munge.key
  fi
  mkdir -p /run/munge
  chown munge:munge /run/munge 2> /dev/null || true
  munged --force 2> "$dir/munged.log" || { cat "$dir/munged.log"; echo "FAIL: munged"; exit 1; }
  started_munge=yes
  munge -n | unmunge > /dev/null || { echo "FAIL: munge does not answer"; exit 1; }
fi

mem=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
mkdir -p "$dir/state" "$dir/spool"
cat > "$dir/slurm.conf" <<CONF
ClusterName=causacttest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
NodeName=$host CPUs=$(nproc) RealMemory=$mem State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"
slurmctld || { cat "$dir/slurmctld.log" 2> /dev/null; echo "FAIL: slurmctld"; exit 1; }
slurmd || { cat "$dir/slurmd.log" 2> /dev/null; echo "FAIL: slurmd"; exit 1; }
for i in $(seq 1 60); do
  sinfo -h -o %T 2> /dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %T | grep -q idle || { sinfo; cat "$dir/slurmctld.log"; echo "FAIL: the node never became idle"; exit 1; }

cd "$dir"
"$causact" sweep --out s --seeds 1-2 --config smoke --trials 1 --jobs 2 --emit slurm > sweep.log 2>&1 ||
  { cat sweep.log; echo "FAIL: sweep --emit slurm"; exit 1; }
timeout 600 sbatch --wait s/sweep.sbatch > sbatch.log 2>&1 || { cat sbatch.log; cat s/slurm/* 2> /dev/null; echo "FAIL: sbatch"; exit 1; }
for seed in 1 2; do
  [ -f "s/runs/smoke__seed$seed/run.json" ] || { cat s/slurm/* 2> /dev/null; echo "FAIL: array task for seed $seed left no complete run"; exit 1; }
done
[ "$(ls s/slurm | wc -l)" -eq 2 ] || { ls s/slurm; echo "FAIL: two task outputs expected"; exit 1; }
echo "a one-node Slurm ran the sweep's job array: $(cat sbatch.log)"
