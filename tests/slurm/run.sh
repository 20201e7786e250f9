#!/bin/sh
# A real Slurm cluster on this machine, for the documented cluster run of a part
# library (docs/reports.md, "A Slurm cluster"): starts munged, slurmctld and slurmd with
# a configuration written into a temporary folder (one node with this machine's cores,
# proctrack/linuxproc, task/none: no cgroups), submits app/slurm/certify.sbatch as a job
# array of 4 shards writing one shared folder and the merge as a job that depends on
# it (afterok), and checks that
#   - every task and the merge succeed, and the merged folder is byte for byte what
#     one unsharded `pushcert batch` writes (but for the shard records and lock files),
#     its results database row for row;
#   - pushcert-check accepts every certificate in it;
#   - one array task resubmitted after some of its outputs were deleted resumes its
#     shard (redoes only what is missing), and the merge run again gives the same folder.
# Every daemon it started is stopped at the end, whatever happens. Needs root (slurmd
# runs the jobs as their user, and this runs them as root) and the Debian packages
# slurm-wlm and munge (installed if missing). BUILD: the build folder (default build).
# About a minute on this 2-core machine.
set -eu
cd "$(dirname "$0")/../.."
repo=$(pwd)
BUILD=${BUILD:-build}
pushcert="$repo/$BUILD/pushcert"
checker="$repo/$BUILD/pushcert-check"
[ -x "$pushcert" ] && [ -x "$checker" ] || { echo "tests/slurm/run.sh: build pushcert first ($pushcert)" >&2; exit 1; }
sh app/install_packages.sh slurm-wlm munge

tmp=$(mktemp -d /tmp/pushcert-slurm.XXXXXX)
chmod 755 "$tmp"
mkdir -p "$tmp/munge-key" "$tmp/munge-run" "$tmp/state" "$tmp/spool" "$tmp/log" "$tmp/out"
chmod 700 "$tmp/munge-key"
chmod 755 "$tmp/munge-run"
SLURM_CONF="$tmp/slurm.conf"
export SLURM_CONF

