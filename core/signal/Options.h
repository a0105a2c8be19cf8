// Settings of the cleaning stage. Every default lives here, once, so the CLI,
// the GUI and project files all mean the same thing by "default cleaning".
#pragma once

namespace md::signal {

// How a cubic spline behaves at its first and last knot.
enum class SplineEnd {
  NotAKnot,  // third derivative continuous at the second and second-last knot (reproduces cubics)
  Natural,   // zero second derivative at both ends
};

// Samples reached faster than this from the trusted track become gaps.
struct SpikeOptions {
  bool enabled = true;
  double max_speed_mm_s = 20000.0;  // 20 m/s: faster than any body marker in dance
};

// Short gaps: cubic spline; longer (or open-ended) gaps: rigid-body estimate from a marker group.
struct GapFillOptions {
  bool enabled = true;
  double max_gap_s = 0.2;  // longest gap (missing samples / rate) bridged by the spline
  SplineEnd spline_end = SplineEnd::NotAKnot;
  int spline_support = 4;  // measured samples used on each side of a gap
  bool rigid_body = true;  // use the rigid groups for gaps the spline may not bridge
  // Gaps at least this long try the rigid-body estimate before the spline
  // (measured: docs/gapfill-evaluation.md); >= max_gap_s: spline first always.
  double rigid_from_s = 0.1;
};

// Zero-phase (forward-backward) Butterworth low-pass, as scipy.signal.filtfilt.
struct FilterOptions {
  bool enabled = true;
  int order = 2;                   // per pass; the double pass doubles the effective order
  double cutoff_hz = 6.0;          // of each pass, unless winter_correction is set
  bool winter_correction = false;  // make the double pass -3 dB at cutoff_hz (see Butterworth.h)
  int min_run_samples = 3;         // valid runs shorter than this are left unfiltered and reported
};

// The whole cleaning stage: spikes -> gaps -> low-pass -> derivatives.
struct CleanOptions {
  SpikeOptions spikes;
  GapFillOptions gaps;
  FilterOptions filter;
  bool derivatives = true;  // compute velocity and acceleration of the cleaned positions
};

}  // namespace md::signal
