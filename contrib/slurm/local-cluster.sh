#!/usr/bin/env bash
# A throw-away single-node Slurm cluster on this machine, for trying the farm
# scripts and for quatray's integration test. Everything lives in one folder:
# munged's key and socket, slurm.conf, the controller's state, the daemons'
# spool, logs and pid files. Nothing under /etc or /var is touched, and the
# ports are free ones above 20000, so it can run beside a real installation.
#
#   local-cluster.sh start DIR   start munged, slurmctld and slurmd; wait until the
#                                node is idle; prints `export SLURM_CONF=DIR/slurm.conf`
#   local-cluster.sh stop DIR    stop the three daemons by the pids they wrote
#
# Needs root (slurmd starts jobs) and Debian's slurm-wlm and munge packages.
# proctrack/linuxproc and task/none need no cgroups, so it also runs in a container.
set -euo pipefail

usage() {
  echo "usage: $0 start|stop DIR" >&2
  exit 2
}

port_is_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

free_port_after() {
  local port=$1
  while ! port_is_free "$port"; do port=$((port + 1)); done
  echo "$port"
}

start_munge() {
  local dir=$1
  mkdir -p "$dir/run" && chmod 755 "$dir/run"
  mkdir -p "$dir/munge" && chmod 700 "$dir/munge"
  # munged insists: key readable by its user only, socket folder open to all.
  head -c 1024 /dev/urandom >"$dir/munge/munge.key"
  chmod 400 "$dir/munge/munge.key"
  munged --socket="$dir/run/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/run/munged.pid" --log-file="$dir/log/munged.log" \
    --seed-file="$dir/munge/munged.seed"
}

write_slurm_conf() {
  local dir=$1 host=$2 cpus=$3 memory_mib=$4
  local ctld_port slurmd_port
  ctld_port=$(free_port_after $((20000 + $$ % 20000)))
  slurmd_port=$(free_port_after $((ctld_port + 1)))
  cat >"$dir/slurm.conf" <<EOF
# Written by quatray's contrib/slurm/local-cluster.sh; removed with its folder.
# MinJobAge keeps finished jobs in scontrol's view for an hour (there is no accounting).
ClusterName=quatray-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/run/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
MpiDefault=none
ReturnToService=2
MinJobAge=3600
KillWait=5
# Start batch jobs as soon as a slot frees (the default may wait up to 3 s): an array
# of 8 short tasks on 2 cores went from 6.5-8.0 s to 4.0 s.
SchedulerParameters=batch_sched_delay=0
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory_mib State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

wait_for_idle_node() {
  local dir=$1
  for _ in $(seq 100); do
    if SLURM_CONF="$dir/slurm.conf" sinfo --noheader --format=%t 2>/dev/null | grep -qx idle; then
      return 0
    fi
    sleep 0.2
  done
  echo "local-cluster: the node did not become idle in 20 s; see $dir/log" >&2
  SLURM_CONF="$dir/slurm.conf" sinfo >&2 || true
  return 1
}

# slurmd 22.05 initialises its cgroup plugin even with proctrack/linuxproc and task/none,
# and stops when /sys/fs/cgroup holds no cgroup file system: so in a bare chroot (a
# debootstrap'd Debian, as a fresh-machine check makes) it never starts, while every
# booted machine or container has one. There, slurmd gets a private mount namespace with
# a tmpfs and an empty named hierarchy in it, which is all its cgroup/v1 plugin reads;
# the machine's own mounts are not touched, and the namespace ends with slurmd.
start_slurmd() {
  local dir=$1
  if mountpoint -q /sys/fs/cgroup; then
    slurmd -f "$dir/slurm.conf"
    return
  fi
  echo "local-cluster: no cgroup file system at /sys/fs/cgroup (a chroot?): slurmd gets" \
    "a private one" >&2
  # --propagation unchanged: a chroot's / is no mount point, so unshare cannot make it
  # private; /sys is one (made private here, in this namespace only, so that nothing
  # mounted below it shows outside).
  unshare --mount --propagation unchanged sh -c '
    mount --make-rprivate /sys &&
    mount -t tmpfs -o mode=755 quatray-cgroup /sys/fs/cgroup &&
    mkdir /sys/fs/cgroup/systemd &&
    mount -t cgroup -o none,name=systemd quatray-cgroup /sys/fs/cgroup/systemd &&
    exec slurmd -f "$1"' sh "$dir/slurm.conf"
}

start() {
  local dir=$1
  [ "$(id -u)" -eq 0 ] || { echo "local-cluster: needs root (slurmd starts the jobs)" >&2; exit 1; }
  for tool in munged slurmctld slurmd sinfo; do
    command -v "$tool" >/dev/null ||
      { echo "local-cluster: $tool not found: apt-get install slurm-wlm munge" >&2; exit 1; }
  done
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd)
  chmod 755 "$dir"
  mkdir -p "$dir/log" "$dir/state" "$dir/spool"
  start_munge "$dir"
  local host memory_mib
  host=$(hostname -s)
  memory_mib=$(($(awk '/^MemTotal:/ {print $2}' /proc/meminfo) * 9 / 10 / 1024))
  write_slurm_conf "$dir" "$host" "$(nproc)" "$memory_mib"
  slurmctld -f "$dir/slurm.conf" -i
  start_slurmd "$dir"
  wait_for_idle_node "$dir"
  echo "export SLURM_CONF=$dir/slurm.conf"
}

stop_daemon() {
  local pid_file=$1
  [ -s "$pid_file" ] || return 0
  local pid
  pid=$(cat "$pid_file")
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 50); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null || true
}

stop() {
  local dir=$1
  stop_daemon "$dir/run/slurmd.pid"
  stop_daemon "$dir/run/slurmctld.pid"
  stop_daemon "$dir/run/munged.pid"
}

[ $# -eq 2 ] || usage
case $1 in
  start) start "$2" ;;
  stop) stop "$2" ;;
  *) usage ;;
esac
