#!/bin/sh
# A transductive selection rule for `--criterion auto`, measured and not kept
# (docs/evaluation.md, section 8): the setting under which each reference
# motion's best target, matched back to the references, lands on a motion of
# the same label (the target's costs, never its labels). For each split of the
# three families and each candidate of auto's grid (acceleration, velocity,
# distance, angle x n = 4, 8, 16, as recorded and take-level), identify --json
# of the references against the targets and against themselves; then
# bench/eval/auto_cycle.py scores the rules. About 1.5 minutes on 2 cores.
#
#   bench/eval/auto_cycle.sh [path/to/motiondiff-cli] [path/to/shared/data]
set -eu
# shellcheck source=bench/eval/families.sh
. "$(dirname "$0")/families.sh"
OUT=$TMP
# shellcheck disable=SC2086
tables() { # family split mirror references targets mirror-args
  for c in acceleration velocity distance angle; do
    for n in 4 8 16; do
      $CLI identify $(side reference $4) $(side target $5) --criterion $c --markers $n $6 \
        --json 2>/dev/null >"$OUT/target$1_$2_$3_${c}_$n.json"
      $CLI identify $(side reference $4) $(side target $4) --criterion $c --markers $n $6 \
        --json 2>/dev/null >"$OUT/calib$1_$2_$3_${c}_$n.json"
    done
  done
}
each_split tables
python3 "$HERE/auto_cycle.py" "$OUT"
