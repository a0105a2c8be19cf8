#include "SegmentArg.h"

#include "Args.h"

#include "analysis/Alignment.h"
#include "segment/SegmentFile.h"

#include <algorithm>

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
  auto it = std::find_if(t.segments.begin(), t.segments.end(),
                         [&](const Segment& s) { return s.label == spec; });
  if (it == t.segments.end())
    throw ArgError("no segment labelled '" + spec + "' in the segment file of " + t.file.string());
  return *it;
}

}  // namespace md::cli
