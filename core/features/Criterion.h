// The local-distance criteria of method.md between reference frame i and
// target frame j, over a set of attention markers (or joints), and the options
// that choose one. Every default a program uses lives here, once.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace md::features {

enum class Criterion {
  Distance,          // sum_m |p_R,m(i) - p_T,m(j)|                     (mm)
  DistanceVariance,  // population variance over m of |p_R,m(i) - p_T,m(j)|
  Velocity,          // sum_m | |v_R,m(i)| - |v_T,m(j)| |                (mm/s)
  Acceleration,      // sum_m | |a_R,m(i)| - |a_T,m(j)| |                (mm/s^2)
  Angle,             // sum_m | theta_R,m(i) - theta_T,m(j) |            (degrees)
  AngleVariance,     // population variance over m of | theta_R - theta_T |
  Combined,          // weighted sum of the above, each divided by its CriterionScales scale
  // Chosen from the data by analysis/AutoCriterion.h (the expert's own
  // labelled repeats) and replaced by a base criterion and n before any cost
  // is computed; never reaches features.
  Auto,
};

inline constexpr Criterion kBaseCriteria[] = {Criterion::Distance, Criterion::DistanceVariance,
                                              Criterion::Velocity, Criterion::Acceleration,
                                              Criterion::Angle,    Criterion::AngleVariance};

// "distance", "distance-variance", "velocity", "acceleration", "angle",
// "angle-variance", "combined".
std::string_view criterionName(Criterion c);
std::optional<Criterion> tryParseCriterion(std::string_view name);
// Throws std::invalid_argument listing the valid names.
Criterion parseCriterion(std::string_view name);

// Joint angles (Angle, AngleVariance) attend to joints; the others to markers.
bool usesJoints(Criterion c);
// Variance over the attention set instead of a sum.
bool isVariance(Criterion c);
// The per-marker quantity a criterion sums or takes the variance of:
// DistanceVariance -> Distance, AngleVariance -> Angle, others unchanged.
Criterion baseQuantity(Criterion c);

struct CombinedTerm {
  Criterion criterion;
  double weight = 1.0;
};

// Criterion::Combined's default terms: distance, velocity, acceleration and
// angle, weight 1 each. Out of line: GCC 12 at -O1 took the inlined copy of
// an initializer list for a use of an uninitialised value.
std::vector<CombinedTerm> defaultCombinedTerms();

struct CriterionOptions {
  // Program default: the independent baseline's best on the Cha-cha pool
  // (method.md: acceleration, n = 8). The lead may change it here.
  Criterion criterion = Criterion::Acceleration;
  int markers = 8;  // n of "n-dimensional DP matching": attention markers (or joints)
  // An explicit attention list by name (marker clean names, or joint names for
  // angle criteria); empty: the ranking of the reference segment (Attention.h).
  std::vector<std::string> attention;
  // Terms of Criterion::Combined.
  std::vector<CombinedTerm> combined = defaultCombinedTerms();
};

}  // namespace md::features
