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
CLI=${1:-build/release/app/motiondiff-cli}
DATA=${2:-../shared/data}
FAMILIES=${3:-1 2 3}
D=$DATA/choreonet
B=$DATA/bandai
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
grep -E '^(label|C-0),' "$D/segments/ll_qq_02_2.csv" >"$TMP/ll_qq_02_2_C0.csv"

# side reference|target NAME...: a Cha-cha/Tango/Waltz take by stem, ll_qq_02_2C0
# for that take's intro clip only, bandai:STEM for a Bandai take.
side() {
  s=$1
  shift
  for f in "$@"; do
    case $f in
    ll_qq_02_2C0) printf ' --%s %s --%s-segments %s' "$s" "$D/c3d/ll_qq_02_2.c3d" "$s" "$TMP/ll_qq_02_2_C0.csv" ;;
    bandai:*) n=${f#bandai:}; printf ' --%s %s --%s-segments %s' "$s" "$B/bvh/$n.bvh" "$s" "$B/segments/$n.csv" ;;
    *) printf ' --%s %s --%s-segments %s' "$s" "$D/c3d/$f.c3d" "$s" "$D/segments/$f.csv" ;;
    esac
  done
}
bandai() { for p in "$B"/bvh/*_00$1.bvh "$B"/bvh/*_00$2.bvh; do printf ' bandai:%s' "$(basename "$p" .bvh)"; done; }

F1A="15 ll_qq_03_1 ll_qq_03_3 ll_qq_04_2"
F1B="ll_qq_02_2 ll_qq_03_2 ll_qq_03_4 ll_qq_4_1"
F2A="mm_tg_02_1 mm_hez_02_1 ll_qq_03_1 ll_qq_03_3 ll_qq_04_2 ll_qq_02_2C0"
F2B="mm_tg_03_1 mm_hez_03_1 ll_qq_03_2 ll_qq_03_4 ll_qq_4_1"
F3A=$(bandai 1 2)
F3B=$(bandai 3 4)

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
