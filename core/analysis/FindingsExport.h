// The findings as files a coach or a script can open: a CSV of the per-point
// aligned values (one row per path point: both frame numbers and times, the
// reference's normalised time, the timing lag, then per marker and per joint
// the differences) and a JSON document of the findings with the notes on how
// the pair was compared. Numbers are written in the shortest form that reads
// back to the same double, so the files equal the analysis to the last bit.
#pragma once

#include "analysis/Findings.h"
#include "io/Json.h"

#include <filesystem>
#include <string>

namespace md::analysis {

// Columns: path_index, reference_frame, target_frame (0-based stored frames),
// reference_time_s, target_time_s (frame / rate), percent, lag_ms, then per
// compared marker (the expert's name) "<M> distance (mm)", "<M> dx (mm)",
// "<M> dy (mm)", "<M> dz (mm)", "<M> speed difference (mm/s)", then per joint
// "<J> expert (deg)", "<J> novice (deg)", "<J> difference (deg)". Gaps are
// empty fields.
std::string formatFindingsCsv(const Findings& findings);

json::Value findingsJson(const Findings& findings);

// Written through io::writeAtomically; throw std::runtime_error naming the file.
void writeFindingsCsv(const std::filesystem::path& path, const Findings& findings);
void writeFindingsJson(const std::filesystem::path& path, const Findings& findings);

}  // namespace md::analysis
