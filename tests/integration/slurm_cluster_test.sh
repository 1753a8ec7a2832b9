#!/usr/bin/env bash
# taut bench --slurm on a real one-node Slurm cluster started here: munged,
# slurmctld and slurmd (Debian's slurm-wlm and munge) with a slurm.conf on
# 127.0.0.1 and ports picked now, everything in a temporary folder.
#
#  1. A 24-run sweep as a 4-task job array plus its merge job
#     (`taut bench --slurm --submit`): the merged CSV equals, row for row
#     (times and memory aside), the same sweep run here with --jobs 2.
#  2. A fresh submission of a slower sweep; one array task is cancelled after
#     it wrote a row; the same command given again submits that task only,
#     which keeps every finished row (byte for byte), redoes none and
#     completes the sweep.
#
# Usage: slurm_cluster_test.sh TAUT SOURCE_DIR MOCK_PLUGIN_DIR
# Exits 77 (ctest: skipped) with the reason where Slurm cannot start.
set -euo pipefail

taut=$1
src=$2
mocks=$3
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*" >&2; exit 1; }

for tool in munged slurmctld slurmd sbatch squeue scancel sinfo python3; do
  command -v "$tool" > /dev/null || skip "$tool is not installed (apt-get install slurm-wlm munge)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd needs root here"