daemons=""
stop() {
  status=$?
  if [ -f "$tmp/slurmctld.pid" ] || [ -f "$tmp/slurmd.pid" ]; then
    scancel --quiet --user="$(id -un)" 2>/dev/null || true
    scontrol shutdown 2>/dev/null || true
  fi
  # The daemons' pids, read when they came up (their pid files go when they stop).
  for pid in $daemons; do
    i=0
    while kill -0 "$pid" 2>/dev/null && [ $i -lt 50 ]; do
      [ $i -eq 10 ] && kill "$pid" 2>/dev/null
      sleep 0.2
      i=$((i + 1))
    done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ $status -ne 0 ]; then
    echo "tests/slurm/run.sh: FAILED; the daemons' logs:" >&2
    tail -n 20 "$tmp"/log/*.log >&2 2>/dev/null || true
  fi
  rm -rf "$tmp"
  exit $status
}
trap stop EXIT
trap 'exit 1' INT TERM

fail() {
  echo "tests/slurm/run.sh: FAILED: $*" >&2
  exit 1
}

# Two free TCP ports for slurmctld and slurmd.
ports=$(python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(" ".join(str(x.getsockname()[1]) for x in s))')
ctld_port=${ports% *}
slurmd_port=${ports#* }
host=$(hostname -s)
cores=$(nproc)

dd if=/dev/urandom of="$tmp/munge-key/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$tmp/munge-key/munge.key"
munged --force --socket="$tmp/munge-run/munge.sock" --key-file="$tmp/munge-key/munge.key" \
  --log-file="$tmp/log/munged.log" --pid-file="$tmp/munge-run/munged.pid" --seed-file="$tmp/munge-run/seed"
daemons="$(cat "$tmp/munge-run/munged.pid")"

cat > "$SLURM_CONF" <<EOF
ClusterName=pushcert-test
SlurmctldHost=$host
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge-run/munge.sock
CredType=cred/munge
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$cores State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -c
slurmd
daemons="$(cat "$tmp/slurmd.pid") $(cat "$tmp/slurmctld.pid") $daemons"
i=0
until [ "$(sinfo -h -o %t 2>/dev/null)" = "idle" ]; do
  i=$((i + 1))
  [ $i -gt 150 ] && fail "the node did not come up in 30 s (sinfo: $(sinfo -h 2>&1))"
  sleep 0.2
done
echo "slurm: slurmctld and slurmd up on $host ($cores cores), ports $ctld_port and $slurmd_port"

# Waits until the given jobs (ids separated by commas) have left the queue, at most
# 10 minutes.
wait_jobs() {
  i=0
  while [ -n "$(squeue -h -j "$1" 2>/dev/null)" ]; do
    i=$((i + 1))
    [ $i -gt 3000 ] && fail "jobs $1 still queued or running after 10 minutes: $(squeue -h -j "$1")"
    sleep 0.2
  done
}

# The job's state, from the controller (which keeps finished jobs for MinJobAge, 300 s).
job_states() {
  scontrol -o show job "$1" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort | uniq -c | tr -s ' ' | tr '\n' ';'
}

library=cases/library
out="$tmp/out"
submit_shards() {  # $1: the array's task ids
  sbatch --parsable --chdir="$repo" --array="$1" --cpus-per-task=1 \
    --export=ALL,LIBRARY="$library",OUT="$out",SHARDS=4,PUSHCERT="$pushcert" \
    --output="$tmp/log/shard-%a.out" app/slurm/certify.sbatch
}
submit_merge() {  # $1: the job it waits for
  sbatch --parsable --chdir="$repo" --dependency=afterok:"$1" --job-name=pushcert-merge \
    --output="$tmp/log/merge.out" --wrap "$pushcert merge $out -o $out"
}

start=$(date +%s.%N)
shards=$(submit_shards 0-3)
merge=$(submit_merge "$shards")
wait_jobs "$shards,$merge"
end=$(date +%s.%N)
states="$(job_states "$shards")$(job_states "$merge")"
[ "$states" = " 4 COMPLETED; 1 COMPLETED;" ] || fail "job states: $states (want 4 and 1 COMPLETED); merge log: $(cat "$tmp/log/merge.out")"
grep -q "^4 shards merged: 24 parts: 24 certified, 0 bad input" "$tmp/log/merge.out" ||
  fail "the merge said: $(cat "$tmp/log/merge.out")"
echo "slurm: 4 array tasks and the merge (afterok) in $(python3 -c "print(round($end - $start, 2))") s: $states"

"$pushcert" batch "$library" -o "$tmp/single" >/dev/null 2>"$tmp/log/single.err" ||
  fail "the single run: $(cat "$tmp/log/single.err")"
# The rows of a results database, each table in its key's order.
rows() {
  for query in "SELECT * FROM meta ORDER BY key" "SELECT * FROM parts ORDER BY part" \
    "SELECT * FROM contacts ORDER BY part, contact_index" "SELECT * FROM contact_sets ORDER BY part, set_index" \
    "SELECT * FROM set_members ORDER BY part, set_index, contact_index"; do
    "$pushcert" query "$1" "$query" --csv
  done
}
same_as_single() {
  diff -r --exclude='shard-*-of-*.json' --exclude='*.sqlite' --exclude='.pushcert*.lock' "$tmp/single" "$out" \
    >"$tmp/log/diff" || fail "$1: the merged folder differs from a single run's: $(head -n 20 "$tmp/log/diff")"
  rows "$tmp/single" > "$tmp/log/rows-single"
  rows "$out" > "$tmp/log/rows-merged"
  cmp -s "$tmp/log/rows-single" "$tmp/log/rows-merged" ||
    fail "$1: the merged library.sqlite differs from a single run's: $(diff "$tmp/log/rows-single" "$tmp/log/rows-merged" | head)"
}
same_as_single "the cluster run"
echo "slurm: the merged folder equals a single run's byte for byte ($(find "$out" -type f -not -name '.*' | wc -l) files), library.sqlite row for row ($(wc -l < "$tmp/log/rows-merged") rows)"

# Every certificate, re-checked by pushcert-check in one process.
: > "$tmp/list"
for dir in "$out"/*/; do
  part=$(basename "$dir")
  for cert in "$dir"*.cert.json; do
    printf '%s\t%s\n' "$cert" "$repo/$library/$part.json" >> "$tmp/list"
  done
done
certificates=$(wc -l < "$tmp/list")
"$checker" --batch "$tmp/list" > "$tmp/log/check" || fail "pushcert-check rejected: $(grep -v '^0 ' "$tmp/log/check" | head)"
[ "$(grep -c '^0 ' "$tmp/log/check")" -eq "$certificates" ] || fail "not every certificate accepted"
echo "slurm: pushcert-check accepts all $certificates certificates"

# Shard 2 holds the library's files of index 2, 6, 10, ...: two of its parts lose their
# summary.json (as if the task had been killed), and its record goes. Resubmitted alone,
# the task redoes those two and keeps the other four.
parts=$(ls "$library" | sort | awk 'NR % 4 == 3' | sed 's/\.json$//')
set -- $parts
rm "$out/$1/summary.json" "$out/$3/summary.json" "$out/shard-2-of-4.json"
again=$(submit_shards 2)
merge=$(submit_merge "$again")
wait_jobs "$again,$merge"
grep -q "^shard 2/4: 6 of 24 parts: 6 certified (4 already done)" "$tmp/log/shard-2.out" ||
  fail "the resubmitted task said: $(cat "$tmp/log/shard-2.out")"
grep -q "^4 shards merged: 24 parts: 24 certified, 0 bad input" "$tmp/log/merge.out" ||
  fail "the second merge said: $(cat "$tmp/log/merge.out")"
same_as_single "after the resubmitted task"
echo "slurm: task 2 resubmitted alone resumed its shard (4 of 6 parts already done); merged again, equal"
echo "slurm: passed"
