#!/usr/bin/env bash
# make test-slurm: `lx map` and `lx batch` sharded over a real single-node
# Slurm cluster. Installs Debian's slurm-wlm and munge when missing, starts
# munged, slurmctld and slurmd as root with a configuration of their own in
# a temporary folder (own ports, own munge socket and key, no cgroups, no
# systemd: a container works), then:
#   1. a trivial job array and a job that depends on it (afterok);
#   2. deploy/slurm/submit.sh: the sample exterior as a map of
#      LX_SLURM_SHARDS shards (an array job) and the merge after it; every
#      task and the merge must end COMPLETED with exit 0:0, and the tiles and
#      map.json must equal a single-process `lx map` byte for byte;
#   3. submit.sh --batch: every sample cell, against a single-process
#      `lx batch` (PNGs, contact.png, batch.json less its times);
#   4. a shard killed halfway through a tile, requeued (scontrol requeue),
#      the merge by hand after it, and the tiles equal again.
# Stops every daemon it started, always.
#   scripts/test-slurm.sh [LX]        the lx binary (or LX=...; default: the release build)
#   LX_SLURM_SHARDS=N                 shards (default 4)
#   LX_SLURM_PX=P                     --px-per-cell (default 128)
#   LX_SLURM_CPUS=N                   cpus per shard (default 1)
#   LX_SLURM_TIMEOUT=S                seconds to wait for each set of jobs (default 1200)
#   LX_SLURM_BATCH=0                  leave out the lx batch stage (submit.sh --batch)
#   LX_SLURM_REQUEUE=0                leave out the stage that kills a shard and requeues it
#   LX_SLURM_SMOKE_ONLY=1             only the Slurm set-up and the trivial jobs (no lx)
#   LX_SLURM_KEEP=DIR                 work in DIR and keep it (default: a temporary folder,
#                                     removed on success, kept on failure)
set -euo pipefail
cd "$(dirname "$0")/.."

LX=${1:-${LX:-build/release/apps/lx/lx}}
SHARDS=${LX_SLURM_SHARDS:-4}
PX=${LX_SLURM_PX:-128}
CPUS=${LX_SLURM_CPUS:-1}
TIMEOUT=${LX_SLURM_TIMEOUT:-1200}
SMOKE_ONLY=${LX_SLURM_SMOKE_ONLY:-0}

now() { date +%s.%N; }
took() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
say() { echo "test-slurm: $*"; }
t_all=$(now)

if [ "$(id -u)" -ne 0 ]; then
  echo "test-slurm: must run as root (it starts munged, slurmctld and slurmd)" >&2
  exit 1
fi

t=$(now)
bash scripts/install-deps.sh slurm-wlm munge
t_install=$(took "$t")
say "install check: $t_install s"
for c in munged slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
  command -v "$c" >/dev/null || { echo "test-slurm: $c not found after installing slurm-wlm and munge" >&2; exit 1; }
done

if [ "$SMOKE_ONLY" != 1 ]; then
  if [ ! -x "$LX" ]; then
    echo "test-slurm: $LX not found or not executable (run make build, or set LX)" >&2
    exit 1
  fi
  LX=$(realpath "$LX")
  # (An lx without the command prints its general help, with exit 0.)
  map_help=$("$LX" map --help 2>&1 || true)
  if ! grep -q -e '--shard' <<<"$map_help"; then
    echo "test-slurm: $LX has no 'lx map' with --shard ($LX map --help does not show it)" >&2
    exit 1
  fi
  if [ "${LX_SLURM_BATCH:-1}" = 1 ]; then
    batch_help=$("$LX" batch --help 2>&1 || true)
    if ! grep -q -e '--shard' <<<"$batch_help"; then
      echo "test-slurm: $LX has no 'lx batch' with --shard (or set LX_SLURM_BATCH=0)" >&2
      exit 1
    fi
  fi
fi

# The work folder. munged wants every folder above its socket searchable by
# all (mode 711 here: mktemp makes 700) and none writable by others unless
# sticky (/tmp is 1777).
if [ -n "${LX_SLURM_KEEP:-}" ]; then
  dir=$(realpath -m "$LX_SLURM_KEEP")
  mkdir -p "$dir"
  keep=1
else
  dir=$(mktemp -d "${TMPDIR:-/tmp}/lx-test-slurm.XXXXXX")
  keep=0
