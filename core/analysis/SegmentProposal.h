// Proposing the segments of a take: labelled from a reference take's figures
// (the expert's marked figures carried to the novice's untrimmed take, all at
// once), or cut from the motion alone and named by group (A, B, ...). Proposals
// are what the coach corrects on the timeline before matching; the method and
// its measured quality are in docs/segmentation.md.
#pragma once

#include "analysis/MatchSettings.h"
#include "analysis/PreparedTake.h"
#include "segment/BeatGrid.h"
#include "segment/Segment.h"

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace md::analysis {

struct ProposalControl {
  const std::atomic<bool>* cancel = nullptr;  // polled between steps and inside the DTW
  // Fraction done in [0, 1], rising; called from worker threads too, one call
  // at a time (a GUI posts it to its own thread).
  std::function<void(double done)> progress;
  unsigned threads = 0;  // 0: all cores
};

struct Proposal {
  Segment segment;  // stored frames, end inclusive; label: a reference label or a group name
  // Labelled: 1 - cost / the figure's acceptance cost, in [0, 1] (1: a perfect
  // match). Automatic: the mean strength of its two cuts, in (0, 1].
  double score = 0;
  // Labelled: normalised DTW cost against the reference figure. Automatic:
  // the mean DTW cost to the other members of its group (0 when alone).
  double cost = 0;
  int figure = -1;        // index into the reference figures (automatic: the group)
  bool mirrored = false;  // the take was searched reflected left<->right
};

struct LabelOptions {
  // Spotting: every figure found everywhere by subsequence DTW, the best
  // non-overlapping set chosen (weighted interval scheduling). Routine: the
  // reference routine (first figure to last) aligned with the target as a
  // whole and each figure's ends carried through the path (same order only).
  enum class Method { Spotting, Routine };
  Method method = Method::Spotting;
  // Boundaries refined at the full rate by a local subsequence DTW of the
  // figure (Dtw), moved to the nearest whole-body speed minimum (SpeedMinimum),
  // or left at the coarse search's frames (None).
  enum class Refine { Dtw, SpeedMinimum, None };
  Refine refine = Refine::Dtw;
  std::size_t max_segments = 0;            // 0: no limit
  std::optional<segment::BeatGrid> beats;  // boundaries snapped to beats when given
};

// The target's proposed segments in time order, non-overlapping, each with the
// label of the reference figure it matches. Reference and target must have one
// frame rate (loadPreparedTake resamples to settings.common_rate_hz). Throws
// std::invalid_argument for no figures, a figure outside the reference, an
// empty target or different rates; match::Cancelled when cancelled.
std::vector<Proposal> labelFromReference(const PreparedTake& reference,
                                         const std::vector<Segment>& figures,
                                         const PreparedTake& target, const MatchSettings& settings,
                                         const LabelOptions& options = {},
                                         const ProposalControl& control = {});

struct AutoCutOptions {
  std::size_t max_segments = 0;            // 0: no limit
  std::optional<segment::BeatGrid> beats;  // boundaries snapped to beats, lengths in beats
};

// The take cut where its motion changes (self-similarity novelty, placed at a
// whole-body speed minimum), still stretches left out, similar segments named
// alike (A, B, ...). Throws std::invalid_argument for an empty take or one
// without a rate; match::Cancelled when cancelled.
std::vector<Proposal> cutAutomatically(const PreparedTake& take, const MatchSettings& settings,
                                       const AutoCutOptions& options = {},
                                       const ProposalControl& control = {});

// The proposals as plain segments (for segment files and for matching).
std::vector<Segment> segmentsOf(const std::vector<Proposal>& proposals);

}  // namespace md::analysis
