#!/bin/bash
# The merge after every shard of map.sbatch finished: `lx map --merge OUTDIR`
# (the coarser zoom levels, map.json, index.html) or `lx batch --merge OUTDIR`
# (batch.json, contact.png). submit.sh submits it with
# --dependency=afterok:<array job>; by hand:
#   sbatch --dependency=afterok:1234 deploy/slurm/merge.sbatch map /abs/lx /shared/out/map
# Arguments: MODE (map or batch), the lx binary, the output folder, then any
# further options of the merge (--json). It fails, naming what is missing,
# when a shard did not finish.
#SBATCH --job-name=lx-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=01:00:00
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

if [ $# -lt 3 ]; then
  echo "usage: sbatch merge.sbatch map|batch LX OUTDIR [merge options...]" >&2
  exit 2
fi
mode=$1 lx=$2 out=$3
shift 3
case $mode in
  map | batch) ;;
  *) echo "merge.sbatch: MODE must be map or batch, not '$mode'" >&2; exit 2 ;;
esac

echo "merge.sbatch: lx $mode --merge $out, job ${SLURM_JOB_ID:-?} on $(hostname -s), $(date -u +%FT%TZ)"
start=$(date +%s)
rc=0
"$lx" "$mode" --merge "$out" "$@" || rc=$?
echo "merge.sbatch: lx $mode --merge exited $rc after $(($(date +%s) - start)) s"
exit $rc
