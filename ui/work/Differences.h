// Where the novice differs from the expert along an alignment: for every path
// point and every marker of the target as displayed, the distance (mm) between
// it and the same-named reference marker, both in their waist frames
// (body::toWaistFrame: position and heading in the lab drop out). With a
// mirrored match the target's marker is compared with the reference marker on
// the other side (its mirror partner), since that is the limb dancing it.
#pragma once

#include "analysis/Alignment.h"
#include "analysis/PreparedTake.h"

#include <string>
#include <vector>

namespace md::ui {

struct Differences {
  int markers = 0;                 // markers of the displayed target take
  std::vector<float> mm;           // path points x markers, row-major; NaN: not compared
  std::vector<std::string> names;  // display name per target marker ("left elbow")
  double scale_mm = 200.0;         // top of the colour scale: the 95th percentile, rounded up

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

// `target` is the take as displayed; `compared` is the version aligned (target
// itself, or analysis::mirroredCopy(target) when `mirrored`).
Differences computeDifferences(const analysis::PreparedTake& reference,
                               const analysis::PreparedTake& target,
                               const analysis::PreparedTake& compared, bool mirrored,
                               const analysis::Alignment& alignment);

}  // namespace md::ui