fi
chmod 711 "$dir"
mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/run" "$dir/log"
chmod 755 "$dir/munge"
conf=$dir/slurm.conf
export SLURM_CONF=$conf
# Every daemon (and so every slurmstepd and job) carries this in its
# environment, and nothing else does: what carries it at the end is ours
# and still running.
tag="LX_TEST_SLURM=$$.$RANDOM"

munged_pid='' ctld_pid='' slurmd_pid='' ok=0

# What an earlier run left running when it was killed before its EXIT trap
# could stop it (SIGKILL): its tag names that run's pid, which is gone.
for p in /proc/[0-9]*; do
  old=$(tr '\0' '\n' 2>/dev/null <"$p/environ" | grep '^LX_TEST_SLURM=') || continue
  owner=${old#LX_TEST_SLURM=}
  owner=${owner%%.*}
  kill -0 "$owner" 2>/dev/null && continue
  echo "test-slurm: left running by an earlier run (pid $owner, gone), killed: ${p#/proc/}" \
    "$(tr '\0' ' ' 2>/dev/null <"$p/cmdline")" >&2
  kill -KILL "${p#/proc/}" 2>/dev/null || true
done

print_logs() {
  local f
  for f in slurmctld slurmd; do
    # -D also copies the log file to the standard output: one of the two.
    if [ -s "$dir/log/$f.log" ]; then
      echo "----- $dir/log/$f.log (last 150 lines)"
      tail -n 150 "$dir/log/$f.log"
    elif [ -s "$dir/log/$f.out" ]; then
      echo "----- $dir/log/$f.out (last 150 lines)"
      tail -n 150 "$dir/log/$f.out"
    fi
  done
  for f in "$dir/munge/munged.log" "$dir/log/jobcomp.txt"; do
    [ -s "$f" ] || continue
    echo "----- $f (last 150 lines)"
    tail -n 150 "$f"
  done
  for f in "$dir"/smoke/*.out "$dir"/slurm/logs/*.out "$dir"/batch/logs/*.out "$dir"/requeue/logs/*.out; do
    [ -s "$f" ] || continue
    echo "----- $f (last 40 lines)"
    tail -n 40 "$f"
  done
  echo "-----"
}

fail() {
  echo "test-slurm: FAILED: $*" >&2
  print_logs >&2
  exit 1
}

# stop PID NAME: SIGTERM, up to 20 s, then SIGKILL.
stop() {
  local pid=$1 name=$2 i
  [ -n "$pid" ] || return 0
  kill -0 "$pid" 2>/dev/null || return 0
  kill -TERM "$pid" 2>/dev/null || true
  for i in $(seq 100); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.2
  done
  if kill -0 "$pid" 2>/dev/null; then
    echo "test-slurm: $name (pid $pid) did not stop on SIGTERM; SIGKILL" >&2
    kill -KILL "$pid" 2>/dev/null || true
  fi
  # Reap it when it is our child (slurmctld and slurmd run in the foreground).
  wait "$pid" 2>/dev/null || true
}

# The processes that carry $tag: the daemons, slurmstepd, the jobs.
tagged() {
  local p pid
  for p in /proc/[0-9]*; do
    pid=${p#/proc/}
    [ "$pid" != $$ ] || continue
    tr '\0' '\n' 2>/dev/null <"$p/environ" | grep -qxF "$tag" && echo "$pid"
  done
  return 0
}

cleanup() {
  local rc=$? i left
  set +e
  trap - EXIT INT TERM HUP
  if [ -n "$ctld_pid" ] && kill -0 "$ctld_pid" 2>/dev/null; then
    # Cancel what is left so that slurmd ends the job steps, then wait for
    # them to go.
    scancel --quiet --user=root 2>/dev/null
    for i in $(seq 60); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  stop "$slurmd_pid" slurmd
  stop "$ctld_pid" slurmctld
  if [ -n "$munged_pid" ]; then
    stop "$munged_pid" munged
  fi
  for i in $(seq 50); do
    left=$(tagged)
    [ -z "$left" ] && break
    sleep 0.2
  done
  if [ -n "$left" ]; then
    for i in $left; do
      echo "test-slurm: still running, killed: $i $(tr '\0' ' ' <"/proc/$i/cmdline" 2>/dev/null)" >&2
      kill -KILL "$i" 2>/dev/null
    done
  fi
  if [ "$ok" = 1 ] && [ "$keep" = 0 ]; then
    rm -rf "$dir"
  else
    echo "test-slurm: kept $dir" >&2
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
trap 'exit 129' HUP

# Two free TCP ports: ss when there is one, else a connect through bash's
# /dev/tcp (refused: nobody listens there).
port_free() {
  if command -v ss >/dev/null; then
    [ -z "$(ss -Htan "( sport = :$1 )" 2>/dev/null)" ]
  else
    ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null
  fi
}
pick_port() {
  local p i
  for i in $(seq 100); do
    p=$((20000 + RANDOM % 40000))
    [ "$p" != "${1:-}" ] && port_free "$p" && { echo "$p"; return 0; }
  done
  return 1
}
ctld_port=$(pick_port) || fail "no free TCP port"
slurmd_port=$(pick_port "$ctld_port") || fail "no free TCP port"

t=$(now)
# munge: a key of our own, our own socket, pid, seed and log files; the
# system's munged (if any) is left alone.
dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$dir/munge/munge.key"
munge_socket=$dir/munge/munge.socket
env "$tag" munged --socket="$munge_socket" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/munge/munged.pid" --seed-file="$dir/munge/munged.seed" \
  --log-file="$dir/munge/munged.log" || fail "munged did not start"
munged_pid=$(cat "$dir/munge/munged.pid")
munge -n -S "$munge_socket" | unmunge -S "$munge_socket" >/dev/null || fail "munge cannot encode and decode a credential"

host=$(hostname -s)
# The node as slurmd sees it (CPUs, sockets, cores, threads, memory), under
# our name and on the loopback address.
node=$(slurmd -C | head -n 1)
case $node in
  NodeName=*) ;;
  *) fail "slurmd -C printed no node line: $node" ;;
esac
node="NodeName=$host ${node#NodeName=* } NodeAddr=127.0.0.1 State=UNKNOWN"

cat >"$conf" <<EOF
# Written by scripts/test-slurm.sh: one node, everything under $dir.
ClusterName=lxtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# No cgroups, no systemd: processes tracked through /proc, no task binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/log/jobcomp.txt
MpiDefault=none
SwitchType=switch/none
# CPUs, not cores, as the unit: on a VM whose 2 vCPUs are one core's 2
# threads, CR_Core would run one 1-cpu task at a time.
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
# Finished jobs stay visible to scontrol show job (no slurmdbd, no sacct).
MinJobAge=3600
MailProg=/bin/true
$node
PartitionName=lxtest Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

# slurmctld and slurmd in the foreground (-D), in the background of this
# shell: their pids are ours to stop. slurmd niced: the jobs inherit it.
env "$tag" slurmctld -D -c -f "$conf" >"$dir/log/slurmctld.out" 2>&1 &
ctld_pid=$!
for i in $(seq 100); do
  scontrol ping 2>/dev/null | grep -q 'is UP' && break
  kill -0 "$ctld_pid" 2>/dev/null || fail "slurmctld exited"
  sleep 0.2
done
scontrol ping 2>/dev/null | grep -q 'is UP' || fail "slurmctld does not answer scontrol ping"
env "$tag" nice -n 10 slurmd -D -f "$conf" >"$dir/log/slurmd.out" 2>&1 &
slurmd_pid=$!
state=''
for i in $(seq 150); do
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  kill -0 "$slurmd_pid" 2>/dev/null || fail "slurmd exited"
  sleep 0.2
done
[ "$state" = idle ] || fail "the node is '$state', not idle, after 30 s"
t_start=$(took "$t")
say "munged, slurmctld, slurmd up, node $host idle: $t_start s (ports $ctld_port, $slurmd_port; $node)"

# job_lines ID...: one line per job (and per array task) of these IDs:
# JobId ArrayJobId ArrayTaskId JobState ExitCode RunTime.
job_lines() {
  local id
  for id in "$@"; do
    scontrol show job -o "$id" 2>/dev/null
  done | awk '{
    delete f
    for (i = 1; i <= NF; i++) { k = $i; sub(/=.*/, "", k); v = $i; sub(/^[^=]*=/, "", v); f[k] = v }
    print f["JobId"], (f["ArrayJobId"] == "" ? "-" : f["ArrayJobId"]), (f["ArrayTaskId"] == "" ? "-" : f["ArrayTaskId"]),
          f["JobState"], f["ExitCode"], f["RunTime"]
  }'
}

