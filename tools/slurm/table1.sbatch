#!/usr/bin/env bash
#SBATCH --job-name=hmp-table1
#SBATCH --cpus-per-task=2
#SBATCH --output=%x-%A_%a.out
# Table I on a Slurm cluster: `hmp bench table1` as a job array, one shard per array task, and
# `hmp bench merge` as a job that runs after every task succeeded.
#
# Submit from the project root on a login node (the project folder, with build/bin/hmp built,
# must be visible at the same path on the compute nodes):
#   tools/slurm/table1.sbatch                       # 8 shards of the full 231 x 2 batch
#   HMP_TABLE1_SHARDS=16 HMP_TABLE1_OUT=/scratch/t1 tools/slurm/table1.sbatch
# Run like this (not through sbatch) it submits the array and the merge and prints both job ids.
# Under Slurm it is the job script: an array task runs shard $SLURM_ARRAY_TASK_ID of
# $HMP_TABLE1_SHARDS; the merge job (HMP_TABLE1_STAGE=merge) joins and checks the shards.
#
# Settings (environment):
#   HMP_TABLE1_SHARDS  number of array tasks / shards (default 8)
#   HMP_TABLE1_OUT     folder for shard_I.jsonl, all.jsonl and the logs (default out/table1_slurm)
#   HMP_TABLE1_ARGS    extra `hmp bench table1` options, e.g. "--goals goal_mid" or
#                      "--starts S.yaml --world W.xml --max-expansions 20000"
#   HMP_ROOT           project root (default: this script's ../..)
#   HMP_BIN            the hmp binary (default: $HMP_ROOT/build/bin/hmp)
#   HMP_SBATCH_ARGS    extra sbatch options for both jobs, e.g. "--partition=cpu --account=lab"
#                      (sbatch also reads SBATCH_PARTITION, SBATCH_ACCOUNT, SBATCH_TIMELIMIT)
# A task killed or preempted can be run again: shards resume (--resume) from their JSON Lines.
set -euo pipefail

if [[ -n ${SLURM_JOB_ID:-} ]]; then
  ROOT=${HMP_ROOT:?HMP_ROOT is set at submission}
else
  ROOT=${HMP_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
fi
SHARDS=${HMP_TABLE1_SHARDS:-8}
OUT=${HMP_TABLE1_OUT:-$ROOT/out/table1_slurm}
[[ $OUT == /* ]] || OUT=$PWD/$OUT
HMP=${HMP_BIN:-$ROOT/build/bin/hmp}
[[ $SHARDS =~ ^[1-9][0-9]*$ ]] || { echo "table1.sbatch: HMP_TABLE1_SHARDS='$SHARDS' is not a positive integer" >&2; exit 2; }

if [[ -z ${SLURM_JOB_ID:-} ]]; then  # submit
  [[ -x $HMP ]] || { echo "table1.sbatch: $HMP not built (run tools/setup)" >&2; exit 2; }
  command -v sbatch >/dev/null || { echo "table1.sbatch: sbatch not found (no Slurm client here)" >&2; exit 2; }
  mkdir -p "$OUT"
  export HMP_ROOT=$ROOT HMP_BIN=$HMP HMP_TABLE1_SHARDS=$SHARDS HMP_TABLE1_OUT=$OUT HMP_TABLE1_ARGS=${HMP_TABLE1_ARGS:-}
  # shellcheck disable=SC2086  # HMP_SBATCH_ARGS holds several options
  array=$(sbatch --parsable --export=ALL --array=1-"$SHARDS" --chdir="$ROOT" \
    --output="$OUT/shard_%a.log" ${HMP_SBATCH_ARGS:-} "$ROOT/tools/slurm/table1.sbatch")
  array=${array%%;*}
  # shellcheck disable=SC2086
  merge=$(HMP_TABLE1_STAGE=merge sbatch --parsable --export=ALL --dependency=afterok:"$array" \
    --job-name=hmp-table1-merge --cpus-per-task=1 --chdir="$ROOT" --output="$OUT/merge.log" \
    ${HMP_SBATCH_ARGS:-} "$ROOT/tools/slurm/table1.sbatch")
  merge=${merge%%;*}
  echo "array $array ($SHARDS shards) merge $merge -> $OUT/all.jsonl"
  exit 0
fi

cd "$ROOT"
if [[ ${HMP_TABLE1_STAGE:-} == merge ]]; then
  files=()
  for ((i = 1; i <= SHARDS; i++)); do files+=("$OUT/shard_$i.jsonl"); done
  "$HMP" bench merge "${files[@]}" --out "$OUT/all.jsonl"
  exit $?
fi

I=${SLURM_ARRAY_TASK_ID:?not an array task (submit by running this script, not sbatch)}
JOBS=${SLURM_CPUS_PER_TASK:-1}
echo "table1 shard $I/$SHARDS on $(hostname), $JOBS jobs, $(date -u +%FT%TZ)" >&2
# Shards record their runs whatever their outcome; a failed run is a result, not a job failure
# (exit 1 of hmp bench table1), so only exit 2/3 (bad input, internal error) fail the task.
set +e
# shellcheck disable=SC2086  # HMP_TABLE1_ARGS holds several options
"$HMP" bench table1 --shard "$I/$SHARDS" --jobs "$JOBS" --resume \
  --output "$OUT/shard_$I.jsonl" ${HMP_TABLE1_ARGS:-}
rc=$?
set -e
((rc <= 1)) || exit "$rc"
exit 0
