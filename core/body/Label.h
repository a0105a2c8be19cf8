// How a stored marker label reads, whatever the lab's spelling: the side of
// the body it names and the words of the landmark. "L.ASIS", "ASIS_L",
// "l asis", "Left ASIS", "LeftASIS" and "ASISl" all read as (left, "asis");
// "WaistLFront" as (left, "waistfront"), "UpperLeg_L" as (left, "upperleg").
// Marker-set matching (LabelMatch.h) compares these readings, so a set lists
// each landmark's spellings once and every side and separator variant of them
// is recognised. The rules, in order (docs/body.md, "Label matching"):
//  1. The subject prefix up to the last ':' is dropped ("Nexus:LASI").
//  2. Words: the label splits at every character that is not a letter or a
//     digit, at a small-to-capital letter change ("lThigh"), before the last
//     capital of a run of capitals followed by a small letter ("WaistLFront"
//     -> Waist L Front) and at a digit-to-capital change ("T12Spinal"). Words
//     are compared in lower case and joined without separators.
//  3. Side words are l, r, left, right, lt, rt. Readings, each with a rank
//     (0: as certain as a label gets, higher: a less likely reading):
//     - a side word first or last: that side, the other words (rank 0; the
//       last word at rank 1 when the first is a side word too, as "RKneL");
//     - a side word inside ("WaistLFront", "Bip01 L Thigh", "pRightASI"):
//       that side with the other words (rank 1), and with only the words after
//       it (rank 2: a prefix such as "Bip01" dropped);
//     - no side word: a leading l/r glued to the first word ("LASI", "lasi":
//       left, "asi"; rank 1) and a trailing small l/r after capitals ("ASISl";
//       rank 1);
//     - always the literal reading, no side and every word (rank 0 when it is
//       the only reading, 1 beside glued-letter readings, 2 beside side words);
//     - a prefix word, one small letter other than l/r ("pSacrum",
//       "pRightASI") or a numbered subject or skeleton name of three or more
//       characters ("Skeleton1_WaistLFront", "Bip01 L Thigh"): also the
//       readings of the other words, two ranks lower.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace md::body {

enum class Side { None, Left, Right };

struct LabelReading {
  Side side = Side::None;
  std::string core;  // lower-case words without separators: "asis", "upleg"
  int rank = 0;      // 0 most certain

  bool sameAs(const LabelReading& o) const { return side == o.side && core == o.core; }
};

// The words of a label (rule 1 and 2), lower case.
std::vector<std::string> labelWords(std::string_view label);

// Every reading of a label (rule 3), most certain first; empty for a label
// without letters or digits.
std::vector<LabelReading> labelReadings(std::string_view label);

// The side a label names when its readings agree on one at rank 0 or 1
// (Side::None otherwise): "LASI", "L.Knee", "Hand_L" are left.
Side labelSide(std::string_view label);

const char* sideName(Side s);  // "left", "right", "" for None

// Left/right pairs among names: a name whose side labelSide() gives pairs with
// the first name of the other side whose words (its most certain reading on
// that side) are the same ("LeftArm"/"RightArm", "L_Elbow"/"R_Elbow").
// Indices into `names`, (left, right).
std::vector<std::pair<size_t, size_t>> sidePairs(const std::vector<std::string>& names);

}  // namespace md::body