# wait_jobs ID...: until every job and array task of these IDs has ended.
wait_jobs() {
  local start=$SECONDS lines
  while :; do
    lines=$(job_lines "$@")
    [ -n "$lines" ] || fail "scontrol show job knows none of $*"
    if ! awk '$4 !~ /^(COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|PREEMPTED|BOOT_FAIL|DEADLINE)$/ { busy = 1 } END { exit !busy }' <<<"$lines"; then
      return 0
    fi
    if [ $((SECONDS - start)) -ge "$TIMEOUT" ]; then
      echo "$lines" >&2
      fail "jobs $* still not done after $TIMEOUT s"
    fi
    sleep 1
  done
}

# check_jobs ARRAYID TASKS OTHERID: every task of the array and the other job
# COMPLETED with exit 0:0.
check_jobs() {
  local array=$1 tasks=$2 other=$3 lines
  lines=$(job_lines "$array" "$other")
  echo "$lines" | awk '{ printf "test-slurm:   job %s array %s task %s: %s exit %s run %s\n", $1, $2, $3, $4, $5, $6 }'
  [ "$(awk -v a="$array" '$2 == a && $3 ~ /^[0-9]+$/' <<<"$lines" | wc -l)" -eq "$tasks" ] ||
    fail "array job $array does not show $tasks tasks"
  awk -v a="$array" -v o="$other" '($2 == a || $1 == o) && !($4 == "COMPLETED" && $5 == "0:0") { bad = 1 } END { exit bad }' <<<"$lines" ||
    fail "not every job ended COMPLETED with exit 0:0"
}

