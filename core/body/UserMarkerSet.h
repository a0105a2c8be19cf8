// The coach's own marker sets: made from a take's labels where no built-in set
// fits (the GUI's mapping dialog), saved as ordinary marker-set files in the
// user's config folder (the caller gives the folder: core knows no desktop
// paths) and offered again for the next take with those labels.
#pragma once

#include "body/MarkerSet.h"
#include "io/Take.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace md::body {

// What the coach chose for a take: its labels (clean names) with optional
// display names, the pelvis markers (four, or two front markers and a
// sacral one) and optional bones.
struct MarkerMapping {
  std::string name;                  // the set's name ("lab-upper-body")
  std::vector<std::string> labels;   // the take's clean names, in order
  std::vector<std::string> display;  // per label; empty: the label itself
  std::string right_front, left_front, right_back, left_back, sacral;
  bool one_sacral = false;  // the waist is right_front, left_front and sacral
  std::vector<std::pair<std::string, std::string>> bones;
};

// The marker set the mapping describes: every label a marker (landmark = the
// label); the waist from the four pelvis markers or, with `one_sacral`, the
// two front ones and the sacral one; bones as links; an angle at every marker
// that joins exactly two bones, named by its display name; left/right pairs
// from the labels' sides (Label.h). Throws MarkerSetError naming `origin`, the
// key and the label for a mapping the format refuses (no name, a pelvis or
// bone label that is not one of the labels, a label listed twice).
MarkerSet markerSetFromMapping(const MarkerMapping& m,
                               const std::filesystem::path& origin = "mapping");

// Saves `set` as `dir`/<name>.json (dir created when missing), written
// atomically; the name is reduced to letters, digits, '-' and '_'. Returns the file.
std::filesystem::path saveUserMarkerSet(const MarkerSet& set, const std::filesystem::path& dir);

// Every *.json of `dir` that loads; a file that does not is left out and its
// error (naming file, key and label) appended to `problems`. A missing folder
// holds no sets.
std::vector<MarkerSet> loadUserMarkerSets(const std::filesystem::path& dir,
                                          std::vector<std::string>* problems = nullptr);

// The user set made for a take with these labels: every marker it declares
// is a clean name of the take and its waist can be built; of several, the one
// declaring most markers. nullptr when none.
const MarkerSet* findUserMarkerSet(const std::vector<MarkerSet>& user_sets, const Take& take);

}  // namespace md::body
