#!/bin/sh
# docs/slurm-sweep.sh -- a coning sweep over a Slurm job array (issue 14;
# docs/outputs.md): N array tasks each run one shard into its own
# directory, then one dependent job merges them into results as a single
# run would write them, byte for byte.
#
#   sbatch --array=0-15 docs/slurm-sweep.sh examples/aec/sweep_mc.yaml runs/mc
#
# The merge job is submitted by task 0 with --dependency=afterok on the
# whole array, so it starts only when every shard has ended well. A shard
# that was killed (time limit, preemption) is finished by running its task
# again: `coning run ... --resume` continues from its journal.
#SBATCH --job-name=coning-sweep
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=%x-%A_%a.out
set -eu
DECK=$1
OUT=$2
N=${SLURM_ARRAY_TASK_COUNT:?submit with sbatch --array=0-(N-1)}
I=${SLURM_ARRAY_TASK_ID:?}
CONING=${CONING:-coning}
mkdir -p "$OUT"

if [ "$I" -eq 0 ] && [ -z "${CONING_MERGE_SUBMITTED:-}" ]; then
  # the merge: once every task of this array has ended ok
  sbatch --dependency=afterok:"$SLURM_ARRAY_JOB_ID" --job-name=coning-merge \
    --cpus-per-task=1 --time=00:20:00 --output="%x-%j.out" \
    --wrap="$CONING merge '$DECK' --out '$OUT/all' $OUT/shard-*of$N --netcdf --progress plain"
fi

# one slice: the cases k with k mod N = I, all cores of the task; a rerun
# of a killed task resumes its own journal
RESUME=""
[ -f "$OUT/shard-${I}of$N/sweep_journal.shard${I}of$N.jsonl" ] && RESUME=--resume
exec "$CONING" run "$DECK" --out "$OUT/shard-${I}of$N" --shard "$I/$N" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --progress plain $RESUME
