#include "analysis/ValidateSettings.h"

#include "analysis/SettingNames.h"
#include "io/LengthUnit.h"

#include <cmath>
#include <sstream>

namespace md::analysis {

namespace {

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

void require(bool ok, const char* key, const std::string& problem) {
  if (!ok) throw SettingError(key, problem);
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

void validate(const MatchSettings& s) {
  const auto& c = s.criterion;
  require(c.markers >= 1, "criterion.markers",
          "the number of attention markers must be at least 1, not " + std::to_string(c.markers));
  for (const auto& name : c.attention)
    require(!name.empty(), "criterion.attention", "an attention marker has no name");
  if (c.criterion == features::Criterion::Combined) {
    require(!c.combined.empty(), "criterion.combined", "the combined criterion has no terms");
    bool positive = false;
    for (size_t k = 0; k < c.combined.size(); ++k) {
      const auto& t = c.combined[k];
      const std::string what(nameOf(t.criterion));
      require(t.criterion != features::Criterion::Combined, "criterion.combined",
              "the combined criterion cannot contain itself");
      require(t.criterion != features::Criterion::Auto, "criterion.combined",
              "the combined criterion's terms are fixed criteria, not auto");
      require(finite(t.weight) && t.weight >= 0, "criterion.combined",
              "the weight of " + what + " must be a number >= 0, not " + num(t.weight));
      for (size_t q = 0; q < k; ++q)
        require(c.combined[q].criterion != t.criterion, "criterion.combined",
                what + " is given twice");
      positive = positive || t.weight > 0;
    }
    require(positive, "criterion.combined", "at least one weight must be positive");
  }
  const auto& f = s.clean.filter;
  require(f.order >= 1 && f.order <= 12, "clean.filter.order",
          "the low-pass filter order must be 1..12, not " + std::to_string(f.order));
  require(finite(f.cutoff_hz) && f.cutoff_hz > 0, "clean.filter.cutoff_hz",
          "the low-pass cutoff must be a positive frequency, not " + num(f.cutoff_hz));
  require(f.min_run_samples >= 1, "clean.filter.min_run_samples",
          "the shortest filtered run must be at least 1 sample");
  require(finite(s.clean.spikes.max_speed_mm_s) && s.clean.spikes.max_speed_mm_s > 0,
          "clean.spikes.max_speed_mm_s",
          "the spike speed must be positive, not " + num(s.clean.spikes.max_speed_mm_s));
  const auto& g = s.clean.gaps;
  require(finite(g.max_gap_s) && g.max_gap_s >= 0, "clean.gaps.max_gap_s",
          "the longest spline-filled gap must not be negative, not " + num(g.max_gap_s));
  require(g.spline_support >= 1, "clean.gaps.spline_support",
          "the spline needs at least 1 sample on each side");
  require(finite(g.rigid_from_s) && g.rigid_from_s >= 0, "clean.gaps.rigid_from_s",
          "must not be negative");
  const auto& w = s.features.waist;
  require(w.up.allFinite() && w.up.norm() > 0, "features.waist.up",
          "the lab's up direction must not be zero");
  require(finite(s.features.standard_size_mm) && s.features.standard_size_mm >= 0,
          "features.standard_size_mm", "the standard body size must not be negative");
  require(finite(s.features.body_size_mm) && s.features.body_size_mm >= 0, "features.body_size_mm",
          "the body size must not be negative");
  require(
      finite(s.dtw.band_percent) && s.dtw.band_percent >= 0 && s.dtw.band_percent <= 100,
      "dtw.band_percent",
      "the band must be between 0 and 100 % of the longer motion, not " + num(s.dtw.band_percent));
  require(s.dtw.path_memory_limit > 0, "dtw.path_memory_limit", "must be positive");
  require(finite(s.whole_take_band_percent) && s.whole_take_band_percent >= 0 &&
              s.whole_take_band_percent <= 100,
          "whole_take_band_percent",
          "the whole-take band must be between 0 and 100 %, not " + num(s.whole_take_band_percent));
  require(finite(s.common_rate_hz) && s.common_rate_hz >= 0, "common_rate_hz",
          "the common frame rate must not be negative, not " + num(s.common_rate_hz));
  require(finite(s.read.bvh_unit_mm) && s.read.bvh_unit_mm > 0 &&
              s.read.bvh_unit_mm <= io::kMaxLengthUnitMm,
          "read.bvh_unit_mm",
          "the BVH unit must be a positive number of millimetres up to " +
              num(io::kMaxLengthUnitMm) + ", not " + num(s.read.bvh_unit_mm));
}

}  // namespace md::analysis
