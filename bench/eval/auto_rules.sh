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
# shellcheck source=bench/eval/families.sh
. "$(dirname "$0")/families.sh"
OUT=$TMP
# shellcheck disable=SC2086
tables() { # family split mirror references targets mirror-args
  $CLI sweep $(side reference $4) $(side target $4) --criteria distance,velocity,acceleration,angle \
    --max-markers 24 $6 --json 2>/dev/null >"$OUT/f$1_$2_calib_$3.json"
  $CLI sweep $(side reference $4) $(side target $5) --criteria distance,velocity,acceleration,angle \
    --max-markers 24 $6 --json 2>/dev/null >"$OUT/f$1_$2_target_$3.json"
}
each_split tables
python3 "$HERE/auto_rules.py" "$OUT"
