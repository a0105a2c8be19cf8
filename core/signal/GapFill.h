// Gap filling. Short gaps (up to GapFillOptions::max_gap_s) between measured
// samples are bridged by a cubic spline through the measured samples around the
// gap; what remains (longer gaps, gaps at the start or end of the take) is
// estimated from rigid marker groups; anything else stays a gap and is reported.
#pragma once

#include "io/Take.h"
#include "signal/Options.h"
#include "signal/Ranges.h"

#include <cstdint>
#include <vector>

namespace md::signal {

// Marker-index lists of markers that move (nearly) rigidly together, e.g. the four waist
// markers. Groups may overlap; a group of more than 64 markers uses only its first 64.
using RigidGroups = std::vector<std::vector<int>>;

enum class FillMethod { Spline, RigidBody };

struct FilledGap {
  int marker = 0;
  FrameRange frames;
  FillMethod method = FillMethod::Spline;
};

struct GapFillReport {
  std::vector<FilledGap> filled;      // maximal runs filled by one method
  std::vector<MarkerRange> unfilled;  // maximal runs still missing afterwards
  Validity filled_mask;               // frames x markers, true where a sample was filled
  int64_t filledSamples() const;
  int64_t unfilledSamples() const;
};

// Fills gaps of every marker in place: filled samples get positions and become valid, and
// are flagged in filled_mask.
//  * Spline: a gap of at most floor(max_gap_s * rate) samples with measured samples on both
//    sides is bridged by a cubic spline (options.spline_end, not-a-knot by default) through
//    up to spline_support measured samples on each side, taken from the two runs bordering
//    the gap, with frame number as the spline parameter.
//  * Rigid body (options.rigid_body): for each still-missing frame f of marker m, each group
//    holding m with at least three other markers measured at f (not collinear) gives an
//    estimate: the rigid motion (fitRigid) of those donors from a reference frame, where m
//    and all of them were measured, to f, applied to m. References are the nearest such
//    frames before and after the gap; with both, the two estimates are blended linearly in
//    time so the fill meets the measured track at both ends. The group with the most donors
//    wins. Only measured samples (never filled ones) serve as donors or references.
GapFillReport fillGaps(Take& take, const GapFillOptions& options = {},
                       const RigidGroups& groups = {});
GapFillReport fillGaps(Positions& positions, Validity& valid, double rate_hz,
                       const GapFillOptions& options = {}, const RigidGroups& groups = {});

}  // namespace md::signal
