#!/usr/bin/env bash
# The Slurm workflow for real: starts a one-node Slurm cluster on this
# machine (munged, slurmctld and slurmd from Debian's munge and slurm-wlm
# packages, configuration and munge key generated in a temporary folder,
# daemons on loopback ports), submits the shipped assets/slurm/sweep.sbatch
# as a 4-task job array over a small sweep, waits for it, merges the shards
# and checks that the merged runs.csv and summaries equal a single-process
# run of the same sweep. Everything it started is stopped and removed on
# exit, failures included. Exits 77 (skipped) only where it cannot run: not
# root, or the packages are not installed; under SAFETRACK_REQUIRE_ALL (CI)
# that is a failure. Needs SAFETRACK and SOURCE_DIR.
set -u
# A skip, or under SAFETRACK_REQUIRE_ALL (CI) a failure, as cli_lib.sh's
# skip_or_fail (not sourced: this test keeps its own folder and cleanup).
skip() {
  if [ -n "${SAFETRACK_REQUIRE_ALL:-}" ] && [ "$SAFETRACK_REQUIRE_ALL" != 0 ]; then
    echo "FAIL: slurm_sweep_test: $* (a failure: SAFETRACK_REQUIRE_ALL is set)"
    exit 1
  fi
  echo "SKIPPED: $*"
  exit 77
}
[ "$(id -u)" -eq 0 ] || skip "needs root to run the Slurm and munge daemons"
for program in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$program" >/dev/null 2>&1 || PATH=$PATH:/usr/sbin
  command -v "$program" >/dev/null 2>&1 ||
    skip "$program not found: install Debian's slurm-wlm and munge packages (./dev.sh does)"
done

work=$(mktemp -d)
chmod 700 "$work"
pids=()
cleanup() {
  local pid
  [ -n "${SLURM_CONF:-}" ] && scancel --quiet --full "--name=safetrack-sweep" >/dev/null 2>&1
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 1' INT TERM
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
die() {
  echo "FAIL: $*"
  for log in "$work"/log/*.log; do
    [ -f "$log" ] && { echo "--- $log"; tail -n 20 "$log"; }
  done
  exit 1
}

# A free loopback port pair (slurmctld, slurmd).
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
for _ in $(seq 1 50); do
  port=$((20000 + RANDOM % 20000))
  port_free "$port" && port_free $((port + 1)) && break
done

mkdir -p "$work/munge" "$work/log" "$work/state" "$work/spool" "$work/jobs"
chmod 700 "$work/munge"
head -c 1024 /dev/urandom >"$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
munged --foreground --force --key-file="$work/munge/munge.key" \
  --socket="$work/munge/munge.socket" --pid-file="$work/munge/munged.pid" \
  --seed-file="$work/munge/munged.seed" --log-file="$work/log/munged.log" \
  >/dev/null 2>&1 &
pids+=($!)
for _ in $(seq 1 50); do [ -S "$work/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$work/munge/munge.socket" ] || die "munged did not start"

host=$(hostname -s)
cpus=$(nproc)
cat >"$work/slurm.conf" <<CONF
ClusterName=safetrack-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
ReturnToService=2
MinJobAge=600
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=localhost NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf

slurmctld -D -i -f "$SLURM_CONF" >"$work/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" >"$work/log/slurmd.out" 2>&1 &
pids+=($!)
state=
for _ in $(seq 1 150); do
  state=$(sinfo -h -n localhost -o %T 2>/dev/null)
  [ "$state" = "idle" ] && break
  sleep 0.2
done
[ "$state" = "idle" ] || die "the Slurm node did not become idle (state '$state')"

# Three cases x 8 seeds of short runs, P and CEC; the CEC time budget is
# lifted so the results do not depend on the machine's load.
cat >"$work/small.toml" <<'TOML'
name = "slurm-small"
set = ["time.duration=20"]
seeds = 8
metrics = ["position_error_mean", "starter_error_wrapped", "collisions"]

[[case]]
name = "p"
set = ["controller.kind=p"]

[[case]]
name = "cec T=3"
set = ["controller.kind=cec", "cec.horizon=3"]

[[case]]
name = "cec T=6"
set = ["controller.kind=cec", "cec.horizon=6"]
TOML

job=$(cd "$work/jobs" && SAFETRACK=$SAFETRACK sbatch --parsable --array=0-3 \
  --cpus-per-task=1 --output="$work/jobs/task-%a.out" \
  "$SOURCE_DIR/assets/slurm/sweep.sbatch" "$work/small.toml" "$work/shards" \
  --no-timing) || die "sbatch failed"
job=${job%%;*}
for _ in $(seq 1 300); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -j "$job" 2>/dev/null)" ] || die "the array job $job did not finish in 60 s"
for task in 0 1 2 3; do
  line=$(scontrol -o show job "${job}_$task" 2>/dev/null)
  case "$line" in
    *JobState=COMPLETED*) ;;
    *) fail "array task $task did not complete: $(grep -o 'JobState=[A-Z_]*' <<<"$line") $(cat "$work/jobs/task-$task.out" 2>/dev/null)" ;;
  esac
  [ -f "$work/shards/shard-$task/records.log" ] || fail "task $task wrote no shard folder"
  grep -q "shard $task/4" "$work/jobs/task-$task.out" 2>/dev/null || fail "task $task did not run shard $task/4"
done

"$SAFETRACK" merge "$work"/shards/shard-* --out "$work/merged" -q || fail "merge failed"
"$SAFETRACK" sweep "$work/small.toml" --no-timing --out "$work/single" -q || fail "single-process sweep failed"
for file in runs.csv summary.csv summary.json summary.md; do
  cmp -s "$work/merged/$file" "$work/single/$file" || fail "merged $file differs from a single-process run"
done
[ "$(wc -l <"$work/merged/runs.csv")" -eq 25 ] || fail "merged runs.csv should have 24 rows"

if [ "$failures" -gt 0 ]; then
  die "$failures Slurm check(s) failed"
fi
echo "all Slurm checks passed (job $job, 4 array tasks)"
