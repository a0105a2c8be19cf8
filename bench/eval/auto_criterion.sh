#!/bin/sh
# The evaluation of `--criterion auto` (docs/evaluation.md, section 8): the
# three families of issue 13, each as a pool (every motion against all others)
# and as a two-fold split (references = half A, whose labels auto may read;
# targets = half B, whose labels only score; then B against A). Prints the
# identification rate of the fixed default and of auto, and the best fixed
# setting of a sweep (distance, velocity, acceleration, angle; n <= 24; take-level
# mirroring and as recorded) on the same experiment. Takes about 20 minutes
# on 2 cores; not a ctest.
#
#   bench/eval/auto_criterion.sh [path/to/motiondiff-cli] [path/to/shared/data] [families, e.g. "1 3"]
set -eu
FAMILIES=${3:-1 2 3}
# shellcheck source=bench/eval/families.sh
. "$(dirname "$0")/families.sh"

rate() { sed -n 's/^identification rate *\([0-9.]*\) %.*/\1/p'; }
best() { sed -n 's/^best: \(.*\): rate *\([0-9.]*\) %.*/\1 \2/p'; }

run() { # name, reference args, target args
  echo "== $1"
  # shellcheck disable=SC2086
  echo "default: $($CLI identify $2 $3 2>/dev/null | rate) %"
  # shellcheck disable=SC2086
  out=$($CLI identify $2 $3 --criterion auto 2>/dev/null)
  echo "auto:    $(echo "$out" | rate) %  ($(echo "$out" | grep '^auto:'))"
  for m in "either --mirror-choice take" off; do
    # shellcheck disable=SC2086
    echo "best fixed, mirror $m: $($CLI sweep $2 $3 --criteria distance,velocity,acceleration,angle \
      --max-markers 24 --mirror $m 2>/dev/null | best) %"
  done
}

for fam in $FAMILIES; do
  eval "A=\$F${fam}A; Bh=\$F${fam}B"
  # shellcheck disable=SC2154
  both=$(side reference $A $Bh; side target $A $Bh)
  run "family $fam, pool" "$both" ""
  run "family $fam, references A, targets B" "$(side reference $A)" "$(side target $Bh)"
  run "family $fam, references B, targets A" "$(side reference $Bh)" "$(side target $A)"
done
