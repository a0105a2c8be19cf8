// The cleaning stage in one call: spike removal -> gap filling -> zero-phase
// low-pass -> derivatives, each step on every marker before the next, and a
// report of what each step did.
#pragma once

#include "io/Take.h"
#include "signal/Derivatives.h"
#include "signal/GapFill.h"
#include "signal/LowPass.h"
#include "signal/Options.h"
#include "signal/Spikes.h"

#include <optional>
#include <string>
#include <vector>

namespace md::signal {

struct CleanReport {
  SpikeReport spikes;
  GapFillReport gaps;
  FilterReport filter;
  std::optional<Kinematics> kinematics;  // of the cleaned positions, when options.derivatives

  // Per-marker counts for tables in the CLI and GUI.
  struct MarkerSummary {
    int64_t spikes_removed = 0;
    int gaps_filled = 0;  // filled runs (a gap filled partly by each method counts twice)
    int64_t samples_filled = 0;
    int gaps_unfilled = 0;
    int64_t samples_unfilled = 0;
  };
  std::vector<MarkerSummary> perMarker() const;

  // A short human-readable account, naming markers with the take's names.
  std::string summary(const Take& take) const;
};

// Cleans `take` in place. Filled samples become valid (report.gaps.filled_mask tells them
// apart); removed spikes and unfillable gaps stay invalid (NaN). `groups` are the rigid
// marker groups for filling long gaps (marker indices into take).
CleanReport clean(Take& take, const CleanOptions& options = {}, const RigidGroups& groups = {});

}  // namespace md::signal
