// A marker set bound to one take: every name of the definition turned into the
// take's marker indices, so the per-frame work (waist frame, angles, mirroring,
// features) never looks a name up again. Also chooses which set fits a take.
#pragma once

#include "body/MarkerSet.h"
#include "io/Take.h"

#include <string>
#include <utility>
#include <vector>

namespace md::body {

// The waist points resolved for one WaistKind (unused roles empty).
struct WaistPoints {
  WaistKind kind = WaistKind::Four;
  BodyPoint right_front, left_front, right_back, left_back;  // Four (Sacral: backs = sacral)
  BodyPoint left_hip, right_hip, root, up;                   // Hips
  std::vector<int> markers() const;                          // take indices it uses
};

struct Joint {
  std::string name;
  BodyPoint a, b, c;  // angle at b between b->a and b->c
};

struct BodyModel {
  std::string set_name;
  std::filesystem::path set_file;
  int take_markers = 0;  // Take::markerCount() of the take it was bound to

  // The set's markers the take has, in the set's order: the markers features
  // and attention work on (model outputs a file may store, such as Plug-in
  // Gait's "LHipAngles", are left out). display[k] names markers[k].
  std::vector<int> markers;
  std::vector<std::string> display;

  WaistPoints waist;
  std::vector<std::pair<int, int>> links;
  std::vector<std::vector<int>> rigid_groups;  // groups with >= 3 markers present
  std::vector<Joint> joints;                   // angles whose three points resolve
  std::vector<std::pair<int, int>> lr_pairs;   // (left, right), both present
  std::vector<int> head, feet;
  std::vector<std::vector<BodyPoint>> size_chains;
  double standard_size_mm = 0.0;

  std::vector<std::string> missing;   // set markers the take lacks (first alternative's name)
  std::vector<std::string> warnings;  // dropped angles, groups, pairs

  // Index into `markers` of a take marker, -1 when it is not one of the set's.
  int featureIndex(int take_marker) const;
};

// Binds `set` to `take` using the take's clean names. Throws std::runtime_error
// naming the set, the take and the missing waist markers when no waist
// alternative can be built.
BodyModel bind(const MarkerSet& set, const Take& take);

struct Recognition {
  int set_index = -1;  // into the sets given
  int matched = 0;     // markers of the set found in the take
  int total = 0;       // markers the set declares
  BodyModel model;
};

// The set with the most markers present among those whose waist the take can
// build (ties: first in `sets`). Throws std::runtime_error when none fits,
// naming for each set the waist markers the take lacks.
Recognition recognise(const std::vector<MarkerSet>& sets, const Take& take);

// Height of the head above the feet along lab z (median over frames of the mean
// head z minus mean feet z), NaN without head or feet markers. Negative or small
// means the take is not z-up (or is upside down): a check after io's axis handling.
double headAboveFeet(const Take& take, const BodyModel& model);

}  // namespace md::body
