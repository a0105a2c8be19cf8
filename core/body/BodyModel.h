// A marker set bound to one take: every name of the definition turned into the
// take's marker indices, so the per-frame work (waist frame, angles, mirroring,
// features) never looks a name up again. Also chooses which set fits a take.
#pragma once

#include "body/LabelMatch.h"
#include "body/MarkerSet.h"
#include "io/Take.h"

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace md::body {

// The waist points resolved for one WaistKind (unused roles empty).
struct WaistPoints {
  WaistKind kind = WaistKind::Four;
  BodyPoint right_front, left_front, right_back, left_back;  // Four (Sacral: backs = sacral)
  BodyPoint left_hip, right_hip, root, up;                   // Hips
  // Cloud (TakeFrame.h): the markers and their template positions in the
  // body frame (one row each, NaN where the marker was not tracked).
  std::vector<int> cloud;
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> cloud_template;
  std::vector<int> markers() const;  // take indices it uses
};

struct Joint {
  std::string name;
  BodyPoint a, b, c;  // angle at b between b->a and b->c
  // Its points by landmark ("0.5 LASI + 0.5 LPSI / LKNE / LANK"): two takes
  // compare a joint only when its definition is the same in both.
  std::string definition;
};

struct BodyModel {
  std::string set_name;
  std::filesystem::path set_file;
  int take_markers = 0;  // Take::markerCount() of the take it was bound to

  // The set's markers the take has, in the set's order: the markers features
  // and attention work on (model outputs a file may store, such as Plug-in
  // Gait's "LHipAngles", are left out). display[k] names markers[k];
  // landmarks[k] is the landmark it marks, the name features carry so that
  // takes recorded with different sets compare like with like.
  std::vector<int> markers;
  std::vector<std::string> display;
  std::vector<std::string> landmarks;

  WaistPoints waist;
  // What the waist frame is made of, for the user: "waist frame from RASI,
  // LASI, SACR" or, without a pelvis, "body frame made from the take ...".
  std::string frame;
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
  // True when the frame is made from the take itself (no pelvis was found).
  bool takeFrame() const { return waist.kind == WaistKind::Cloud; }
};

// Binds `set` to `take` using the take's names (LabelMatch.h). Throws
// std::runtime_error naming the set, the take and the missing waist markers
// when no waist alternative can be built.
BodyModel bind(const MarkerSet& set, const Take& take);
BodyModel bind(const MarkerSet& set, const Take& take, const LabelMatch& match);
// The same without the waist: everything of the set the take has, the waist
// left empty (WaistPoints{}) when no alternative can be built.
BodyModel bindWithoutWaist(const MarkerSet& set, const Take& take, const LabelMatch& match,
                           bool* waist_built = nullptr);

struct Recognition {
  int set_index = -1;  // into the sets given; -1 when no set was used
  int matched = 0;     // markers of the set found in the take
  int total = 0;       // markers the set declares
  BodyModel model;
  // How the body was found (FindBody.h): a set whose waist the take builds,
  // a skeleton's hierarchy, a set without its waist or no set at all (both:
  // a body frame made from the take).
  enum class Fit { Set, Skeleton, PartialSet, TakeOnly };
  Fit fit = Fit::Set;
};

// The set with the most markers present among those whose waist the take can
// build (ties: most found by their exact names, then the set declaring fewer
// markers, i.e. the one the take explains more fully, then first in `sets`); each
// subject of a take holding several (stored labels "Human1:...",
// "Human2:...") is tried on its own. Throws std::runtime_error when none
// fits, naming for each set the waist markers the take lacks.
Recognition recognise(const std::vector<MarkerSet>& sets, const Take& take);

// Height of the head above the feet along lab z (median over frames of the mean
// head z minus mean feet z), NaN without head or feet markers. Negative or small
// means the take is not z-up (or is upside down): a check after io's axis handling.
double headAboveFeet(const Take& take, const BodyModel& model);

// The order recognise() ranks candidates in: true when the first is the better fit.
bool betterFit(int matched, int exact, int total, int best_matched, int best_exact, int best_total);

// The description BodyModel::frame holds for a waist the take builds.
std::string describeWaist(const WaistPoints& w, const Take& take);

}  // namespace md::body
