#include "match/StepPattern.h"

#include <stdexcept>
#include <string>

namespace md::match {

std::string_view toString(StepPattern p) {
  switch (p) {
    case StepPattern::Symmetric2:
      return "symmetric2";
    case StepPattern::Symmetric1:
      return "symmetric1";
    case StepPattern::Asymmetric:
      return "asymmetric";
  }
  return "?";
}

StepPattern parseStepPattern(std::string_view s) {
  if (s == "symmetric2") return StepPattern::Symmetric2;
  if (s == "symmetric1") return StepPattern::Symmetric1;
  if (s == "asymmetric") return StepPattern::Asymmetric;
  throw std::invalid_argument("unknown step pattern: " + std::string(s));
}

double normaliser(StepPattern p, Eigen::Index n, Eigen::Index m) {
  return p == StepPattern::Asymmetric ? static_cast<double>(n) : static_cast<double>(n + m);
}

double startWeight(StepPattern p) { return p == StepPattern::Symmetric2 ? 2.0 : 1.0; }

}  // namespace md::match
