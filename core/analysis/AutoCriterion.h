// `--criterion auto`: the criterion, n and mirroring chosen from the data in
// front of the program, never from the target's labels. Which criterion finds
// a motion best changes from dance to dance (posture for one dancer repeating
// a routine, dynamics on the Cha-cha pool, joint angles for everyday motions;
// docs/evaluation.md), so it is calibrated on the expert's own labelled
// repeats: every reference motion that has a same-label partner among the
// reference motions is ranked against the other reference motions
// (leave-one-out, as identify() ranks a pool), for each candidate setting; the
// setting that identifies the expert's own repeats best is used for the
// targets. Ties keep the program's fixed default, then the earlier candidate.
// Without two repeated reference motions nothing can be learnt: the fixed
// default applies and the reason says so.
#pragma once

#include "analysis/Identification.h"
#include "analysis/MatchSettings.h"
#include "analysis/PreparedTake.h"
#include "features/Criterion.h"

#include <string>
#include <vector>

namespace md::analysis {

struct AutoCandidate {
  features::Criterion criterion = features::Criterion::Acceleration;
  int markers = 8;
  MatchSettings::Mirror mirror = MatchSettings::Mirror::Either;
  IdentificationScore score;  // leave-one-out on the reference motions
};

struct AutoChoice {
  features::Criterion criterion = features::Criterion::Acceleration;
  int markers = 8;
  MatchSettings::Mirror mirror = MatchSettings::Mirror::Either;
  bool calibrated = false;  // false: too few repeats, the fixed default applies
  int repeats = 0;          // reference motions with a same-label partner
  int figures = 0;          // labels among them
  double rate = 0.0;        // the chosen setting's leave-one-out rate (calibrated only)
  std::vector<AutoCandidate> candidates;  // every setting tried, in trial order
  // "auto: angle n=8, as recorded, chosen from 40 repeated reference motions
  // of 10 figures (leave-one-out 95.0 %; fixed default 93.3 %)".
  std::string reason;
};

// The candidate criteria and n tried, in this order after the fixed default
// (a spread of n, not tuned per data set; angle criteria stop at the joints
// the body has).
const std::vector<features::Criterion>& autoCriteria();
const std::vector<int>& autoMarkerCounts();

// `references` with their segments (labels) as given; `settings` the run's
// (its criterion may be Auto). Mirroring is a candidate too when
// settings.mirror is Either and there are two reference takes or more: as
// recorded against the settings' choice (within one take nothing is reflected,
// so one take cannot tell).
AutoChoice chooseAuto(const std::vector<PreparedTake>& references, const MatchSettings& settings,
                      const SegmentFilter& filter = {}, const RunControl& control = {});

// `settings` with the choice applied (criterion, n, mirror; attention list kept).
MatchSettings applyAuto(MatchSettings settings, const AutoChoice& choice);

// For stages that have no reference motions to learn from (segment proposal,
// searching a motion): Auto becomes the fixed default criterion and n.
MatchSettings withoutAuto(MatchSettings settings);

}  // namespace md::analysis
