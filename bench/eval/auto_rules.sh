#!/bin/sh
# Selection rules for `--criterion auto`, compared without rebuilding
# (docs/evaluation.md, section 8): for each two-fold split of the three
# families of bench/eval/auto_criterion.sh, the sweep of the references against
# themselves (what auto's calibration sees: leave-one-out on the expert's
# repeats) and against the targets (what a setting would score), as recorded
# and with take-level mirroring, n = 1..24; then bench/eval/auto_rules.py
# applies each rule to the first and scores it on the second. About 2 minutes
# on 2 cores; not a ctest.
#
#   bench/eval/auto_rules.sh [path/to/motiondiff-cli] [path/to/shared/data]
set -eu
CLI=${1:-build/release/app/motiondiff-cli}
DATA=${2:-../shared/data}
HERE=$(dirname "$0")
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
# side(), F1A..F3B: the takes and halves of auto_criterion.sh.
eval "$(sed -n '/^D=/,/^F3B=/p' "$HERE/auto_criterion.sh" | sed '/^trap/d;s/^TMP=.*/TMP=$OUT/')"
for fam in 1 2 3; do
  eval "A=\$F${fam}A; Bh=\$F${fam}B"
  for exp in AB BA; do
    if [ $exp = AB ]; then R=$A; T=$Bh; else R=$Bh; T=$A; fi
    for m in off take; do
      if [ $m = off ]; then mm="--mirror off"; else mm="--mirror either --mirror-choice take"; fi
      # shellcheck disable=SC2086
      $CLI sweep $(side reference $R) $(side target $R) --criteria distance,velocity,acceleration,angle \
        --max-markers 24 $mm --json 2>/dev/null >"$OUT/f${fam}_${exp}_calib_$m.json"
      # shellcheck disable=SC2086
      $CLI sweep $(side reference $R) $(side target $T) --criteria distance,velocity,acceleration,angle \
        --max-markers 24 $mm --json 2>/dev/null >"$OUT/f${fam}_${exp}_target_$m.json"
    done
  done
done
python3 "$HERE/auto_rules.py" "$OUT"
