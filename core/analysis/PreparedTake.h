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
  std::string set_name;  // the marker set used; empty when none fitted (take_frame)
  signal::CleanReport cleaning;
  std::vector<Segment> segments;
  // What the waist frame is made of (model.frame), and whether it was made
  // from the take itself because no pelvis was found: the GUI and the CLI say so.
  std::string body_frame;
  bool take_frame = false;
  // Lines for the user about how the body was found: a marker-set file that
  // could not be used, a set used without its waist, the take-derived frame.
  std::vector<std::string> notes;
};

// Where the marker-set definitions live: $MOTIONDIFF_MARKERSETS, else
// <exe>/../share/motiondiff/markersets when installed, else the source tree's.
std::filesystem::path markerSetDirectory();
// The definitions of markerSetDirectory(), loaded once per process.
const std::vector<body::MarkerSet>& builtinMarkerSets();

// Throws std::runtime_error (or md::ReadError) naming the take and the problem.
// The body: settings.marker_set_file when its waist fits the take, else the
// best of `sets` (body::findBody: never refuses a take with tracked markers
// unless settings.take_frame_fallback is off).
PreparedTake prepareTake(Take take, const MatchSettings& settings,
                         const std::vector<body::MarkerSet>& sets = builtinMarkerSets());

// Expert and novice with different marker sets: keeps in every take's model
// the landmarks and joints all of them have (body/CommonLandmarks.h) and
// returns one line per take and reason for what was left out (empty when the
// takes share their markers). Takes listed twice count once.
std::vector<std::string> keepCommonLandmarks(const std::vector<PreparedTake*>& takes);

// The same take reflected left<->right (body/Mirror.h), segments kept.
PreparedTake mirroredCopy(const PreparedTake& p);

// Reads `file` (any supported format) and, when given, its segment file.
PreparedTake loadPreparedTake(const std::filesystem::path& file,
                              const std::optional<std::filesystem::path>& segments,
                              const MatchSettings& settings,
                              const std::vector<body::MarkerSet>& sets = builtinMarkerSets());

}  // namespace md::analysis
