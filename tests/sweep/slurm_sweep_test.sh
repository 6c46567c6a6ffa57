#!/usr/bin/env bash
# A real single-node Slurm cluster runs the test sweep (tests/sweep/small_push_sweep.fall, 12 runs
# of 0.3 s) as a 4-task array job, `--shard $SLURM_ARRAY_TASK_ID/4`; the shards are merged and
# sweep.csv must equal that of one unsharded `ukemi sweep --jobs 2`.
#
#   slurm_sweep_test.sh UKEMI_EXE WORK_DIR
#
# How the cluster is made (everything private to WORK_DIR, nothing in /etc is touched): a fresh
# munge key and a munged on its own socket; a slurm.conf (SLURM_CONF) naming this host as both
# controller and only node (NodeAddr 127.0.0.1, all its CPUs, no cgroups: proctrack/linuxproc,
# task/none, no accounting), with its own ports, state, spool, pid and log files; then
# `slurmctld -i` and `slurmd -N <host>`, both as root (SlurmUser=root). The daemons this script
# started are stopped (by their pid files) when it exits, whatever happens. If a daemon cannot
# start, or the node does not come up, the test FAILS and prints the daemons' logs: it never skips.
# Needs root and the Debian packages slurm-wlm, munge, parallel (scripts/setup.sh).
set -uo pipefail
UKEMI=${1:?usage: slurm_sweep_test.sh UKEMI_EXE WORK_DIR}
WORK=${2:?usage: slurm_sweep_test.sh UKEMI_EXE WORK_DIR}
HERE=$(cd "$(dirname "$0")" && pwd)
SCENE="$HERE/small_push_sweep.fall"
SHORT=(--set duration=0.3s --set push.1.start=0.05s)

fail() {
  echo "FAIL: $*" >&2
  for log in "$WORK"/munged.log "$WORK"/slurmctld.log "$WORK"/slurmd.log; do
    [ -f "$log" ] && { echo "----- $log" >&2; tail -n 40 "$log" >&2; }
  done
  exit 1
}

[ "$(id -u)" -eq 0 ] || fail "must run as root (it starts munged, slurmctld and slurmd)"
for tool in munged slurmctld slurmd sbatch sinfo; do
  command -v "$tool" >/dev/null || fail "$tool not found: install slurm-wlm and munge (scripts/setup.sh)"
done

rm -rf "$WORK"
mkdir -p "$WORK"/state "$WORK"/spool "$WORK"/out
chmod 700 "$WORK"

stop_daemons() {
  for pidfile in "$WORK"/slurmd.pid "$WORK"/slurmctld.pid "$WORK"/munged.pid; do
    [ -s "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
}
trap stop_daemons EXIT

# munge: a private key and socket.
dd if=/dev/urandom of="$WORK/munge.key" bs=1024 count=1 status=none
chmod 400 "$WORK/munge.key"
munged --socket="$WORK/munge.sock" --key-file="$WORK/munge.key" --pid-file="$WORK/munged.pid" \
  --log-file="$WORK/munged.log" --seed-file="$WORK/munge.seed" --force ||
  fail "munged did not start"

# Ports of our own, derived from the pid so that two runs of the test do not collide.
PORT=$((20000 + ($$ % 20000) * 2))
HOST=$(hostname -s)
cat >"$WORK/slurm.conf" <<CONF
ClusterName=ukemitest
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
AuthType=auth/munge
AuthInfo=socket=$WORK/munge.sock
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/slurmctld.log
SlurmdLogFile=$WORK/slurmd.log
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$WORK/slurm.conf"
slurmctld -i || fail "slurmctld did not start"
slurmd -N "$HOST" || fail "slurmd did not start"
up=0
for _ in $(seq 60); do
  state=$(sinfo -h -n "$HOST" -o %t 2>/dev/null)
  case "$state" in idle*|mix*|alloc*) up=1; break ;; esac
  sleep 0.5
done
[ "$up" -eq 1 ] || fail "node $HOST did not come up (sinfo state: '${state:-none}')"
echo "slurm: node $HOST up (ports $PORT, $((PORT + 1)))"

# The reference: one unsharded sweep on 2 threads.
"$UKEMI" sweep "$SCENE" "${SHORT[@]}" --jobs 2 --quiet --out "$WORK/whole" >"$WORK/whole.log" 2>&1
code=$?
[ "$code" -le 1 ] || { cat "$WORK/whole.log" >&2; fail "unsharded sweep exited $code"; }

# The array job: one shard per task. A shard with failing runs exits 1, which is the sweep's
# result, not a job failure.
cat >"$WORK/sweep.sbatch" <<JOB
#!/bin/bash
#SBATCH --job-name=ukemi-sweep
#SBATCH --array=0-3
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=$WORK/out/task-%a.log
"$UKEMI" sweep "$SCENE" ${SHORT[*]} --quiet \\
  --shard \$SLURM_ARRAY_TASK_ID/4 --out "$WORK/shard\$SLURM_ARRAY_TASK_ID"
code=\$?
[ \$code -le 1 ] || exit \$code
JOB
timeout 240 sbatch --wait "$WORK/sweep.sbatch" || {
  cat "$WORK"/out/task-*.log >&2
  fail "the array job failed (sbatch --wait)"
}
for k in 0 1 2 3; do
  [ -f "$WORK/shard$k/shard-$k-of-4.json" ] || { cat "$WORK"/out/task-*.log >&2; fail "task $k wrote no shard status"; }
done

"$UKEMI" merge "$WORK"/shard0 "$WORK"/shard1 "$WORK"/shard2 "$WORK"/shard3 --out "$WORK/merged"
code=$?
[ "$code" -le 1 ] || fail "merge exited $code"
diff "$WORK/whole/sweep.csv" "$WORK/merged/sweep.csv" ||
  fail "sweep.csv of the Slurm array job differs from the unsharded one"
rows=$(($(wc -l <"$WORK/merged/sweep.csv") - 1))
[ "$rows" -eq 12 ] || fail "expected 12 runs in sweep.csv, got $rows"
echo "PASS: 4-task Slurm array job == unsharded sweep ($rows runs)"
