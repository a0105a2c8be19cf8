#include "SegmentArg.h"

#include "Args.h"

#include "analysis/Alignment.h"
#include "segment/SegmentFile.h"

namespace md::cli {

Segment resolveSegment(const analysis::PreparedTake& t, const std::string& spec) {
  if (spec.empty()) return analysis::wholeTake(t);
  if (spec.find("..") != std::string::npos) {
    try {
      return segment::parseRange(spec);
    } catch (const std::invalid_argument& e) {
      throw ArgError(e.what());
    }
  }
  // LABEL#k: the k-th segment with that label (labels repeat in a take).
  std::string label = spec;
  long nth = 1;
  if (const auto hash = spec.rfind('#'); hash != std::string::npos && hash + 1 < spec.size()) {
    const std::string digits = spec.substr(hash + 1);
    if (digits.find_first_not_of("0123456789") == std::string::npos) {
      nth = std::stol(digits);
      label = spec.substr(0, hash);
    }
  }
  long seen = 0;
  for (const Segment& s : t.segments)
    if (s.label == label && ++seen == nth) return s;
  if (seen > 0)
    throw ArgError("the segment file of " + t.file.string() + " has " + std::to_string(seen) +
                   " segment(s) labelled '" + label + "', not " + std::to_string(nth));
  throw ArgError("no segment labelled '" + spec + "' in the segment file of " + t.file.string());
}

}  // namespace md::cli
