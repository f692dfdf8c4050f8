#!/usr/bin/env bash
# Starts, stops and reports a one-node Slurm cluster on this machine (for the
# cluster sweep's test and for trying sweeps on a laptop), from Debian's
# packages (scripts/setup.sh installs them) and without systemd.
#
# Usage: scripts/slurm_local.sh start|stop|status      (as root: sudo on a laptop)
#   start   starts munged, slurmctld and slurmd and waits (up to
#           AUTODRIVE_SLURM_TIMEOUT s, default 60) until the node is idle;
#           idempotent. Messages go to stderr; the only line on stdout, the
#           last one, is `export SLURM_CONF=...`, which the client commands
#           (sbatch, squeue, scontrol, scancel, srun, sinfo) need:
#             eval "$(scripts/slurm_local.sh start | tail -1)"
#   stop    cancels every job, then stops slurmd, slurmctld and munged (the
#           last only when this script started it) by their pid files:
#           SIGTERM, up to 10 s, then SIGKILL; idempotent.
#   status  says what runs and the node's state; exits 0 when all is up, 3 if not.
# Everything but munged's socket lives in a private state directory,
# ${AUTODRIVE_SLURM_DIR:-$HOME/.cache/autodrive/slurm} (under sudo, the invoking
# user's home, so that user's sbatch can read slurm.conf): slurm.conf, spool,
# saved state, pid files and logs (slurmctld.log, slurmd.log). The ports are
# AUTODRIVE_SLURMCTLD_PORT (6817) and AUTODRIVE_SLURMD_PORT (6818).
# /etc/slurm/slurm.conf is never read nor written.
#
# Gotchas, one a line:
# - The packages ship only systemd units: /run/munge is made here (owned by munge)
#   and munged is run as the munge user (runuser -u munge -- munged).
# - munged needs /etc/munge/munge.key (owned munge, mode 0400): made with mungekey if absent.
# - An munged already answering on /run/munge (a laptop's service) is used, and left running.
# - MailProg=/bin/true: there is no mail program.
# - The node line is `slurmd -C`'s, with NodeAddr=127.0.0.1 so no name has to resolve.
# - SchedulerParameters=batch_sched_delay=0, else each round of tasks waits about 3 s.
# - No accounting (accounting_storage/none, jobacct_gather/none); MinJobAge=300
#   so that `scontrol show job -o ID` still shows a finished job for 5 minutes.
# - No cgroups: ProctrackType=proctrack/linuxproc, TaskPlugin=task/none.
# - select/cons_tres with CR_Core, so that 1-CPU array tasks share the node
#   (one task per core; on a hyperthreaded laptop a task takes both threads of a core).
# - KillWait=5: scancel sends SIGTERM, then SIGKILL 5 s later.
# - ReturnToService=2: a node that was down (a killed slurmd) comes back by itself.
# - The scheduler runs on a 1 s tick, and first about 3 s after slurmctld starts:
#   the first job after start waits that long, later rounds of tasks up to 1 s.
# - Some inits (in containers, VMs) reap orphans late: a zombie counts as stopped.
# - stop cancels the jobs first: slurmd's job steps (slurmstepd) outlive slurmd.
set -euo pipefail

PATH="$PATH:/usr/sbin:/sbin"
# Under sudo the state directory is the invoking user's (whose client commands
# must read slurm.conf), and its parents are made as that user.
OWNER_HOME="$HOME"
if [[ $(id -u) -eq 0 && -n "${SUDO_USER:-}" && "$SUDO_USER" != root ]]; then
  OWNER_HOME=$(getent passwd "$SUDO_USER" | cut -d: -f6)
fi
DIR=$(realpath -m "${AUTODRIVE_SLURM_DIR:-$OWNER_HOME/.cache/autodrive/slurm}")
if [[ "$DIR" =~ [[:space:]] ]]; then
  echo "slurm_local: the state directory '$DIR' has a space, which slurm.conf cannot hold; set AUTODRIVE_SLURM_DIR" >&2
  exit 2
fi
CONF="$DIR/slurm.conf"
TIMEOUT="${AUTODRIVE_SLURM_TIMEOUT:-60}"
CTLD_PORT="${AUTODRIVE_SLURMCTLD_PORT:-6817}"
SLURMD_PORT="${AUTODRIVE_SLURMD_PORT:-6818}"
MUNGE_PID=/run/munge/munged.pid
MUNGE_OURS="$DIR/munged.ours" # present while munged is the one this script started
export SLURM_CONF="$CONF"

