// A take made ready for matching: read, its marker set recognised, cleaned
// (spikes, gaps, low-pass) and, if asked, mirrored or resampled; with its
// segments. Preparing once per take keeps every later comparison cheap.
#pragma once

#include "analysis/MatchSettings.h"
#include "body/BodyModel.h"
#include "body/MarkerSet.h"
#include "io/Take.h"
#include "segment/Segment.h"
#include "signal/Clean.h"

#include <filesystem>
#include <optional>
#include <vector>

namespace md::analysis {

struct PreparedTake {
  std::filesystem::path file;  // as given (used in reports)
  Take take;                   // cleaned, in mm, z-up
  body::BodyModel model;
  std::string set_name;
  signal::CleanReport cleaning;
  std::vector<Segment> segments;
};

// Where the marker-set definitions live: $MOTIONDIFF_MARKERSETS, else
// <exe>/../share/motiondiff/markersets when installed, else the source tree's.
std::filesystem::path markerSetDirectory();
// The definitions of markerSetDirectory(), loaded once per process.
const std::vector<body::MarkerSet>& builtinMarkerSets();

// Throws std::runtime_error (or md::ReadError) naming the take and the problem.
PreparedTake prepareTake(Take take, const MatchSettings& settings,
                         const std::vector<body::MarkerSet>& sets = builtinMarkerSets());

// The same take reflected left<->right (body/Mirror.h), segments kept.
PreparedTake mirroredCopy(const PreparedTake& p);

// Reads `file` (any supported format) and, when given, its segment file.
PreparedTake loadPreparedTake(const std::filesystem::path& file,
                              const std::optional<std::filesystem::path>& segments,
                              const MatchSettings& settings,
                              const std::vector<body::MarkerSet>& sets = builtinMarkerSets());

}  // namespace md::analysis