test_start=$(date +%s.%N)
work=$(mktemp -d "${TMPDIR:-/tmp}/taut-slurm.XXXXXX")
chmod 700 "$work"
daemons=()
cleanup() {
  local rc=$?
  # Jobs still running (a failed check) end first, so no job step outlives the daemons.
  if [ "${SLURM_CONF:-}" = "$work/slurm.conf" ] && [ -n "$(squeue -h -o %i 2> /dev/null)" ]; then
    scancel --user="$(id -un)" 2> /dev/null || true
    for _ in $(seq 50); do [ -z "$(squeue -h -o %i 2> /dev/null)" ] && break; sleep 0.2; done
  fi
  for pid in "${daemons[@]}"; do kill "$pid" 2> /dev/null || true; done
  for pid in "${daemons[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
  done
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ]; then
    for log in "$work"/*.log "$work"/*/*.shards/*.log; do
      [ -f "$log" ] && { echo "---- $log"; tail -n 30 "$log"; }
    done
  fi
  rm -rf "$work"
}
trap cleanup EXIT

# The time since `since` in seconds, to 0.1 s.
elapsed() { python3 -c "import sys,time; print(f'{time.time() - float(sys.argv[1]):.1f}')" "$1"; }
now() { date +%s.%N; }

# ---- munge: its own key, socket, pid, log and seed files ----
dd if=/dev/urandom of="$work/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge.key"
munged -F --force --socket="$work/munge.socket" --key-file="$work/munge.key" --pid-file="$work/munged.pid" \
  --log-file="$work/munged.log" --seed-file="$work/munged.seed" > "$work/munged.out" 2>&1 &
daemons+=($!)
for _ in $(seq 50); do [ -S "$work/munge.socket" ] && break; sleep 0.1; done
[ -S "$work/munge.socket" ] || skip "munged did not start: $(tail -n 3 "$work/munged.out" "$work/munged.log" 2> /dev/null)"

# ---- slurm.conf: two free ports, the real CPUs and memory ----
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
hw=$(slurmd -C | head -n 1 | tr ' ' '\n' | grep -E '^(CPUs|Boards|SocketsPerBoard|CoresPerSocket|ThreadsPerCore|RealMemory)=' | tr '\n' ' ')
mkdir -p "$work/state" "$work/spool"
export SLURM_CONF="$work/slurm.conf"
cat > "$SLURM_CONF" << EOF
ClusterName=taut
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge.socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=1,bf_interval=1
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
KillWait=5
MinJobAge=300
NodeName=tautnode NodeAddr=127.0.0.1 NodeHostname=$(hostname) $hw State=UNKNOWN
PartitionName=taut Nodes=tautnode Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -f "$SLURM_CONF" > "$work/slurmctld.out" 2>&1 &
daemons+=($!)
slurmd -D -f "$SLURM_CONF" -N tautnode > "$work/slurmd.out" 2>&1 &
daemons+=($!)
state=""
for _ in $(seq 150); do
  state=$(sinfo -h -N -o %t 2> /dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || skip "Slurm did not start (node state '$state'): $(tail -n 3 "$work/slurmctld.log" "$work/slurmd.log" 2> /dev/null)"
echo "one-node Slurm up in $(elapsed "$test_start") s (ports $ctld_port, $slurmd_port; $hw)"

# Waits until squeue says every one of the jobs (and array task) ended, at most $2 s.
wait_jobs() {
  local jobs=$1 limit=$2 start states
  start=$(date +%s)
  while :; do
    if states=$(squeue -h --states=all --jobs="$jobs" -o %T 2> /dev/null) && [ -n "$states" ] &&
      ! grep -qvE '^(COMPLETED|CANCELLED|FAILED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|PREEMPTED|BOOT_FAIL|DEADLINE)$' \
        <<< "$states"; then
      return 0
    fi
    [ $(($(date +%s) - start)) -lt "$limit" ] || fail "jobs $jobs not ended after $limit s: $(squeue --states=all)"
    sleep 0.2
  done
}
# Data rows of a results CSV (its lines but the header).
rows() { if [ -f "$1" ]; then echo $(($(wc -l < "$1") - 1)); else echo 0; fi; }

# ---- 1. 24 runs: 4 array tasks + merge against --jobs 2 here ----
cd "$work"
cat > sweep.toml << 'EOF'
[sweep]
configs = ["raw", "default"]
agents = [4, 8, 12, 16]
seeds = [0, 1, 2]
time_limit = 30.0

[[instances]]
map = "random-32-32-20.map"
scens = ["random-32-32-20-random-1.scen"]
EOF
start=$(now)
"$taut" bench sweep.toml --data "$src/maps" --jobs 2 --out local.csv 2> local.log || fail "local sweep: $(tail -n 3 local.log)"
local_s=$(elapsed "$start")

start=$(now)
read -r array_id merge_id < <("$taut" bench sweep.toml --data "$src/maps" --slurm --array 4 --submit --mem 300M \
  --out cluster.csv 2> submit.log) || fail "submission: $(cat submit.log)"
[ -n "${merge_id:-}" ] || fail "no job ids printed: $(cat submit.log)"
grep -q -- '--array=0-3' cluster.csv.shards/array.sbatch || fail "the script's array is not 0-3"
wait_jobs "$array_id,$merge_id" 150
cluster_s=$(elapsed "$start")
[ "$(ls cluster.csv.shards/shard-*-of-4.csv | wc -l)" -eq 4 ] || fail "not 4 shard CSVs: $(ls cluster.csv.shards)"
python3 - local.csv cluster.csv << 'EOF' || fail "the cluster's CSV differs from the local one"
import csv, sys
timing = {"solve_ms", "stage_ms", "total_ms", "wall_ms", "peak_rss_mb"}
def table(path):
    with open(path, newline="") as f:
        rows = [{k: v for k, v in r.items() if k not in timing} for r in csv.DictReader(f)]
    return {(r["map"], r["scenario"], r["agents"], r["config"], r["seed"]): r for r in rows}, len(rows)
local, n_local = table(sys.argv[1])
cluster, n_cluster = table(sys.argv[2])
assert n_local == 24 and len(local) == 24, f"local: {n_local} rows"
assert n_cluster == 24 and len(cluster) == 24, f"cluster: {n_cluster} rows, {len(cluster)} runs"
for key, row in local.items():
    assert cluster.get(key) == row, f"{key}: {row} here, {cluster.get(key)} on the cluster"
assert sum(r["status"] == "solved" for r in local.values()) > 0, "no run solved"
print("24 rows equal, row for row")
EOF
echo "24-run sweep: ${cluster_s} s on the one-node cluster (4 tasks + merge, submit to merged), ${local_s} s here with --jobs 2"

# ---- 2. cancel one task after its first row; the same command resumes ----
cat > hang.toml << EOF
[pipeline]
stages = ["generator"]
plugin_path = ["$mocks"]
[generator]
type = "mock_throwing"
fail_in = "hang"
EOF
cat > slow.toml << 'EOF'
[sweep]
configs = ["hang.toml"]
agents = [2, 3, 4, 5, 6, 7, 8, 9]

[[instances]]
map = "random-32-32-20.map"
scens = ["random-32-32-20-random-1.scen"]
EOF
# Each run hangs until taut kills it at 1 s (a `timeout` row): 4 runs per task.
resume_cmd=("$taut" bench slow.toml --data "$src/maps" --kill-after 1 --slurm --array 2 --submit --out slow.csv)
read -r array_id merge_id < <("${resume_cmd[@]}" 2> submit2.log) || fail "submission: $(cat submit2.log)"
shard0=slow.csv.shards/shard-0-of-2.csv
shard1=slow.csv.shards/shard-1-of-2.csv
for _ in $(seq 300); do [ "$(rows "$shard0")" -ge 1 ] && break; sleep 0.1; done
[ "$(rows "$shard0")" -ge 1 ] || fail "task 0 wrote no row in 30 s"
scancel "${array_id}_0"
wait_jobs "$array_id,$merge_id" 60
before=$(rows "$shard0")
[ "$before" -ge 1 ] && [ "$before" -lt 4 ] || fail "task 0 was to be cancelled mid-run: $before of 4 rows"
[ "$(rows "$shard1")" -eq 4 ] || fail "task 1 wrote $(rows "$shard1") of 4 rows"
[ "$(rows slow.csv)" -lt 8 ] || fail "the merge after a cancelled task has every row"
grep -q "runs merged; give the same taut bench --slurm command again" slow.csv.shards/merge.log ||
  fail "the merge job did not say runs are missing"
cp "$shard0" shard0.before
cp "$shard1" shard1.before
read -r array_id merge_id < <("${resume_cmd[@]}" 2> submit3.log) || fail "resubmission: $(cat submit3.log)"
grep -q "task(s) 0 to run" submit3.log || fail "the resubmission was to run task 0 only: $(cat submit3.log)"
wait_jobs "$array_id,$merge_id" 60
# Every finished row kept as it was, none redone, the sweep complete.
[ "$(head -c "$(stat -c %s shard0.before)" "$shard0" | cmp - shard0.before && echo same)" = same ] ||
  fail "task 0's finished rows changed"
cmp -s "$shard1" shard1.before || fail "task 1, complete, was run again"
[ "$(rows "$shard0")" -eq 4 ] || fail "task 0 has $(rows "$shard0") rows, not 4 (a row redone or missing)"
[ "$(cut -d, -f1-5 "$shard0" | sort | uniq -d | wc -l)" -eq 0 ] || fail "a run twice in task 0's CSV"
grep -q "$before of 4 runs already in" slow.csv.shards/task-0.log || fail "task 0 did not skip its $before finished rows"
[ "$(rows slow.csv)" -eq 8 ] || fail "the merged CSV has $(rows slow.csv) of 8 rows"
echo "cancelled task resumed: $before finished row(s) kept, $((4 - before)) run, merged 8 of 8"
echo "test took $(elapsed "$test_start") s"
