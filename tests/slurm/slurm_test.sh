#!/usr/bin/env bash
# `regolith submit --slurm` against a real Slurm: a one-node cluster on this machine from
# Debian's packages (slurmctld, slurmd, munge), with no cgroups (proctrack/linuxproc,
# task/none), its own ports and munge socket so it touches nothing else.
#  1. the smoke study submitted as job arrays gives tables bit-identical to a local run, and
#     `status` shows each run's Slurm task while queued;
#  2. one array task cancelled mid-run (scancel), then the study resubmitted: only the missing
#     run is submitted, and the tables are still bit-identical.
# The daemons it starts are stopped at the end by their process ids. Needs root; skipped (exit
# 77) with a message otherwise.
set -euo pipefail
regolith=$(readlink -f "$1")
manifest=$(readlink -f "$2")
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; for f in "$work"/slurmctld.log "$work"/slurmd.log; do echo "== $f"; tail -n 20 "$f" 2>/dev/null; done; exit 1; }

[ "$(id -u)" = 0 ] || skip "needs root to start slurmctld, slurmd and munged"
for c in slurmctld slurmd sbatch squeue scancel sinfo munged runuser; do
  command -v "$c" >/dev/null || skip "$c is missing (make deps installs slurmctld slurmd slurm-client munge)"
done
id munge >/dev/null 2>&1 || skip "no munge user (the munge package makes it)"

work=$(mktemp -d /tmp/regolith-slurm.XXXXXX)
chmod 755 "$work"
pids=()
munge_pid=""
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  [ -n "$munge_pid" ] && kill "$munge_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

echo "-- munged (socket $work/munge)"
mkdir -p "$work/munge"
chown munge:munge "$work/munge"
chmod 700 "$work/munge"
key=/etc/munge/munge.key
if [ ! -s "$key" ]; then
  mkdir -p /etc/munge
  dd if=/dev/urandom of="$key" bs=1024 count=1 status=none
fi
chown munge:munge "$key" && chmod 400 "$key"
mkdir -p /run/munge /var/lib/munge /var/log/munge
chown munge:munge /run/munge /var/lib/munge /var/log/munge
runuser -u munge -- munged --socket="$work/munge/socket" --pid-file="$work/munge/munged.pid" \
  --log-file="$work/munge/munged.log" --seed-file="$work/munge/seed" --force
for _ in $(seq 50); do [ -s "$work/munge/munged.pid" ] && break; sleep 0.1; done
munge_pid=$(cat "$work/munge/munged.pid")

echo "-- slurmctld and slurmd (one node, $(nproc) CPUs)"
port=$(( 20000 + RANDOM % 20000 ))
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<EOF
ClusterName=regolithtest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SchedulerParameters=kill_invalid_depend,sched_interval=1,bf_interval=1
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
KillWait=10
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
# slurmd 22.05 loads a cgroup plugin even with task/none; naming v1 skips the detection that
# fails where no cgroup file system is mounted (a chroot, a bare container). Nothing uses it.
printf 'CgroupPlugin=cgroup/v1\nCgroupAutomount=no\n' > "$work/cgroup.conf"
export SLURM_CONF=$work/slurm.conf
slurmctld -D -c > "$work/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N localhost > "$work/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  [ "$(sinfo -h -o %T 2>/dev/null)" = idle ] && break
  sleep 0.2
done
[ "$(sinfo -h -o %T 2>/dev/null)" = idle ] || fail "the node did not come up: $(sinfo 2>&1)"

drain() {  # waits until nothing of ours is queued (bounded)
  for _ in $(seq 600); do
    [ -z "$(squeue -h -o %i 2>/dev/null)" ] && return 0
    sleep 1
  done
  fail "jobs still queued after 10 min: $(squeue 2>&1)"
}
same_tables() {  # exact equality of every table (timings aside)
  for t in summary.csv vdw_fraction.csv fits.csv; do
    "$regolith" diff "$1/$t" "$2/$t" --rtol 0 --atol 0 > "$work/diff.txt" || { cat "$work/diff.txt"; fail "$t differs: $3"; }
  done
}

echo "-- local reference run"
"$regolith" run "$manifest" --out "$work/local" --jobs 2 --threads 1 > "$work/local.log" 2>&1 || { cat "$work/local.log"; fail "local run"; }

echo "-- submitted as job arrays"
"$regolith" submit "$manifest" --slurm --out "$work/s" --cpus-per-run 1 --max-parallel 2 | tee "$work/submit.txt"
grep -q "submitted runs: job array" "$work/submit.txt" || fail "no runs array submitted"
"$regolith" status "$work/s/smoke" > "$work/status.txt"
grep -q "\[slurm \(PENDING\|RUNNING\) [0-9]*_[0-9]*\]" "$work/status.txt" || { cat "$work/status.txt"; fail "status shows no Slurm state"; }
drain
# Done as the runner reads it (run.json's own status, not its list of attempts).
runs_done() { "$regolith" status "$1" | sed -n 's/.*run done: \([0-9]*\).*/\1/p'; }
[ "$(runs_done "$work/s/smoke")" = 6 ] || { "$regolith" status "$work/s/smoke"; fail "not every run is done"; }
same_tables "$work/local/smoke" "$work/s/smoke" "Slurm vs local"

echo "-- one task cancelled mid-run, then resubmitted"
"$regolith" submit "$manifest" --slurm --out "$work/k" --cpus-per-run 1 --max-parallel 2 > "$work/k1.txt"
victim=""
for _ in $(seq 600); do
  victim=$(squeue -h -t RUNNING -o "%i %j" | awk '/regolith-smoke-runs/ {print $1; exit}')
  [ -n "$victim" ] && break
  sleep 0.2
done
[ -n "$victim" ] || fail "no run task started"
sleep 2
scancel "$victim"
echo "cancelled task $victim"
drain
"$regolith" status "$work/k/smoke" > "$work/status-k.txt"
grep -q "\[slurm \(CANCELLED\|FAILED\) ${victim}\]" "$work/status-k.txt" || { cat "$work/status-k.txt"; fail "status does not show the cancelled task"; }
done_runs=$(runs_done "$work/k/smoke")
done_runs=${done_runs:-0}
[ "$done_runs" -lt 6 ] || fail "the cancelled task finished anyway (it ran too fast to interrupt)"
"$regolith" submit "$manifest" --slurm --out "$work/k" --cpus-per-run 1 --max-parallel 2 | tee "$work/k2.txt"
grep -q "6 runs, $((6 - done_runs)) to do" "$work/k2.txt" || fail "resubmission did not pick only the unfinished run(s)"
drain
same_tables "$work/local/smoke" "$work/k/smoke" "after scancel and resubmission"
echo "Slurm OK"
