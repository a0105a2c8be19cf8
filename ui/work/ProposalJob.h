// One "Label from expert" or "Cut automatically" of the GUI on a worker
// thread: analysis::labelFromReference / cutAutomatically, the calls
// `motiondiff-cli segment --like / --auto` makes, with the takes kept alive by
// shared pointers while the worker runs. No Qt widgets here.
#pragma once

#include "analysis/MatchSettings.h"
#include "analysis/SegmentProposal.h"
#include "model/Role.h"
#include "segment/Segment.h"

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace md::ui {

// What the coach chooses for a run (the options dialog).
struct ProposalOptions {
  double bpm = 0;                // the music's tempo; 0: boundaries not snapped to beats
  double first_beat_s = 0;       // the time of a beat in the take (with bpm)
  std::size_t max_segments = 0;  // 0: no limit
};

struct ProposalRequest {
  Role role = Role::Target;      // the track the proposals are for
  bool automatic = false;        // cut from the motion alone, else labelled from `reference`
  PreparedPtr take;              // the take cut
  PreparedPtr reference;         // the labelled take (not automatic)
  std::vector<Segment> figures;  // its figures as the coach has them now
  analysis::MatchSettings settings;
  ProposalOptions options;
};

struct ProposalResult {
  Role role = Role::Target;
  bool automatic = false;
  std::vector<analysis::Proposal> proposals;  // in time order
  double elapsed_ms = 0;
};

struct ProposalOutcome {
  std::shared_ptr<const ProposalResult> result;  // null when cancelled or failed
  bool cancelled = false;
  std::string error;
};

// Runs the request; `cancel` is polled by core, `progress` (a rising fraction
// in [0, 1]) is called from core's worker threads, one call at a time.
ProposalOutcome runProposal(const ProposalRequest& request, const std::atomic<bool>& cancel,
                            const std::function<void(double done)>& progress = {});

}  // namespace md::ui
