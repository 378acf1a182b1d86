#!/usr/bin/env bash
# Submits `lx map` (or `lx batch`) to Slurm: a job array of SHARDS tasks, one
# shard each (map.sbatch), then the merge (merge.sbatch) with
# --dependency=afterok on the array, so it starts only when every shard
# finished with exit 0. Prints both job IDs on stdout:
#   array_job_id=1234
#   merge_job_id=1235
# Usage:
#   submit.sh [--map|--batch] LX OUTDIR SHARDS [lx options...]
# LX: the lx binary, OUTDIR: the output folder, both on a file system every
# node sees (made absolute here). The lx options are the data options
# (--openmw-cfg FILE, or --data DIR --content FILE ...) and the render
# options; --out and --shard are added per task. Relative paths in them are
# taken from the folder sbatch runs in (the jobs start there). With no data
# options, lx's sample data set is written once, here, into
# OUTDIR/sample-data and every shard reads it (--openmw-cfg): letting every
# shard write the built-in sample at the same time would race.
# Examples:
#   submit.sh /opt/lx/bin/lx /scratch/map 16 --openmw-cfg ~/.config/openmw/openmw.cfg --px-per-cell 256
#   submit.sh --batch /opt/lx/bin/lx /scratch/cells 8 --openmw-cfg /data/openmw.cfg --cells exteriors
# Environment (all optional; sbatch options override the #SBATCH defaults of
# the scripts):
#   LX_CPUS=N          cpus per shard (--cpus-per-task; map.sbatch: 2)
#   LX_MEM=SIZE        memory per shard (--mem; map.sbatch: 2G)
#   LX_TIME=T          time limit per shard (--time; map.sbatch: 04:00:00)
#   LX_ARRAY_LIMIT=K   at most K shards running at once (--array=0-(N-1)%K)
#   LX_MERGE_MEM=SIZE  memory of the merge (merge.sbatch: 2G)
#   LX_MERGE_TIME=T    time limit of the merge (merge.sbatch: 01:00:00)
#   LX_SBATCH_ARGS=".." further sbatch options for both jobs, split at spaces
#                      (--partition=p --account=a --qos=q)
# Logs: OUTDIR/logs/MODE-ARRAYID_TASK.out and OUTDIR/logs/MODE-merge-JOBID.out.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

usage() {
  echo "usage: submit.sh [--map|--batch] LX OUTDIR SHARDS [lx options...]" >&2
  exit 2
}

mode=map
case ${1:-} in
  --map) shift ;;
  --batch) mode="batch"; shift ;;
  -h | --help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
esac
[ $# -ge 3 ] || usage
lx=$1 out=$2 shards=$3
shift 3

if ! [[ $shards =~ ^[1-9][0-9]*$ ]]; then
  echo "submit.sh: SHARDS must be a positive integer, not '$shards'" >&2
  exit 2
fi
if [[ $lx != */* ]]; then
  found=$(command -v "$lx") || { echo "submit.sh: $lx not found in PATH" >&2; exit 2; }
  lx=$found
fi
if [ ! -e "$lx" ]; then
  echo "submit.sh: $lx not found" >&2
  exit 2
fi
lx=$(realpath "$lx")
if [ ! -x "$lx" ]; then
  echo "submit.sh: $lx is not executable" >&2
  exit 2
fi
out=$(realpath -m "$out")

has_data=0 has_cells=0
for a in "$@"; do
  case $a in
    -o | -o* | --out | --out=* | --shard | --shard=* | --merge | --merge=*)
      echo "submit.sh: do not pass $a: submit.sh sets --out and --shard per task and submits the merge" >&2
      exit 2 ;;
    --openmw-cfg | --openmw-cfg=* | --morrowind-ini | --morrowind-ini=* | --data | --data=* | \
      --content | --content=* | --archive | --archive=*) has_data=1 ;;
    --cells | --cells=*) has_cells=1 ;;
  esac
done
if [ "$mode" = batch ] && [ "$has_cells" -eq 0 ]; then
  echo "submit.sh: lx batch needs --cells all|interiors|exteriors|LIST" >&2
  exit 2
fi

mkdir -p "$out/logs"
data=()
if [ "$has_data" -eq 0 ]; then
  echo "submit.sh: no data options: writing lx's sample data into $out/sample-data" >&2
  "$lx" sample "$out/sample-data" >/dev/null
  data=(--openmw-cfg "$out/sample-data/openmw.cfg")
fi

extra=()
if [ -n "${LX_SBATCH_ARGS:-}" ]; then
  read -r -a extra <<<"$LX_SBATCH_ARGS"
fi

array_opts=(
  --parsable
  --job-name="lx-$mode"
  --array="0-$((shards - 1))${LX_ARRAY_LIMIT:+%$LX_ARRAY_LIMIT}"
  --output="$out/logs/$mode-%A_%a.out"
  --export="ALL,LX_SHARDS=$shards"
)
[ -n "${LX_CPUS:-}" ] && array_opts+=(--cpus-per-task="$LX_CPUS")
[ -n "${LX_MEM:-}" ] && array_opts+=(--mem="$LX_MEM")
[ -n "${LX_TIME:-}" ] && array_opts+=(--time="$LX_TIME")

if ! array_id=$(sbatch "${array_opts[@]}" "${extra[@]}" "$here/map.sbatch" "$mode" "$lx" "$out" "${data[@]}" "$@"); then
  echo "submit.sh: sbatch (the array of $shards shards) failed" >&2
  exit 1
fi
array_id=${array_id%%;*} # --parsable prints "id" or "id;cluster"

# --kill-on-invalid-dep: when a shard fails the merge is cancelled rather
# than left pending forever (DependencyNeverSatisfied).
merge_opts=(
  --parsable
  --job-name="lx-$mode-merge"
  --dependency="afterok:$array_id"
  --kill-on-invalid-dep=yes
  --output="$out/logs/$mode-merge-%j.out"
)
[ -n "${LX_MERGE_MEM:-}" ] && merge_opts+=(--mem="$LX_MERGE_MEM")
[ -n "${LX_MERGE_TIME:-}" ] && merge_opts+=(--time="$LX_MERGE_TIME")

if ! merge_id=$(sbatch "${merge_opts[@]}" "${extra[@]}" "$here/merge.sbatch" "$mode" "$lx" "$out"); then
  echo "submit.sh: the merge was not submitted; the array job $array_id runs on." \
    "Submit it yourself: sbatch --dependency=afterok:$array_id $here/merge.sbatch $mode $lx $out" >&2
  exit 1
fi
merge_id=${merge_id%%;*}

echo "submit.sh: lx $mode, $shards shards: array job $array_id, then merge job $merge_id (afterok);" \
  "logs in $out/logs; watch with: squeue -j $array_id,$merge_id" >&2
echo "array_job_id=$array_id"
echo "merge_job_id=$merge_id"
