#!/usr/bin/env bash
# A single-node SLURM on this machine for CI (Debian's slurm-wlm and munge; run as root).
#   .ci/slurm-local.sh start DIR   installs the packages if missing, writes DIR/slurm.conf, starts
#                                   munged, slurmctld and slurmd, waits until the node is idle
#                                   (at most 120 s); then `SLURM_CONF=DIR/slurm.conf sbatch ...`
#   .ci/slurm-local.sh stop DIR    stops the daemons it started (by their pid files in DIR)
set -euo pipefail
cmd="$1"
dir="$(realpath -m "$2")"

if [ "$cmd" = stop ]; then
  for p in slurmd slurmctld munged; do
    if [ -s "$dir/$p.pid" ]; then
      pid="$(cat "$dir/$p.pid")"
      kill "$pid" 2>/dev/null || true
      # wait for it to exit (it writes its state on the way out), at most 10 s
      for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    fi
  done
  exit 0
fi

if ! command -v slurmctld >/dev/null 2>&1 || ! command -v munged >/dev/null 2>&1; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge
fi
mkdir -p "$dir/state" "$dir/spool" "$dir/log"
host="$(hostname -s)"
cpus="$(nproc)"
mem_mb="$(awk '/MemTotal/ { print int($2 / 1024 / 2) }' /proc/meminfo)"
cat > "$dir/slurm.conf" <<EOF
ClusterName=ci
SlurmctldHost=$host
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=ci Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

# munge: its own user, key and socket folder; one daemon serves every SLURM on the machine.
if ! munge -n >/dev/null 2>&1; then
  mkdir -p /run/munge
  chown -R munge:munge /run/munge /var/log/munge /var/lib/munge /etc/munge
  chmod 755 /run/munge
  [ -s /etc/munge/munge.key ] || mungekey --create
  chown munge:munge /etc/munge/munge.key
  su -s /bin/sh munge -c munged
  cp /run/munge/munged.pid "$dir/munged.pid"
fi
munge -n | unmunge >/dev/null

slurmctld -f "$dir/slurm.conf"
slurmd -f "$dir/slurm.conf"
for _ in $(seq 1 120); do
  if SLURM_CONF="$dir/slurm.conf" sinfo -h -o '%T' 2>/dev/null | grep -qx idle; then
    echo "slurm: node $host idle ($cpus CPUs, ${mem_mb} MB), SLURM_CONF=$dir/slurm.conf"
    exit 0
  fi
  sleep 1
done
echo "slurm: the node did not become idle within 120 s; logs:" >&2
tail -n 20 "$dir/log/"*.log >&2 || true
exit 1
