#!/usr/bin/env bash
# A one-node Slurm cluster on this machine (Debian slurm-wlm + munge): slurmctld and slurmd
# with every core of this machine in partition "local". For trying `auvsim sweep --executor
# slurm` and for its tests; a real cluster needs none of this (docs/sweeps.md).
#
#   scripts/slurm-local.sh up      start (idempotent: a running cluster is left as is)
#   scripts/slurm-local.sh down    stop it
#   scripts/slurm-local.sh env     print the export line the Slurm commands need
#
# The configuration, state and logs live in $AUVSIM_SLURM_DIR (default /tmp/auvsim-slurm);
# Slurm's commands find it through SLURM_CONF=$AUVSIM_SLURM_DIR/slurm.conf. Runs as root (it
# starts the daemons as root, like a container would), or as a user who may run them.
set -euo pipefail
dir=${AUVSIM_SLURM_DIR:-/tmp/auvsim-slurm}
conf=$dir/slurm.conf
export SLURM_CONF=$conf
node=$(hostname -s)

running() { [ -f "$dir/$1.pid" ] && kill -0 "$(cat "$dir/$1.pid")" 2>/dev/null; }

write_config() {
  mkdir -p "$dir/state" "$dir/spool" "$dir/log"
  local cpus memory
  cpus=$(nproc)
  memory=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
  cat > "$conf.tmp" <<CONF
# Written by scripts/slurm-local.sh: one node, this machine.
ClusterName=auvsim-local
SlurmctldHost=$node(127.0.0.1)
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
MaxArraySize=100001
MaxJobCount=200000
SlurmdTimeout=60
InactiveLimit=0
KillWait=10
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
CONF
  mv "$conf.tmp" "$conf"
}

start_munge() {
  if munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1; then return; fi
  if [ ! -s /etc/munge/munge.key ]; then
    mkdir -p /etc/munge
    dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
    chmod 400 /etc/munge/munge.key
  fi
  mkdir -p /run/munge /var/lib/munge /var/log/munge
  munged --force
  for _ in $(seq 50); do
    if munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1; then return; fi
    sleep 0.1
  done
  echo "slurm-local: munged did not come up" >&2
  exit 1
}

up() {
  if running slurmctld && running slurmd && sinfo -h -o %T 2>/dev/null | grep -qE 'idle|mixed|alloc'; then
    echo "slurm-local: already up ($conf)"
    return
  fi
  write_config
  start_munge
  running slurmctld || slurmctld -f "$conf"
  running slurmd || slurmd -f "$conf"
  for _ in $(seq 100); do
    state=$(sinfo -h -o %T 2>/dev/null || true)
    case "$state" in
      idle*|mixed*|alloc*) echo "slurm-local: up, node $node ($(nproc) CPUs), SLURM_CONF=$conf"; return ;;
      down*|drain*) scontrol update nodename="$node" state=resume 2>/dev/null || true ;;
    esac
    sleep 0.2
  done
  echo "slurm-local: the node did not become idle; see $dir/log" >&2
  sinfo >&2 || true
  exit 1
}

down() {
  for daemon in slurmd slurmctld; do
    if running "$daemon"; then
      pid=$(cat "$dir/$daemon.pid")
      kill "$pid"
      for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    fi
  done
  echo "slurm-local: down"
}

case "${1:-}" in
  up) up ;;
  down) down ;;
  env) echo "export SLURM_CONF=$conf" ;;
  *) echo "usage: $0 up|down|env" >&2; exit 2 ;;
esac