# The set-up alone: 4 array tasks writing their index, and a job after them
# (afterok) that gathers what they wrote.
t=$(now)
smoke=$dir/smoke
mkdir -p "$smoke"
aid=$(env "$tag" sbatch --parsable --job-name=smoke --array=0-3 --output="$smoke/task-%a.out" \
  --wrap "echo \$SLURM_ARRAY_TASK_ID/\$SLURM_ARRAY_TASK_COUNT > $smoke/task-\$SLURM_ARRAY_TASK_ID.txt") ||
  fail "sbatch (the trivial array) failed"
aid=${aid%%;*}
did=$(env "$tag" sbatch --parsable --job-name=smoke-after --dependency="afterok:$aid" --kill-on-invalid-dep=yes \
  --output="$smoke/after.out" --wrap "cat $smoke/task-*.txt | sort -n | tr '\n' ' ' > $smoke/after.txt") ||
  fail "sbatch (the dependent job) failed"
did=${did%%;*}
wait_jobs "$aid" "$did"
check_jobs "$aid" 4 "$did"
[ "$(cat "$smoke/after.txt" 2>/dev/null)" = "0/4 1/4 2/4 3/4 " ] ||
  fail "the dependent job gathered '$(cat "$smoke/after.txt" 2>/dev/null)', not '0/4 1/4 2/4 3/4 '"
t_smoke=$(took "$t")
say "trivial array (4 tasks) + afterok job: $t_smoke s"

if [ "$SMOKE_ONLY" = 1 ]; then
  ok=1
  say "ok (LX_SLURM_SMOKE_ONLY: no lx map), $(took "$t_all") s in all"
  exit 0
fi

# The sample data, written once for every shard (the built-in default would
# be written by every shard at once).
data=$dir/data
"$LX" sample "$data" >/dev/null || fail "$LX sample $data failed"

t=$(now)
submitted=$(env "$tag" LX_CPUS="$CPUS" bash deploy/slurm/submit.sh "$LX" "$dir/slurm" "$SHARDS" \
  --openmw-cfg "$data/openmw.cfg" --px-per-cell "$PX" --quiet) || fail "deploy/slurm/submit.sh failed"
array_id=$(sed -n 's/^array_job_id=//p' <<<"$submitted")
merge_id=$(sed -n 's/^merge_job_id=//p' <<<"$submitted")
[ -n "$array_id" ] && [ -n "$merge_id" ] || fail "submit.sh printed no job IDs: $submitted"
say "submitted: array job $array_id ($SHARDS shards, $CPUS cpu each), merge job $merge_id"
wait_jobs "$array_id" "$merge_id"
t_slurm=$(took "$t")
check_jobs "$array_id" "$SHARDS" "$merge_id"
say "lx map over Slurm, submit to merge done: $t_slurm s"

