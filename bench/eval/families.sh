# The three families of issue 13 (docs/evaluation.md, section 8), sourced by
# auto_criterion.sh, auto_rules.sh and auto_cycle.sh with their arguments
# ([path/to/motiondiff-cli] [path/to/shared/data]). Sets CLI, DATA, HERE and
# TMP (a scratch folder removed on exit); defines side(), F1A..F3B (the halves
# of each family's two-fold split) and each_split().
CLI=${1:-build/release/app/motiondiff-cli}
DATA=${2:-../shared/data}
HERE=$(dirname "$0")
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
D=$DATA/choreonet
B=$DATA/bandai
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

# Family 1: the Cha-cha pool (performers B and C); 2: the intros of three
# dances; 3: Bandai, takes 001-002 against 003-004 of each motion.
F1A="15 ll_qq_03_1 ll_qq_03_3 ll_qq_04_2"
F1B="ll_qq_02_2 ll_qq_03_2 ll_qq_03_4 ll_qq_4_1"
F2A="mm_tg_02_1 mm_hez_02_1 ll_qq_03_1 ll_qq_03_3 ll_qq_04_2 ll_qq_02_2C0"
F2B="mm_tg_03_1 mm_hez_03_1 ll_qq_03_2 ll_qq_03_4 ll_qq_4_1"
F3A=$(bandai 1 2)
F3B=$(bandai 3 4)

# each_split FUNCTION: calls FUNCTION FAMILY SPLIT MIRROR REFERENCES TARGETS MIRROR_ARGS for
# every family, both directions of its split (AB: references = half A) and both
# mirrorings (off: as recorded; take: decided per take pair), as the selection
# rules of section 8 are scored.
each_split() {
  for fam in 1 2 3; do
    eval "A=\$F${fam}A; Bh=\$F${fam}B"
    for exp in AB BA; do
      if [ $exp = AB ]; then R=$A; T=$Bh; else R=$Bh; T=$A; fi
      "$1" $fam $exp off "$R" "$T" "--mirror off"
      "$1" $fam $exp take "$R" "$T" "--mirror either --mirror-choice take"
    done
  done
}