say() { echo "slurm_local: $*" >&2; }
die() {
  say "$*"
  exit 1
}

# Whether process $1 runs: a zombie does not (an init that reaps late keeps
# exited daemons as zombies for a second or two, and kill -0 still succeeds).
running() {
  local stat
  stat=$(cat "/proc/$1/stat" 2>/dev/null) || return 1
  stat=${stat##*) }
  [[ "${stat%% *}" != Z ]]
}

# The pid in file $2 when that process runs and is named $1*; fails otherwise.
live_pid() {
  local name=$1 file=$2 pid comm
  [[ -s "$file" ]] || return 1
  pid=$(<"$file")
  [[ "$pid" =~ ^[0-9]+$ ]] || return 1
  running "$pid" || return 1
  comm=$(cat "/proc/$pid/comm" 2>/dev/null) || return 1
  [[ "$comm" == "$name"* ]] || return 1
  echo "$pid"
}

# SIGTERM, up to 10 s, then SIGKILL, for the process of pid file $2 (named $1).
stop_pid() {
  local name=$1 file=$2 pid i
  if ! pid=$(live_pid "$name" "$file"); then
    say "$name is not running"
    rm -f "$file"
    return 0
  fi
  kill -TERM "$pid" 2>/dev/null || true
  for ((i = 0; i < 200; i++)); do
    running "$pid" || break
    sleep 0.05
  done
  if running "$pid"; then
    say "$name ($pid) ignored SIGTERM for 10 s; sending SIGKILL"
    kill -KILL "$pid" 2>/dev/null || true
    for ((i = 0; i < 50; i++)); do
      running "$pid" || break
      sleep 0.1
    done
  fi
  rm -f "$file"
  say "stopped $name ($pid)"
}

munge_works() { munge -n 2>/dev/null | unmunge >/dev/null 2>&1; }

node_name() { slurmd -C | head -1 | sed -n 's/^NodeName=\([^ ]*\).*/\1/p'; }

# The node's state as sinfo prints it (idle, mixed, down*, ...), empty when unknown.
node_state() { timeout 3 sinfo -h -N -n "$1" -o %T 2>/dev/null | head -1 || true; }

slurm_up() {
  live_pid slurmctld "$DIR/slurmctld.pid" >/dev/null && live_pid slurmd "$DIR/slurmd.pid" >/dev/null && munge_works
}

need_root() {
  [[ $(id -u) -eq 0 ]] || die "needs root (slurmd runs as root): sudo $0 $1"
}

start_munged() {
  local key=/etc/munge/munge.key i
  if munge_works; then
    if [[ -f "$MUNGE_OURS" ]]; then say "munged is running"; else say "using the munged that is already running"; fi
    return 0
  fi
  if [[ ! -s "$key" ]]; then
    say "making the munge key $key"
    install -d -o munge -g munge -m 0700 /etc/munge
    mungekey --create --keyfile="$key"
    chown munge:munge "$key"
    chmod 0400 "$key"
  fi
  install -d -o munge -g munge -m 0755 /run/munge
  install -d -o munge -g munge -m 0700 /var/lib/munge /var/log/munge
  # A munged killed by SIGKILL leaves its pid file and socket behind; --force takes them over.
  runuser -u munge -- munged --force
  touch "$MUNGE_OURS"
  for ((i = 0; i < 50; i++)); do
    munge_works && break
    sleep 0.1
  done
  munge_works || die "munged does not answer; see /var/log/munge/munged.log"
  say "started munged ($(live_pid munged "$MUNGE_PID" || echo '?'))"
}

write_conf() {
  local node_line=$1 node=$2
  cat >"$CONF" <<EOF
# Written by scripts/slurm_local.sh start (made anew at each start): a one-node cluster.
ClusterName=autodrive
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/slurmctld.log
SlurmdLogFile=$DIR/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MinJobAge=300
KillWait=5
ReturnToService=2
InactiveLimit=0
SlurmctldTimeout=30
SlurmdTimeout=60
Waittime=0
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
}

logs_tail() {
  local f
  for f in "$DIR/slurmctld.log" "$DIR/slurmd.log"; do
    [[ -f "$f" ]] || continue
    echo "--- tail of $f" >&2
    tail -n 15 "$f" >&2
  done
}

cmd_start() {
  local node node_line state t0 ms i b p
  need_root start
  for b in munged munge unmunge mungekey slurmctld slurmd sinfo scontrol scancel squeue; do
    command -v "$b" >/dev/null || die "$b is missing; install the packages with scripts/setup.sh"
  done
  node=$(node_name)
  [[ -n "$node" ]] || die "slurmd -C printed no node name"
  if slurm_up && [[ "$(node_state "$node")" =~ ^(idle|mixed|allocated|completing) ]]; then
    say "already up (node $node: $(node_state "$node"))"
    echo "export SLURM_CONF=$CONF"
    return 0
  fi
  t0=$(date +%s%N)
  if [[ ! -d "$DIR" && "$OWNER_HOME" != "$HOME" ]]; then
    runuser -u "$SUDO_USER" -- mkdir -p "$DIR"
  fi
  mkdir -p "$DIR/state" "$DIR/spool"
  start_munged
  # A half-up cluster (one daemon left) is restarted whole with the new slurm.conf.
  stop_pid slurmd "$DIR/slurmd.pid" 2>/dev/null
  stop_pid slurmctld "$DIR/slurmctld.pid" 2>/dev/null
  for p in "$CTLD_PORT" "$SLURMD_PORT"; do
    if (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
      die "port $p is in use (another Slurm?); choose others with AUTODRIVE_SLURMCTLD_PORT and AUTODRIVE_SLURMD_PORT"
    fi
  done
  node_line=$(slurmd -C | head -1)
  write_conf "$node_line" "$node"
  slurmctld -f "$CONF" || { logs_tail; die "slurmctld did not start"; }
  slurmd -f "$CONF" || { logs_tail; die "slurmd did not start"; }
  for ((i = 0; i < TIMEOUT * 5; i++)); do
    # The daemons write their pid files just after forking; one that is gone has failed.
    for b in slurmctld slurmd; do
      if { [[ -s "$DIR/$b.pid" ]] || ((i >= 10)); } && ! live_pid "$b" "$DIR/$b.pid" >/dev/null; then
        logs_tail
        die "$b exited during start; logs in $DIR"
      fi
    done
    state=$(node_state "$node")
    [[ "$state" == idle ]] && break
    sleep 0.2
  done
  if [[ "$state" != idle ]]; then
    logs_tail
    die "node $node is not idle after ${TIMEOUT} s (state: ${state:-unknown}); logs in $DIR"
  fi
  ms=$((($(date +%s%N) - t0) / 1000000))
  say "up in $((ms / 1000)).$(printf %03d $((ms % 1000))) s: node $node idle, partition debug; logs in $DIR"
  echo "export SLURM_CONF=$CONF"
}

cmd_stop() {
  local i
  need_root stop
  if live_pid slurmctld "$DIR/slurmctld.pid" >/dev/null && [[ -n "$(timeout 10 squeue -h -o %i 2>/dev/null)" ]]; then
    say "cancelling every job"
    timeout 10 scancel --partition=debug 2>/dev/null || true
    for ((i = 0; i < 100; i++)); do
      [[ -z "$(timeout 10 squeue -h -o %i 2>/dev/null)" ]] && break
      sleep 0.2
    done
  fi
  stop_pid slurmd "$DIR/slurmd.pid"
  stop_pid slurmctld "$DIR/slurmctld.pid"
  if [[ -f "$MUNGE_OURS" ]]; then
    stop_pid munged "$MUNGE_PID"
    rm -f "$MUNGE_OURS"
  elif munge_works; then
    say "leaving the munged that this script did not start"
  else
    say "munged is not running"
  fi
}

cmd_status() {
  local name file pid up=0 node
  for name in munged slurmctld slurmd; do
    file="$DIR/$name.pid"
    [[ "$name" == munged ]] && file="$MUNGE_PID"
    if pid=$(live_pid "$name" "$file"); then
      say "$name running ($pid)"
    elif [[ "$name" == munged ]] && munge_works; then
      say "munged running (not started here)"
    else
      say "$name not running"
      up=3
    fi
  done
  if live_pid slurmctld "$DIR/slurmctld.pid" >/dev/null; then
    node=$(node_name)
    say "node $node: $(node_state "$node"); SLURM_CONF=$CONF"
    [[ "$(node_state "$node")" =~ ^(idle|mixed|allocated|completing) ]] || up=3
  fi
  return "$up"
}

case "${1:-}" in
  start) cmd_start ;;
  stop) cmd_stop ;;
  status) cmd_status ;;
  *)
    echo "usage: $0 start|stop|status" >&2
    exit 2
    ;;
esac
