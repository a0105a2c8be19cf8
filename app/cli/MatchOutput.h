// Loading the takes of a matching command and writing its results (text
// tables and JSON), shared by identify, sweep, align and merge.
#pragma once

#include "MatchArgs.h"

#include "analysis/Identification.h"
#include "io/Json.h"

#include <ostream>
#include <string>
#include <vector>

namespace md::cli {

std::vector<analysis::PreparedTake> loadTakes(const std::vector<TakeArg>& takes,
                                              const analysis::MatchSettings& settings,
                                              bool needSegments);

// On stderr: how a take's body was found (PreparedTake::notes); loadTakes
// reports every take it loads.
void reportBody(const analysis::PreparedTake& take);
// Takes recorded with different marker sets compare on the landmarks all of
// them have (analysis::keepCommonLandmarks); what is left out goes to stderr.
void compareLikeWithLike(const std::vector<analysis::PreparedTake*>& takes);
void compareLikeWithLike(std::vector<analysis::PreparedTake>& references,
                         std::vector<analysis::PreparedTake>& targets);

// identify and sweep: parses `argv` with the matching options plus --reference,
// --reference-segments, --target, --target-segments and `extra` valued options.
struct ExperimentArgs {
  Args args;
  std::vector<TakeArg> references, targets;
};
ExperimentArgs parseExperimentArgs(const std::vector<std::string>& argv,
                                   const std::vector<std::string>& extra = {});

json::Value segmentJson(const analysis::SegmentId& s);
json::Value scoreJson(const analysis::IdentificationScore& s);
std::string percent(double v);

// identify's results, also what merge writes for many identify outputs: the
// JSON object (`markers`: the attention count to report) and the text table
// (each reference's five cheapest targets, then the scores).
json::Value identifyJson(const analysis::IdentifyResult& res, int markers);
void printIdentify(std::ostream& os, const analysis::IdentifyResult& res);

}  // namespace md::cli
