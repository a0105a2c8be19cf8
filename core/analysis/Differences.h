// Where the novice differs from the expert along an alignment: for every path
// point and every marker of the target as displayed, the distance (mm) between
// it and the same landmark of the reference, both in their waist frames
// (body::toWaistFrame: position and heading in the lab drop out).
//
// Mirrored pairs follow one rule, stated wherever a name is shown: the
// novice's left is compared with the expert's right. A marker is always named
// by the novice's own side (it is the novice's marker that is coloured), and
// `compared_with` says which of the expert's markers it was held against.
#pragma once

#include "analysis/Alignment.h"
#include "analysis/DifferenceTable.h"
#include "analysis/PreparedTake.h"

#include <cstddef>
#include <string>
#include <vector>

namespace md::analysis {

struct Differences {
  int markers = 0;                         // markers of the displayed target take
  std::vector<float> mm;                   // path points x markers, row-major; NaN: not compared
  std::vector<std::string> names;          // display name per target marker ("left elbow")
  std::vector<std::string> labels;         // the target take's label per marker ("LELB")
  std::vector<std::string> compared_with;  // the reference label held against it ("" if none)
  bool mirrored = false;                   // the novice was reflected left<->right
  double scale_mm = 200.0;  // top of the colour scale: the 95th percentile, rounded up

  size_t points() const { return markers > 0 ? mm.size() / static_cast<size_t>(markers) : 0; }
  float at(size_t point, int marker) const {
    return mm[point * static_cast<size_t>(markers) + static_cast<size_t>(marker)];
  }
  struct Entry {
    int marker = -1;
    double mm = 0.0;
  };
  // The `n` largest differences at `point`, largest first.
  std::vector<Entry> top(size_t point, int n) const;
  double mean(size_t point) const;
};

// One marker's difference over the whole path.
struct MarkerDifference {
  int marker = -1;      // index into Differences::names
  double mean_mm = 0;   // mean over the path points where it was compared
  double max_mm = 0;    // largest
  size_t compared = 0;  // path points where it was compared
};

// Markers compared at least once, by decreasing mean difference (ties: index
// order): "the markers that differ most", the same list in the GUI and the CLI.
std::vector<MarkerDifference> rankMarkers(const Differences& d);

// A marker's name for people: "left wrist (ulnar) [LWRB]", and in a mirrored
// pair "left wrist (ulnar) [LWRB, against the expert's RWRB]".
std::string markerTitle(const Differences& d, int marker);

// The difference table (DifferenceTable.h) of an alignment: one row per path
// point, one column per marker titled by markerTitle(), in mm.
DifferenceTable differenceTable(const Differences& d, const Alignment& alignment,
                                double reference_rate_hz);

// `target` is the take as displayed; `compared` is the version aligned (target
// itself, or mirroredCopy(target) when `mirrored`).
Differences computeDifferences(const PreparedTake& reference, const PreparedTake& target,
                               const PreparedTake& compared, bool mirrored,
                               const Alignment& alignment);

}  // namespace md::analysis
