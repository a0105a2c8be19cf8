// Segment files: CSV `label,start_frame,end_frame[,more...]` with a header
// row. Extra columns are kept and written back; order of rows is kept.
#pragma once

#include "segment/Segment.h"

#include <filesystem>
#include <optional>
#include <vector>

namespace md::segment {

// Throws md::ReadError naming the file and line. When frameCount >= 0, every
// segment must lie inside [0, frameCount).
std::vector<Segment> readSegments(const std::filesystem::path& path, int64_t frameCount = -1);

// Written atomically (temporary file + rename) so a crash never leaves half a file.
void writeSegments(const std::filesystem::path& path, const std::vector<Segment>& segments);

// The segment file a take has when none is named: TAKE.csv beside it (same
// folder, same stem), if that is a regular file. The one rule for the CLI,
// the GUI and projects.
std::optional<std::filesystem::path> siblingSegmentFile(const std::filesystem::path& take);
// Where a take's segment file would go: TAKE.csv beside it (existing or not).
std::filesystem::path siblingSegmentPath(const std::filesystem::path& take);

// "S..E" (as in the segment files) -> Segment with an empty label.
Segment parseRange(const std::string& text);

}  // namespace md::segment
