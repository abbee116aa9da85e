#!/usr/bin/env bash
# A real Slurm: starts munge, slurmctld and slurmd on localhost (a private configuration in
# the work folder, its own ports), submits tools/renderfarm/slurm/flypath-array.sbatch as a
# job array of 4 tasks for a 24-frame sequence, waits for it, compares the frames byte for
# byte with one local run, and stops the daemons. Skips (exit 77) where slurm-wlm or munge
# is missing (tools/test.sh --farm installs them). Needs root (the daemons run as root here).
source "$(dirname "$0")/farm_common.sh"
for tool in slurmctld slurmd sbatch munged; do
  command -v "$tool" >/dev/null || {
    echo "SKIPPED: $tool is missing (apt-get install slurm-wlm munge; tools/test.sh --farm does)" >&2
    exit 77
  }
done
[ "$(id -u)" -eq 0 ] || { echo "SKIPPED: the Slurm test starts daemons and needs root" >&2; exit 77; }

slurm=$work/slurm
rm -rf "$slurm"
mkdir -p "$slurm/state" "$slurm/spool"
conf=$slurm/slurm.conf
cpus=$(nproc)
cat >"$conf" <<CONF
ClusterName=flypath-test
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
SlurmctldPort=${FLYPATH_SLURMCTLD_PORT:-16817}
SlurmdPort=${FLYPATH_SLURMD_PORT:-16818}
StateSaveLocation=$slurm/state
SlurmdSpoolDir=$slurm/spool
SlurmctldPidFile=$slurm/slurmctld.pid
SlurmdPidFile=$slurm/slurmd.pid
SlurmctldLogFile=$slurm/slurmctld.log
SlurmdLogFile=$slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmdTimeout=30
NodeName=localhost CPUs=$cpus State=UNKNOWN
PartitionName=flypath Nodes=localhost Default=YES MaxTime=30 State=UP
CONF
export SLURM_CONF=$conf

started_munge=0
munge_pid=$slurm/munged.pid
# Stops what the test started and waits until it is gone (a daemon still shutting down would
# hold the port and the spool for the next run): TERM, up to 10 s, then KILL.
stop_daemon() {  # stop_daemon PIDFILE
  [ -f "$1" ] || return 0
  local pid
  pid=$(cat "$1")
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
  echo "farm test: pid $pid ($1) ignored SIGTERM for 10 s; killing it" >&2
  kill -9 "$pid" 2>/dev/null || true
}
cleanup() {
  scontrol shutdown >/dev/null 2>&1 || true
  stop_daemon "$slurm/slurmd.pid"
  stop_daemon "$slurm/slurmctld.pid"
  if [ $started_munge -eq 1 ]; then stop_daemon "$munge_pid"; fi
  # Whatever the test started must be gone.
  local left
  left=$(pgrep -f -- "-f $conf|--pid-file=$munge_pid" || true)
  [ -z "$left" ] || echo "farm test: still running after cleanup: $left" >&2
}
trap cleanup EXIT

# munge: the key Debian's package made, or a fresh one; the daemon unless one runs already.
if ! munge -n >/dev/null 2>&1; then
  [ -f /etc/munge/munge.key ] || { mkdir -p /etc/munge; dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 2>/dev/null; }
  mkdir -p /run/munge /var/log/munge /var/lib/munge
  chown -R munge:munge /etc/munge /run/munge /var/log/munge /var/lib/munge 2>/dev/null || true
  chmod 0400 /etc/munge/munge.key
  if id munge >/dev/null 2>&1; then
    # munged runs as munge: its pid file goes where munge may write.
    mkdir -p "$slurm/munge" && chown munge "$slurm/munge"
    munge_pid=$slurm/munge/munged.pid
    runuser -u munge -- munged --pid-file="$munge_pid" 2>/dev/null ||
      munged --force --pid-file="$munge_pid"
  else
    munged --force --pid-file="$munge_pid"
  fi
  started_munge=1
  for _ in $(seq 50); do munge -n >/dev/null 2>&1 && break; sleep 0.1; done
fi
munge -n | unmunge >/dev/null || { echo "farm test: munge does not work" >&2; exit 1; }

slurmctld -c -f "$conf"
slurmd -c -f "$conf" -N localhost
for _ in $(seq 100); do
  state=$(sinfo -h -N -o '%t' 2>/dev/null | head -1 || true)
  [ "$state" = "idle" ] && break
  sleep 0.2
done
[ "$state" = "idle" ] || {
  echo "farm test: the Slurm node did not come up (state '$state')" >&2
  tail -20 "$slurm/slurmctld.log" "$slurm/slurmd.log" >&2
  exit 1
}

out=$work/slurm-frames
rm -rf "$out"
start=$(date +%s.%N)
FLYPATH=$flypath sbatch --wait --array=0-3 --cpus-per-task=1 --chdir="$work" \
  --output="$slurm/task-%A_%a.log" --export=ALL,FLYPATH="$flypath" \
  "$root/tools/renderfarm/slurm/flypath-array.sbatch" "$scene" "$path" "$out/frame_####.exr" -q
end=$(date +%s.%N)
compare_frames "$out"
printf 'farm test: Slurm job array of 4 tasks: %.1f s from submission to completion\n' \
  "$(echo "$end - $start" | bc)"
