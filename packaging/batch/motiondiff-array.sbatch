#!/bin/bash
# A Slurm job array over a task list written by tasks.sh (docs/batch.md):
# array index i runs lines i*PER_TASK+1 .. (i+1)*PER_TASK of TASKS, one after
# the other, and fails if any of them failed. Submit from the folder the task
# list's paths are relative to:
#   n=$(wc -l < tasks.txt); per=10
#   sbatch --array=0-$(( (n + per - 1) / per - 1 )) \
#          --export=ALL,TASKS=tasks.txt,PER_TASK=$per motiondiff-array.sbatch
# then, once every index is done: motiondiff-cli merge OUT --json > table.json
#SBATCH --job-name=motiondiff
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=01:00:00
#SBATCH --output=motiondiff-%A_%a.log
set -euo pipefail

: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=..., or set it to run one index here}"
TASKS=${TASKS:-tasks.txt}
PER_TASK=${PER_TASK:-1}
if [ ! -r "$TASKS" ]; then
  echo "motiondiff-array: cannot read the task list $TASKS" >&2
  exit 2
fi
total=$(wc -l < "$TASKS")
first=$((SLURM_ARRAY_TASK_ID * PER_TASK + 1))
last=$((first + PER_TASK - 1))
if [ "$first" -gt "$total" ]; then
  echo "motiondiff-array: index $SLURM_ARRAY_TASK_ID is past the $total tasks of $TASKS" >&2
  exit 2
fi

failed=0
while IFS= read -r task; do
  if ! bash -c "$task"; then
    echo "motiondiff-array: failed: $task" >&2
    failed=1
  fi
done < <(sed -n "${first},${last}p" "$TASKS")
exit "$failed"
