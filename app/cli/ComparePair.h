// The pair `compare` and `report` compare, read the same way so both make the
// same analysis::compare call: the takes as REFERENCE TARGET (segment files
// by --reference-segments / --target-segments, else each take's sibling CSV)
// or as --reference A [--reference-segments CSV] --target B [--target-segments
// CSV]; the expert's motion by --segment LABEL|S..E (LABEL#2: the second with
// that label) or --whole; optionally --target-segment and --count.
#pragma once

#include "Args.h"

#include "analysis/Comparison.h"
#include "analysis/PreparedTake.h"

#include <memory>
#include <string>
#include <vector>

namespace md::cli {

// The options above (without "--"), to add to a command's own.
std::vector<std::string> pairValuedOptions();
std::vector<std::string> pairFlagOptions();
// Their usage lines.
std::string pairUsage();

struct ComparedPair {
  std::shared_ptr<analysis::PreparedTake> reference, target;
  analysis::ComparisonRequest request;  // borrows reference and target
};

// Reads both takes (their notes on stderr) and builds the request. Throws
// ArgError for bad arguments.
ComparedPair comparedPair(const Args& args, const analysis::MatchSettings& settings);

// analysis::compare, with its refusals of the arguments as ArgError.
analysis::Comparison runCompare(const analysis::ComparisonRequest& request);

}  // namespace md::cli
