#!/usr/bin/env bash
# Writes the task list of a batch run over an archive of takes: one shell
# command a line, each one motiondiff-cli run writing its --json output to a
# file of OUT. GNU parallel runs the lines (`parallel < tasks.txt`); a Slurm
# job array runs them by index (motiondiff-array.sbatch); `motiondiff-cli
# merge OUT` then makes one table of them all. See docs/batch.md.
#
# usage: tasks.sh identify OUT TAKE... [-- OPTION...]
#          every ordered pair of TAKEs, each take with itself too, as
#          `identify --reference A --target B` (so the merge equals one
#          identify run over all the takes); each take needs its segment file
#          beside it (A.csv)
#        tasks.sh search OUT REFERENCE LABEL TAKE... [-- OPTION...]
#          the first segment called LABEL of REFERENCE looked for in each TAKE
# OPTIONs go to every motiondiff-cli run (e.g. --criterion velocity
# --threads 1). MOTIONDIFF_CLI names the program (default: motiondiff-cli).
set -euo pipefail

usage() {
  sed -n '/^# usage:/,/^# --threads/s/^# \{0,1\}//p' "$0" >&2
  exit 1
}

# Single-quoted for any POSIX shell (parallel and Slurm run the lines with sh
# or bash).
quote() { printf "'%s'" "${1//\'/\'\\\'\'}"; }

[ $# -ge 2 ] || usage
mode=$1
out=$2
shift 2
cli=${MOTIONDIFF_CLI:-motiondiff-cli}
case "$mode" in
identify) ;;
search)
  [ $# -ge 2 ] || usage
  reference=$1
  label=$2
  shift 2
  ;;
*) usage ;;
esac
takes=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  takes+=("$1")
  shift
done
[ $# -gt 0 ] && shift # the --
options=""
for o in "$@"; do options+=" $(quote "$o")"; done
[ ${#takes[@]} -gt 0 ] || usage
for t in "${takes[@]}"; do
  [ -f "$t" ] || { echo "tasks.sh: $t: no such take" >&2; exit 2; }
done

# Output names by position in the list (takes of different folders may share
# a name); the JSON itself names its files.
width=${#takes[@]}
width=${#width}
name() { printf "%s/%s-%0*d" "$out" "$1" "$width" "$2"; }
if [ "$mode" = identify ]; then
  for i in "${!takes[@]}"; do
    for j in "${!takes[@]}"; do
      printf '%s identify --reference %s --target %s%s --json > %s\n' "$(quote "$cli")" \
        "$(quote "${takes[i]}")" "$(quote "${takes[j]}")" "$options" \
        "$(quote "$(name identify "$i")-$(printf "%0*d" "$width" "$j").json")"
    done
  done
else
  [ -f "$reference" ] || { echo "tasks.sh: $reference: no such take" >&2; exit 2; }
  for j in "${!takes[@]}"; do
    printf '%s search %s --segment %s %s%s --json > %s\n' "$(quote "$cli")" \
      "$(quote "$reference")" "$(quote "$label")" "$(quote "${takes[j]}")" "$options" \
      "$(quote "$(name search "$j").json")"
  done
fi