t=$(now)
nice -n 10 "$LX" map --openmw-cfg "$data/openmw.cfg" --px-per-cell "$PX" --out "$dir/single" --quiet \
  >"$dir/single.log" 2>&1 || fail "the single-process lx map failed: $(tail -n 5 "$dir/single.log")"
t_single=$(took "$t")
say "lx map in one process: $t_single s"

[ -d "$dir/single/tiles" ] || fail "the single-process run wrote no tiles/"
[ -d "$dir/slurm/tiles" ] || fail "the Slurm run wrote no tiles/"
diff -r "$dir/single/tiles" "$dir/slurm/tiles" >"$dir/diff.txt" 2>&1 ||
  fail "the tiles differ between the single-process and the Slurm run: $(head -n 20 "$dir/diff.txt")"
cmp "$dir/single/map.json" "$dir/slurm/map.json" ||
  fail "map.json differs: $(diff "$dir/single/map.json" "$dir/slurm/map.json" | head -n 20)"
tiles=$(find "$dir/slurm/tiles" -type f | wc -l)
levels=$(find "$dir/slurm/tiles" -mindepth 1 -maxdepth 1 -type d | wc -l)
[ "$tiles" -gt 0 ] || fail "no tiles"
say "the Slurm run's $tiles tiles ($levels zoom levels) and map.json equal the single-process run's"

# lx batch the same way (submit.sh --batch): every cell of the sample as a
# small PNG, against a single-process lx batch. batch.json holds each
# cell's build and render times, which differ from run to run: compared
# without those lines.
t_batch=skipped
if [ "${LX_SLURM_BATCH:-1}" = 1 ]; then
  t=$(now)
  batch_opts=(--openmw-cfg "$data/openmw.cfg" --cells all --width 64 --height 48 --quiet)
  submitted=$(env "$tag" LX_CPUS="$CPUS" bash deploy/slurm/submit.sh --batch "$LX" "$dir/batch" "$SHARDS" \
    "${batch_opts[@]}") || fail "deploy/slurm/submit.sh --batch failed"
  array_id=$(sed -n 's/^array_job_id=//p' <<<"$submitted")
  merge_id=$(sed -n 's/^merge_job_id=//p' <<<"$submitted")
  [ -n "$array_id" ] && [ -n "$merge_id" ] || fail "submit.sh --batch printed no job IDs: $submitted"
  wait_jobs "$array_id" "$merge_id"
  check_jobs "$array_id" "$SHARDS" "$merge_id"
  nice -n 10 "$LX" batch "${batch_opts[@]}" --out "$dir/batch-single" >"$dir/batch-single.log" 2>&1 ||
    fail "the single-process lx batch failed: $(tail -n 5 "$dir/batch-single.log")"
  [ -d "$dir/batch-single/cells" ] || fail "the single-process lx batch wrote no cells/"
  diff -r "$dir/batch-single/cells" "$dir/batch/cells" >"$dir/diff.txt" 2>&1 ||
    fail "lx batch: the cells differ between the single-process and the Slurm run: $(head -n 20 "$dir/diff.txt")"
  cmp "$dir/batch-single/contact.png" "$dir/batch/contact.png" || fail "lx batch: contact.png differs"
  untimed() { grep -v -E '"[a-z_]*_ms": ' "$1"; }
  diff <(untimed "$dir/batch-single/batch.json") <(untimed "$dir/batch/batch.json") >"$dir/diff.txt" ||
    fail "lx batch: batch.json differs (not counting the *_ms times): $(head -n 20 "$dir/diff.txt")"
  t_batch=$(took "$t")
  say "lx batch over Slurm: $(find "$dir/batch/cells" -name '*.png' | wc -l) cells, contact.png and batch.json" \
    "equal the single-process run's: $t_batch s"
fi

# A shard killed in the middle of a tile, requeued, and the merge by hand,
# as deploy/slurm/README.md tells: shard 1's first run dies by SIGKILL
# halfway through writing its first tile (lx's LX_MAP_KILL_AFTER_TILES
# hook), so the task FAILS and the merge is cancelled (afterok can no
# longer be met); `scontrol requeue` runs the task again
# (SLURM_RESTART_COUNT=1, without the hook), then the merge, and the tiles
# must again equal the single-process run's.
t_requeue=skipped
if [ "${LX_SLURM_REQUEUE:-1}" = 1 ] && [ "$SHARDS" -ge 2 ]; then
  t=$(now)
  cat >"$dir/lx-kill-once" <<WRAPPER
