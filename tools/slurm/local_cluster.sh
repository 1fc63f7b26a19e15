#!/usr/bin/env bash
# A one-node Slurm cluster on this machine for tools/slurm_selftest.sh (source it, then call
# local_cluster_start DIR and local_cluster_stop). Everything lives under DIR and listens on
# 127.0.0.1 only: munged with its own key and socket, slurmctld and slurmd (node "localhost" with the
# machine's real CPUs and memory), no cgroups (proctrack/linuxproc, task/none), no accounting.
# After local_cluster_start, SLURM_CONF points at DIR/slurm.conf, so sbatch/squeue/sacct use it.
# Needs root (slurmd runs jobs as the submitting user) and Debian's slurm-wlm and munge.

LOCAL_CLUSTER_PIDS=()

# Writes DIR/slurm.conf for this machine.
local_cluster_write_conf() {
  local dir=$1 cpus mem_mb
  cpus=$(nproc)
  mem_mb=$(( $(awk '/^MemTotal:/ {print $2}' /proc/meminfo) / 1024 - 512 ))
  cat > "$dir/slurm.conf" <<CONF
ClusterName=ppcselftest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=${PPC_SLURMCTLD_PORT:-16817}
SlurmdPort=${PPC_SLURMD_PORT:-16818}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
SlurmdTimeout=60
InactiveLimit=0
KillWait=5
MinJobAge=600
PlugStackConfig=$dir/plugstack.conf
NodeName=localhost NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  : > "$dir/plugstack.conf"
}

# Waits up to $2 s for command $1 to succeed.
local_cluster_wait() {
  local i
  for ((i = 0; i < $2 * 4; ++i)); do
    if eval "$1" > /dev/null 2>&1; then return 0; fi
    sleep 0.25
  done
  echo "local cluster: timed out waiting for: $1" >&2
  return 1
}

local_cluster_start() {
  local dir=$1
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool"
  chmod 711 "$dir/munge"
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1 count=1024 status=none
  chmod 400 "$dir/munge/munge.key"
  munged --foreground --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" \
    > "$dir/munge/munged.stdout" 2>&1 &
  LOCAL_CLUSTER_PIDS+=($!)
  local_cluster_wait "munge --socket='$dir/munge/munge.socket' -n | unmunge --socket='$dir/munge/munge.socket'" 20
  local_cluster_write_conf "$dir"
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -D -i -f "$SLURM_CONF" > "$dir/slurmctld.stdout" 2>&1 &
  LOCAL_CLUSTER_PIDS+=($!)
  local_cluster_wait "scontrol ping | grep -q UP" 30
  slurmd -D -N localhost -f "$SLURM_CONF" > "$dir/slurmd.stdout" 2>&1 &
  LOCAL_CLUSTER_PIDS+=($!)
  local_cluster_wait "sinfo -h -N -o %T | grep -Eq '^(idle|mixed|allocated)'" 60
}

# Stops the daemons this shell started (by pid), newest first.
local_cluster_stop() {
  local i pid
  for ((i = ${#LOCAL_CLUSTER_PIDS[@]} - 1; i >= 0; --i)); do
    pid=${LOCAL_CLUSTER_PIDS[i]}
    kill "$pid" 2> /dev/null || true
    wait "$pid" 2> /dev/null || true
  done
  LOCAL_CLUSTER_PIDS=()
}
