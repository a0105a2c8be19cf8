// Exports a Take as a plain CSV table for spreadsheets and scripts:
//   frame,time_s,<label>_x,<label>_y,<label>_z,...
// one row per frame, millimetres with 6 decimals, empty cells for gaps.
#pragma once

#include "io/Take.h"

#include <filesystem>
#include <string>

namespace md::io {

// The whole table as text. `frame` is first_frame + index; `time_s` is the
// time on the file's base (frame 1 at 0 s, as Event::time_s), empty when the
// rate is unknown. Blank labels are written as marker<N> (1-based); a
// column name holding a comma, quote or line break is quoted (RFC 4180).
std::string formatCsv(const Take& take);

// Writes atomically (temporary file beside the target, then rename).
// Throws std::invalid_argument for an inconsistent Take, std::runtime_error
// naming the file when writing fails.
void writeCsv(const Take& take, const std::filesystem::path& path);

}  // namespace md::io