#!/bin/bash
if [ "\${SLURM_ARRAY_TASK_ID:-}" = 1 ] && [ "\${SLURM_RESTART_COUNT:-0}" = 0 ] && [[ " \$* " == *" --shard "* ]]; then
  export LX_MAP_KILL_AFTER_TILES=0
fi
exec "$LX" "\$@"
WRAPPER
  chmod +x "$dir/lx-kill-once"
  submitted=$(env "$tag" LX_CPUS="$CPUS" bash deploy/slurm/submit.sh "$dir/lx-kill-once" "$dir/requeue" "$SHARDS" \
    --openmw-cfg "$data/openmw.cfg" --px-per-cell "$PX" --quiet) || fail "deploy/slurm/submit.sh failed"
  array_id=$(sed -n 's/^array_job_id=//p' <<<"$submitted")
  merge_id=$(sed -n 's/^merge_job_id=//p' <<<"$submitted")
  [ -n "$array_id" ] && [ -n "$merge_id" ] || fail "submit.sh printed no job IDs: $submitted"
  wait_jobs "$array_id" "$merge_id"
  lines=$(job_lines "$array_id" "$merge_id")
  echo "$lines" | awk '{ printf "test-slurm:   job %s array %s task %s: %s exit %s\n", $1, $2, $3, $4, $5 }'
  awk -v a="$array_id" -v m="$merge_id" '
    $2 == a && $3 == 1 { if ($4 != "FAILED") bad = 1; next }
    $2 == a && $3 ~ /^[0-9]+$/ { if ($4 != "COMPLETED" || $5 != "0:0") bad = 1; next }
    $1 == m { if ($4 != "CANCELLED") bad = 1 }
    END { exit bad }' <<<"$lines" ||
    fail "with shard 1 killed: not (task 1 FAILED, the other tasks COMPLETED, the merge CANCELLED)"
  half=$(find "$dir/requeue/tiles" -name '*.lxtmp' 2>/dev/null | wc -l)
  say "shard 1 killed (FAILED), merge cancelled; half-written tiles left: $half"
  # Slurm holds a requeued job back for about two minutes (its begin time);
  # StartTime=now lets it go at once.
  scontrol requeue "${array_id}_1" || fail "scontrol requeue ${array_id}_1 failed"
  scontrol update JobId="${array_id}_1" StartTime=now || fail "scontrol update JobId=${array_id}_1 StartTime=now failed"
  wait_jobs "$array_id"
  # afterok on the requeued task, not on the whole array: the array keeps
  # the highest exit code any of its tasks ever had (the killed run's), so
  # afterok:ARRAY can no longer be met.
  merge_id=$(env "$tag" sbatch --parsable --dependency="afterok:${array_id}_1" --kill-on-invalid-dep=yes \
    --output="$dir/requeue/logs/map-merge-%j.out" deploy/slurm/merge.sbatch map "$LX" "$dir/requeue") ||
    fail "sbatch merge.sbatch failed"
  merge_id=${merge_id%%;*}
  wait_jobs "$array_id" "$merge_id"
  check_jobs "$array_id" "$SHARDS" "$merge_id"
  grep -q 'restart 1' "$dir/requeue/logs/map-${array_id}_1.out" ||
    fail "the requeued task's log does not show 'restart 1'"
  diff -r "$dir/single/tiles" "$dir/requeue/tiles" >"$dir/diff.txt" 2>&1 ||
    fail "after the requeue the tiles differ from the single-process run: $(head -n 20 "$dir/diff.txt")"
  cmp "$dir/single/map.json" "$dir/requeue/map.json" ||
    fail "after the requeue map.json differs: $(diff "$dir/single/map.json" "$dir/requeue/map.json" | head -n 20)"
  t_requeue=$(took "$t")
  say "killed shard, requeued, merged by hand: tiles and map.json equal the single-process run's: $t_requeue s"
fi

ok=1
say "summary: $SHARDS shards, $tiles tiles in $levels zoom levels, identical to the single-process run, map.json identical"
say "summary: install check $t_install s, daemons up $t_start s, trivial jobs $t_smoke s," \
  "Slurm map $t_slurm s, single process $t_single s, lx batch $t_batch s, kill + requeue $t_requeue s," \
  "total $(took "$t_all") s"
say "ok"
