#!/bin/bash
# One shard of `lx map` (or `lx batch`) per array task. submit.sh submits it;
# by hand:
#   sbatch --array=0-7 deploy/slurm/map.sbatch map /abs/lx /shared/out/map \
#          --openmw-cfg /shared/data/openmw.cfg --px-per-cell 256
#   sbatch --array=0-7 deploy/slurm/map.sbatch batch /abs/lx /shared/out/cells \
#          --openmw-cfg /shared/data/openmw.cfg --cells exteriors
# Arguments: MODE (map or batch), the lx binary, the output folder (on a file
# system every node sees), then any lx options (data and render options); the
# script adds --out and --shard I/N itself.
# Shard I/N: I = SLURM_ARRAY_TASK_ID, N = SLURM_ARRAY_TASK_COUNT, so the array
# must be 0-(N-1) (a %limit is fine: --array=0-99%10). To rerun some shards
# alone (--array=3,5), set N explicitly: --export=ALL,LX_SHARDS=8.
# The #SBATCH defaults below are overridden by sbatch's own options
# (--cpus-per-task, --mem, --time, --partition, ...). A task that is requeued
# (node failure, preemption: --requeue) runs again and skips the tiles it
# already finished; its log is appended to (--open-mode=append).
#SBATCH --job-name=lx-shard
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=04:00:00
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

if [ $# -lt 3 ]; then
  echo "usage: sbatch --array=0-(N-1) map.sbatch map|batch LX OUTDIR [lx options...]" >&2
  exit 2
fi
mode=$1 lx=$2 out=$3
shift 3
case $mode in
  map | batch) ;;
  *) echo "map.sbatch: MODE must be map or batch, not '$mode'" >&2; exit 2 ;;
esac

if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "map.sbatch: not an array task; submit with --array=0-(N-1)" >&2
  exit 2
fi
i=$SLURM_ARRAY_TASK_ID
if [ -n "${LX_SHARDS:-}" ]; then
  n=$LX_SHARDS
else
  n=$SLURM_ARRAY_TASK_COUNT
  if [ "$SLURM_ARRAY_TASK_MIN" != 0 ] || [ "$SLURM_ARRAY_TASK_MAX" != $((n - 1)) ]; then
    echo "map.sbatch: the array is $SLURM_ARRAY_TASK_MIN-$SLURM_ARRAY_TASK_MAX ($n tasks), not 0-$((n - 1));" \
      "submit --array=0-$((n - 1)) or set LX_SHARDS=N (--export=ALL,LX_SHARDS=N)" >&2
    exit 2
  fi
fi
if [ "$i" -ge "$n" ]; then
  echo "map.sbatch: task $i is not below the shard count $n" >&2
  exit 2
fi

# Threads: the allocation, not every core of the node (lx's 0 = "all cores"
# counts the node's). --threads for the ray tracer unless given; llvmpipe
# (Mesa's software OpenGL, the rasterizer on nodes without a GPU) reads
# LP_NUM_THREADS.
cpus=${SLURM_CPUS_PER_TASK:-1}
export LP_NUM_THREADS=${LP_NUM_THREADS:-$cpus}
threads=()
given=0
for a in "$@"; do
  case $a in --threads | --threads=*) given=1 ;; esac
done
help=$("$lx" "$mode" --help 2>&1 || true)
if [ "$given" -eq 0 ] && grep -q -e '--threads' <<<"$help"; then
  threads=(--threads "$cpus")
fi

echo "map.sbatch: lx $mode shard $i/$n of job ${SLURM_ARRAY_JOB_ID}_$i on $(hostname -s)," \
  "${SLURM_CPUS_PER_TASK:-?} cpus, restart ${SLURM_RESTART_COUNT:-0}, $(date -u +%FT%TZ)"
start=$(date +%s)
rc=0
"$lx" "$mode" "$@" "${threads[@]}" --out "$out" --shard "$i/$n" || rc=$?
echo "map.sbatch: lx $mode shard $i/$n exited $rc after $(($(date +%s) - start)) s"
exit $rc
