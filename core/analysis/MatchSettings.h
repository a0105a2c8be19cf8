// Every setting of a match, in one structure with the program's defaults.
// The CLI, the GUI and project files all start from MatchSettings{} so
// "default" means one thing everywhere; each stage's own options keep their
// defaults in that stage's header.
#pragma once

#include "features/Criterion.h"
#include "features/SegmentFeatures.h"
#include "io/ReadOptions.h"
#include "match/DtwOptions.h"
#include "signal/Options.h"

#include <filesystem>

namespace md::analysis {

struct MatchSettings {
  io::ReadOptions read;               // what the files do not say: the BVH unit (io/ReadOptions.h)
  signal::CleanOptions clean;         // spikes -> gaps -> low-pass (signal/Options.h)
  features::FeatureOptions features;  // waist levelling, bridging, size normalisation
  features::CriterionOptions criterion;  // criterion, n, attention list (features/Criterion.h)
  match::DtwOptions dtw;                 // step pattern, band (match/DtwOptions.h)
  // Partner dances: leader and follower dance mirror images of one figure.
  // Off: compare as recorded; On: reflect every target left<->right;
  // Either: a target matches as recorded or reflected, whichever costs less.
  // Program default: Either, decided per take pair (below): label-free, and on
  // the Cha-cha pool it beats as-recorded on both measures (docs/evaluation.md).
  enum class Mirror { Off, On, Either };
  Mirror mirror = Mirror::Either;
  // With Mirror::Either, where "whichever costs less" is decided: per segment
  // pair, or once per (reference take, target take) pair from all of its
  // segments (analysis/MirrorDecision.h), since a dancer keeps one side
  // through a take.
  enum class MirrorChoice { PerSegment, PerTakePair };
  MirrorChoice mirror_choice = MirrorChoice::PerTakePair;
  // Takes at other rates are resampled to this one; 0: the first reference's rate.
  double common_rate_hz = 0.0;
  // Aligning two whole takes (no reference motion chosen): the DTW band's
  // half-width in percent (match/Band.h). Whole takes are long and their
  // tempo differs little, so a band keeps time and memory in proportion to
  // its area; 0: no band (N x M cells). dtw.band_percent applies to motions.
  double whole_take_band_percent = 10.0;
  // The body (docs/body.md): a marker-set file tried before the built-in sets
  // (--marker-set, or the user's own set for a take's labels); a file that
  // cannot be used leaves a note on the prepared take and the built-ins apply.
  std::filesystem::path marker_set_file;
  // A take no set fits: compared in a body frame made from the take itself
  // (body/FindBody.h) rather than refused.
  bool take_frame_fallback = true;
};

}  // namespace md::analysis
