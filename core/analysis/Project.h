// A project file (.motiondiff, JSON): the two takes a coach compares, what the
// coach made on them (segments, notes), the match settings and the pair of
// motions shown, so a session can be closed and picked up again, in the GUI
// or with `motiondiff-cli project`.
#pragma once

#include "analysis/MatchSettings.h"
#include "io/Json.h"
#include "segment/Note.h"
#include "segment/Segment.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace md::analysis {

// The version this program writes; readProject refuses any other.
inline constexpr int kProjectVersion = 1;
inline constexpr const char* kProjectExtension = ".motiondiff";

struct ProjectTake {
  // Absolute after readProject. Written relative to the project file, so a
  // folder of project and takes can be moved or shared; the absolute path is
  // kept too, as a fallback when only the project moved.
  std::filesystem::path file;
  // nullopt: the take's own segment file (TAKE.csv beside it), if any.
  std::optional<std::vector<Segment>> segments;
  std::vector<Note> notes;
};

// The motions compared: a reference segment, and the target segment the coach
// picked from the ranking (nullopt: the best-ranked one). No reference
// segment: the whole takes.
struct ProjectPair {
  std::optional<Segment> reference;
  std::optional<Segment> target;
};

// Optional view state: where the cursor was, how fast it played.
struct ProjectView {
  int64_t step = 0;
  double play_speed = 1.0;
};

struct Project {
  int version = kProjectVersion;
  // A role without a take has an empty file.
  ProjectTake reference, target;
  MatchSettings settings;
  ProjectPair pair;
  std::optional<ProjectView> view;
};

// Throws md::ReadError naming the file and the problem: unreadable, bad JSON
// (with its line), not a project, an unsupported version, a missing or
// malformed key. Missing optional keys (settings, pair, view, segments, notes)
// take their defaults. Take paths come back absolute; the takes are not read.
Project readProject(const std::filesystem::path& path);

// The JSON of a project, take paths stored relative to `base` (the folder the
// JSON will live in) with their absolute paths as a fallback; and back, with
// errors as ReadError naming `origin` and the key. readProject/writeProject
// use these; other files that carry a project (the GUI's recovery file) too.
json::Value projectToJson(const Project& project, const std::filesystem::path& base);
Project projectFromJson(const json::Value& value, const std::filesystem::path& base,
                        const std::filesystem::path& origin);

// Writes atomically (io::writeAtomically): a failed save leaves the old file.
// Throws std::runtime_error naming the file.
void writeProject(const std::filesystem::path& path, const Project& project);

}  // namespace md::analysis
