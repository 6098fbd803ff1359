#!/usr/bin/env bash
# A real single-node Slurm cluster (munged, slurmctld, slurmd) for RigForge's tests, everything inside DIR.
#
# Usage:
#   eval "$(scripts/slurm-single-node.sh start DIR)"   # prints only: export SLURM_CONF=DIR/slurm.conf
#   scripts/slurm-single-node.sh stop DIR              # stops the daemons started for DIR, waits for them
#
# start: writes DIR/slurm.conf (one node, `hostname -s`, nproc cores, MemTotal; default partition rigforge),
# a munge key and socket in DIR/munge, state/spool/log/pid folders; starts the daemons as root and waits until
# sinfo shows the node idle. Daemons already running for DIR are stopped first. Exit 77 with a one-line
# reason on stderr when the daemons cannot run here (no packages, not root, a daemon dies at start); exit 1
# on a timeout (SLURM_START_TIMEOUT seconds, default 60), both with the daemons' log tails.
# Needs the Debian packages slurm-wlm and munge. Uses the default ports 6817 (slurmctld) and 6818 (slurmd).
set -euo pipefail

exec 3>&1 1>&2 # stdout is only for the export line; everything else goes to stderr
cmd=${1:-}
[[ ($cmd == start || $cmd == stop) && $# -eq 2 ]] || { echo "usage: $0 start|stop DIR"; exit 2; }
[[ $2 != *[[:space:]]* ]] || { echo "$0: DIR must have no spaces (slurm.conf paths cannot)"; exit 2; }
mkdir -p "$2"
dir=$(cd "$2" && pwd -P)
conf=$dir/slurm.conf
export SLURM_CONF=$conf

# Alive and really the daemon named $2: pid files outlive their processes, pids get reused, and this
# machine's PID 1 may leave exited daemons as zombies for a while.
alive() {
  local pid=$1 name=$2 stat
  [[ $pid =~ ^[0-9]+$ ]] && stat=$(cat "/proc/$pid/stat" 2>/dev/null) || return 1
  [[ $(cat "/proc/$pid/comm" 2>/dev/null) == "$name" && ${stat##*) } != Z* ]]
}
pid_of() { cat "$dir/run/$1.pid" 2>/dev/null || true; }

# slurmstepd and the jobs' processes outlive a killed slurmd or slurmctld; slurmd's environment and every job's
# (Slurm sets it even under --export=NONE) carry SLURM_CONF, which tells ours apart. Never us or our callers.
our_job_procs() {
  local p env mine=" $$ " q=$$
  while q=$(awk '{print $4}' "/proc/$q/stat" 2>/dev/null) && ((q > 1)); do mine+="$q "; done
  for p in /proc/[0-9]*; do
    p=${p#/proc/}
    [[ $mine == *" $p "* ]] && continue
    env=$({ tr '\0' '\n' <"/proc/$p/environ"; } 2>/dev/null) || continue
    grep -qxF "SLURM_CONF=$conf" <<<"$env" || continue
    [[ $(cat "/proc/$p/comm" 2>/dev/null) == slurmstepd ]] || grep -q '^SLURM_JOB_ID=' <<<"$env" && echo "$p"
  done
  return 0
}

stop_all() {
  local name pid pids=() i
  # Cancel jobs first so that their steps and processes end through Slurm (proctrack kills the job's tree).
  if alive "$(pid_of slurmctld)" slurmctld; then
    squeue -h -o %A 2>/dev/null | xargs -r scancel 2>/dev/null || true
    for ((i = 0; i < 40; i++)); do [[ -z $(squeue -h -o %A 2>/dev/null) ]] && break; sleep 0.25; done
  fi
  for name in slurmd slurmctld munged; do
    pid=$(pid_of "$name")
    if alive "$pid" "$name"; then kill -TERM "$pid" && pids+=("$pid:$name"); fi
  done
  for ((i = 0; i < 100; i++)); do # up to 20 s, then SIGKILL
    local left=()
    for pid in "${pids[@]}"; do alive "${pid%%:*}" "${pid#*:}" && left+=("$pid"); done
    pids=("${left[@]}")
    ((${#pids[@]})) || break
    sleep 0.2
  done
  for pid in "${pids[@]}"; do
    echo "slurm-single-node: ${pid#*:} ignored SIGTERM, killing"
    kill -KILL "${pid%%:*}" || true
  done
  local procs=()
  mapfile -t procs < <(our_job_procs)
  if ((${#procs[@]})); then
    echo "slurm-single-node: killing leftover job processes ${procs[*]}"
    kill -KILL "${procs[@]}" 2>/dev/null || true
  fi
  rm -f "$dir"/run/*.pid
}

log_tails() {
  local f
  for f in "$dir"/log/*.log "$dir"/log/*.stderr "$dir"/munge/munged.log; do
    [[ -s $f ]] && { echo "--- tail of $f"; tail -n 15 "$f"; }
  done
  return 0
}

skip() { # the tests take 77 as "skipped", with this line as the reason
  log_tails
  stop_all
  echo "slurm-single-node: cannot run Slurm here: $*"
  exit 77
}

if [[ $cmd == stop ]]; then
  stop_all
  echo "slurm-single-node: stopped the daemons of $dir"
  exit 0
fi

for b in munged munge slurmctld slurmd sinfo sbatch squeue scancel scontrol; do
  command -v "$b" >/dev/null || skip "$b not found (install the Debian packages slurm-wlm and munge)"
done
((EUID == 0)) || skip "the daemons run as root here (SlurmUser=root) and this is uid $EUID"
t0=$SECONDS t0_real=$EPOCHREALTIME
stop_all # a second start on the same DIR restarts cleanly
rm -rf "$dir/state" "$dir/spool" "$dir/log" "$dir/run"
mkdir -p "$dir/state" "$dir/spool" "$dir/log" "$dir/run" "$dir/munge"
# munged wants its socket's folder searchable by all, and a key only its owner reads.
chmod 755 "$dir/munge"
if [[ ! -s $dir/munge/munge.key ]]; then
  head -c 1024 /dev/urandom >"$dir/munge/munge.key"
fi
chmod 400 "$dir/munge/munge.key"
rm -f "$dir/munge/munged.log"

node=$(hostname -s)
ctld_host=$node node_addr=
# Slurm resolves the node and controller names; a hostname missing from /etc/hosts and DNS gets loopback.
if ! getent hosts "$node" >/dev/null; then
  echo "slurm-single-node: $node does not resolve, using 127.0.0.1"
  ctld_host="$node(127.0.0.1)" node_addr="NodeAddr=127.0.0.1"
fi
cpus=$(nproc)
mem=$(($(awk '/^MemTotal:/ {print $2}' /proc/meminfo) / 1024))

cat >"$conf" <<EOF
# Written by scripts/slurm-single-node.sh: a single-node cluster for RigForge's tests.
ClusterName=rigforge
SlurmctldHost=$ctld_host
SlurmUser=root
SlurmdUser=root
# munge through the munged of this folder, never the system's socket
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# plugins that need neither systemd nor cgroup delegation (containers, CI)
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MpiDefault=none
MailProg=/bin/true
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
# finished jobs stay in scontrol show job for 5 minutes; a fresh node is idle at once; short kill grace
MinJobAge=300
ReturnToService=2
KillWait=5
InactiveLimit=0
# the configured cores and memory hold even where slurmd sees the hardware differently (cpusets, cgroups)
SlurmdParameters=config_overrides
NodeName=$node $node_addr CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=rigforge Nodes=$node Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF

for port in 6817 6818; do # a port taken by someone else's daemon makes ours die with a less clear message
  if (exec 9<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then skip "port $port is in use on 127.0.0.1"; fi
done

# the daemons must not keep fd 3 (the caller's stdout) open, or "$(... start DIR)" never returns
munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" --pid-file="$dir/run/munged.pid" \
  --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" --num-threads=10 \
  </dev/null 2>"$dir/log/munged.stderr" 3>&- || skip "munged did not start"
munge -S "$dir/munge/munge.socket" -n </dev/null | unmunge -S "$dir/munge/munge.socket" >/dev/null ||
  skip "munge credentials do not round-trip through $dir/munge/munge.socket"
slurmctld -f "$conf" </dev/null 2>"$dir/log/slurmctld.stderr" 3>&- || skip "slurmctld did not start"
slurmd -f "$conf" </dev/null 2>"$dir/log/slurmd.stderr" 3>&- || skip "slurmd did not start"

timeout=${SLURM_START_TIMEOUT:-60}
state=
declare -A seen=()
while ((SECONDS - t0 < timeout)); do
  for name in munged slurmctld slurmd; do
    # the pid file appears a moment after the daemon forks, and may go when it exits
    pid=$(pid_of "$name")
    [[ -z $pid ]] || seen[$name]=1
    if [[ -n ${seen[$name]:-} ]] && ! alive "$pid" "$name"; then skip "$name died at start"; fi
  done
  state=$(sinfo -h -n "$node" -o %T 2>/dev/null || true)
  if [[ $state == idle ]]; then
    took=$(awk "BEGIN {printf \"%.1f\", $EPOCHREALTIME - $t0_real}")
    echo "slurm-single-node: node $node idle ($cpus cores, $mem MiB) after $took s; SLURM_CONF=$conf"
    echo "export SLURM_CONF=$conf" >&3
    exit 0
  fi
  sleep 0.5
done
log_tails
stop_all
echo "slurm-single-node: node $node not idle after $timeout s (state '${state:-none}')"
exit 1
