# A throw-away single-node Slurm cluster for tests, started by hand (no systemd): its own munged
# (own key and socket), slurmctld and slurmd, all state, logs and sockets under $SLURM_TEST_DIR,
# clients pointed at it through SLURM_CONF. Sourced by slurm_test.sh; needs root (slurmd runs
# jobs as their user) and the Debian packages slurm-wlm and munge. The daemons are stopped by
# the PIDs they were started with (slurm_cluster_stop), never by name.

SLURM_TEST_SKIP=77  # ctest SKIP_RETURN_CODE

slurm_cluster_skip_reason() {
  if [ "$(id -u)" -ne 0 ]; then echo "not root (slurmd must run as root)"; return; fi
  local b
  for b in munged mungekey slurmctld slurmd sbatch scontrol squeue; do
    if ! command -v "$b" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$b" ]; then
      echo "'$b' not installed (apt-get install slurm-wlm munge)"; return
    fi
  done
}

# A TCP port nothing listens on (from /proc/net/tcp{,6}), in 20000-59999.
slurm_free_port() {
  local port hex
  while :; do
    port=$((20000 + RANDOM % 40000))
    hex=$(printf ':%04X ' "$port")
    grep -q "$hex" /proc/net/tcp /proc/net/tcp6 2>/dev/null || { echo "$port"; return; }
  done
}

# slurm_cluster_start DIR: starts the cluster; exports SLURM_CONF; returns non-zero on failure.
slurm_cluster_start() {
  SLURM_TEST_DIR=$1
  local d=$SLURM_TEST_DIR node cpus
  node=$(hostname -s)
  cpus=$(nproc)
  mkdir -p "$d/munge" "$d/state" "$d/spool" "$d/log"
  chmod 700 "$d/munge"
  PATH=$PATH:/usr/sbin
  mungekey --create --keyfile="$d/munge/munge.key" --force >/dev/null 2>&1 ||
    dd if=/dev/urandom of="$d/munge/munge.key" bs=1024 count=1 status=none
  chmod 600 "$d/munge/munge.key"
  munged --force --socket="$d/munge/munge.sock" --key-file="$d/munge/munge.key" \
    --pid-file="$d/munge/munged.pid" --log-file="$d/log/munged.log" --seed-file="$d/munge/seed" || return 1
  MUNGED_PID=$(cat "$d/munge/munged.pid")

  cat >"$d/slurm.conf" <<CONF
ClusterName=voxsurftest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$(slurm_free_port)
SlurmdPort=$(slurm_free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$d/munge/munge.sock
CredType=cred/munge
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SchedulerParameters=sched_min_interval=0,batch_sched_delay=0
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
KillWait=5
MinJobAge=600
JobRequeue=1
PlugStackConfig=$d/plugstack.conf
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
  : >"$d/plugstack.conf"
  export SLURM_CONF=$d/slurm.conf
  slurmctld -f "$SLURM_CONF" -i || return 1
  SLURMCTLD_PID=$(slurm_wait_pidfile "$d/slurmctld.pid") || return 1
  slurmd -f "$SLURM_CONF" -N "$node" || return 1
  SLURMD_PID=$(slurm_wait_pidfile "$d/slurmd.pid") || return 1
  local i
  for i in $(seq 1 200); do
    if sinfo -h -N -o '%t' 2>/dev/null | grep -qx 'idle'; then return 0; fi
    sleep 0.05
  done
  echo "slurm: the node did not come up idle; sinfo says: $(sinfo -h -N -o '%t %E' 2>&1)" >&2
  return 1
}

slurm_wait_pidfile() {
  local i
  for i in $(seq 1 200); do
    if [ -s "$1" ]; then cat "$1"; return 0; fi
    sleep 0.025
  done
  echo "slurm: no pid file $1" >&2
  return 1
}

# Stops the daemons by the PIDs recorded at start, then waits for them.
slurm_cluster_stop() {
  local p
  for p in ${SLURMD_PID:-} ${SLURMCTLD_PID:-} ${MUNGED_PID:-}; do kill "$p" 2>/dev/null || true; done
  for p in ${SLURMD_PID:-} ${SLURMCTLD_PID:-} ${MUNGED_PID:-}; do
    for _ in $(seq 1 100); do kill -0 "$p" 2>/dev/null || break; sleep 0.05; done
    kill -9 "$p" 2>/dev/null || true
  done
  SLURMD_PID= SLURMCTLD_PID= MUNGED_PID=
}

slurm_dump_logs() {
  local f
  for f in "$SLURM_TEST_DIR"/log/*.log; do
    echo "----- $f (last 30 lines)" >&2
    tail -n 30 "$f" >&2 || true
  done
}
