#!/usr/bin/env bash
# A throw-away one-node Slurm cluster on localhost, to run a job array the way a cluster would
# (tests/cli/test_batch.py runs examples/batch/slurm_batch.sh with it; docs/batch.md):
#
#   bash scripts/slurm_local.sh WORKDIR N TIMEOUT_S JOBSCRIPT [ARGS...]
#
# writes WORKDIR/slurm.conf, starts slurmctld and slurmd (as children of this script, root
# only), submits `sbatch --array=1-N JOBSCRIPT ARGS...`, waits for the array (at most
# TIMEOUT_S seconds), checks that every task completed with exit code 0, and stops the daemons
# whatever happens. Exit status 0 when every task succeeded.
#
# Debian's slurm-wlm 22.05 on a machine without systemd or a usable cgroup freezer: no munge
# (AuthType=auth/none, CredType=cred/none) and no cgroups (proctrack/linuxproc: with the default
# proctrack/cgroup every step fails with "cgroup namespace 'freezer' not mounted" and the node
# drains, while the tasks still read COMPLETED 0:0, hence the output-file check below).
set -euo pipefail
[ $# -ge 4 ] || { sed -n '2,16p' "$0" >&2; exit 2; }
work=$1 n=$2 timeout=$3 job=$4
shift 4
for b in slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$b" >/dev/null || { echo "slurm_local: $b not found (slurm-wlm)" >&2; exit 2; }
done
[ "$(id -u)" -eq 0 ] || { echo "slurm_local: needs root" >&2; exit 2; }
mkdir -p "$work"
work=$(cd "$work" && pwd)
job=$(cd "$(dirname "$job")" && pwd)/$(basename "$job")
rm -rf "$work"/{state,spool,log,out,run}
mkdir -p "$work"/{state,spool,log,out,run}
port=${SLURM_LOCAL_PORT:-16817}
host=$(hostname -s)
node=$(slurmd -C | head -n1)
export SLURM_CONF=$work/slurm.conf
cat > "$SLURM_CONF" <<CONF
ClusterName=local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
AuthType=auth/none
CredType=cred/none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
MailProg=/bin/true
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF

ctld= slurmd_pid= jobid=
# This cluster's processes, found by their working folder (slurmstepd inherits slurmd's).
ours() {
  local d
  for d in /proc/[0-9]*; do
    [ "$(readlink "$d/cwd" 2>/dev/null)" = "$work/run" ] && echo "${d#/proc/}"
  done
  return 0
}
stop() {
  local rc=$?
  trap - EXIT INT TERM
  set +e
  [ -n "$jobid" ] && scancel "$jobid" 2>/dev/null
  scontrol shutdown >/dev/null 2>&1 || kill $ctld $slurmd_pid 2>/dev/null
  for _ in $(seq 150); do
    kill -0 $ctld $slurmd_pid 2>/dev/null || break
    sleep 0.1
  done
  kill -KILL $ctld $slurmd_pid 2>/dev/null
  wait 2>/dev/null
  local left
  left=$(ours)
  [ -n "$left" ] && kill -KILL $left 2>/dev/null  # slurmstepd ignores SIGTERM
  exit $rc
}
trap stop EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
fail() {
  echo "slurm_local: $*" >&2
  tail -n 20 "$work"/log/*.log >&2 2>/dev/null
  exit 1
}

(cd "$work/run" && exec slurmctld -D -f "$SLURM_CONF") > "$work/log/slurmctld.out" 2>&1 &
ctld=$!
for _ in $(seq 100); do scontrol ping >/dev/null 2>&1 && break; sleep 0.1; done
scontrol ping >/dev/null 2>&1 || fail "slurmctld does not answer"
(cd "$work/run" && exec slurmd -D -f "$SLURM_CONF") > "$work/log/slurmd.out" 2>&1 &
slurmd_pid=$!
state=
for _ in $(seq 300); do
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.1
done
[ "$state" = idle ] || fail "the node is not idle after 30 s ($state)"
jobid=$(cd "$work/out" && sbatch --parsable --array=1-"$n" --output="$work/out/task_%a.out" \
  "$job" "$@")
jobid=${jobid%%;*}
deadline=$((SECONDS + timeout))
while [ -n "$(squeue -h -j "$jobid" -o %i 2>/dev/null)" ]; do
  [ $SECONDS -lt $deadline ] || fail "the array did not finish in $timeout s"
  case $(sinfo -h -n "$host" -o %T 2>/dev/null) in
    drain* | down* | fail*) fail "the node went down while the array ran" ;;
  esac
  sleep 0.5
done
ok=$(scontrol -o show job "$jobid" | grep -c 'JobState=COMPLETED .*ExitCode=0:0' || true)
[ "$ok" -eq "$n" ] || { cat "$work"/out/task_*.out >&2 2>/dev/null; fail "$ok of $n tasks succeeded"; }
for i in $(seq "$n"); do
  [ -e "$work/out/task_$i.out" ] || fail "task $i left no output"
done
echo "slurm_local: $n tasks of job $jobid completed"
