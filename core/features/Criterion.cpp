#include "features/Criterion.h"

#include <stdexcept>
#include <string>

namespace md::features {

namespace {
constexpr std::pair<Criterion, std::string_view> kNames[] = {
    {Criterion::Distance, "distance"}, {Criterion::DistanceVariance, "distance-variance"},
    {Criterion::Velocity, "velocity"}, {Criterion::Acceleration, "acceleration"},
    {Criterion::Angle, "angle"},       {Criterion::AngleVariance, "angle-variance"},
    {Criterion::Combined, "combined"}, {Criterion::Auto, "auto"},
};
}  // namespace

std::string_view criterionName(Criterion c) {
  for (const auto& [k, n] : kNames)
    if (k == c) return n;
  return "?";
}

std::optional<Criterion> tryParseCriterion(std::string_view name) {
  for (const auto& [k, n] : kNames)
    if (n == name) return k;
  return std::nullopt;
}

Criterion parseCriterion(std::string_view name) {
  if (auto c = tryParseCriterion(name)) return *c;
  std::string valid;
  for (const auto& [k, n] : kNames) valid += (valid.empty() ? "" : ", ") + std::string(n);
  throw std::invalid_argument("unknown criterion '" + std::string(name) + "' (valid: " + valid +
                              ")");
}

bool usesJoints(Criterion c) { return c == Criterion::Angle || c == Criterion::AngleVariance; }

bool isVariance(Criterion c) {
  return c == Criterion::DistanceVariance || c == Criterion::AngleVariance;
}

Criterion baseQuantity(Criterion c) {
  switch (c) {
    case Criterion::DistanceVariance:
      return Criterion::Distance;
    case Criterion::AngleVariance:
      return Criterion::Angle;
    default:
      return c;
  }
}

std::vector<CombinedTerm> defaultCombinedTerms() {
  return {{Criterion::Distance, 1.0},
          {Criterion::Velocity, 1.0},
          {Criterion::Acceleration, 1.0},
          {Criterion::Angle, 1.0}};
}

}  // namespace md::features
