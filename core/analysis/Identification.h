// Identification experiments (the paper's table, reproducible): every
// reference segment is ranked against every target segment by DTW cost under
// a criterion; the ranking is scored by IdentificationScore. A reference
// segment that is also a target (same file and frames) is left out of its own
// ranking, so "each clip against all others" is one call with the same takes
// on both sides.
#pragma once

#include "analysis/IdentificationScore.h"
#include "analysis/MatchSettings.h"
#include "analysis/MirrorDecision.h"
#include "analysis/PreparedTake.h"
#include "features/Criterion.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace md::analysis {

// Progress and cancellation for long runs. progress(done, total) is called
// from worker threads, never concurrently; cancel is polled between pairs and
// inside every DTW, so a raised flag stops the run within milliseconds.
struct RunControl {
  std::function<void(size_t done, size_t total)> progress;
  const std::atomic<bool>* cancel = nullptr;
  unsigned threads = 0;  // 0: all cores
};

struct SegmentId {
  std::string file;  // as given
  std::string label;
  int64_t start = 0, end = 0;
};

struct RankedSegment {
  SegmentId segment;
  double cost = 0.0;  // normalised DTW cost
};

struct ReferenceRanking {
  SegmentId reference;
  std::vector<std::string> attention;  // the attention markers (or joints) it used
  std::vector<RankedSegment> targets;  // ascending cost
};

// A take-level mirroring decision (MirrorChoice::PerTakePair), by file.
struct MirrorDecisionReport {
  std::string reference_file, target_file;
  bool reflected = false;
};

struct IdentifyResult {
  features::Criterion criterion = features::Criterion::Distance;
  int markers = 0;
  IdentificationScore score;
  std::vector<MirrorDecisionReport> mirror_decisions;  // PerTakePair only
  std::vector<ReferenceRanking> ranking;
  // Criterion::Auto: what was chosen and why (AutoCriterion.h); criterion and
  // markers above are the chosen ones.
  std::string choice;
  bool cancelled = false;
};

struct SweepRow {
  features::Criterion criterion = features::Criterion::Distance;
  int markers = 0;
  IdentificationScore score;
};

struct SweepResult {
  std::vector<SweepRow> rows;
  // Mirror::Either: the same rows scored as recorded (computed on the way).
  std::vector<SweepRow> recorded_rows;
  bool cancelled = false;
};

// Labels to leave out of an experiment (e.g. the C-0 intro clips), applied to
// references and targets alike.
struct SegmentFilter {
  std::vector<std::string> skip_labels;
  bool accepts(const std::string& label) const;
};

IdentifyResult identify(const std::vector<PreparedTake>& references,
                        const std::vector<PreparedTake>& targets, const MatchSettings& settings,
                        const SegmentFilter& filter = {}, const RunControl& control = {});

// Every criterion of `criteria` x n = 1..max_markers (variance criteria from
// n = 2, since with one marker their cost is identically 0). The nested top-n
// attention lists let each pair's per-marker costs be computed once and
// accumulated over n. `only_markers` (if not empty): just these n.
SweepResult sweep(const std::vector<PreparedTake>& references,
                  const std::vector<PreparedTake>& targets, const MatchSettings& settings,
                  const std::vector<features::Criterion>& criteria, int max_markers,
                  const SegmentFilter& filter = {}, const RunControl& control = {},
                  const std::vector<int>& only_markers = {});

}  // namespace md::analysis
