// The GUI's crash safety: the whole session (takes, segments, notes,
// settings, the chosen pair, the view) written every so often to a recovery
// file, so that after a crash or a power cut the next start can offer to
// bring back every edit. A recovery file is a project (Project.h) with a
// header saying which program and version wrote it, when, for which
// process, and which project file the session came from (never written to
// by a restore: the coach decides where to save).
#pragma once

#include "analysis/Project.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace md::analysis {

// Written by this program; readRecovery refuses any other (an older file
// cannot be trusted to mean the same).
inline constexpr int kRecoveryVersion = 1;

struct Recovery {
  Project session;
  std::filesystem::path project_file;  // the session's project, empty when it had none
  std::string saved_at;                // ISO 8601, local time, as written
  int64_t pid = 0;                     // the process that wrote it
};

// Atomically (io::writeAtomically); take paths absolute (the recovery folder
// is not the takes' folder). Throws std::runtime_error naming the file.
void writeRecovery(const std::filesystem::path& file, const Recovery& recovery);

// Throws md::ReadError naming the file and the problem: unreadable,
// truncated or not JSON ("the file is truncated or damaged"), not a recovery
// file, or from another version ("written by recovery version 0; this
// MotionDiff restores version 1").
Recovery readRecovery(const std::filesystem::path& file);

}  // namespace md::analysis
