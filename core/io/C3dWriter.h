// C3D writer: Intel float storage, millimetres, labels (LABELS, LABELS2, ...),
// rate, events (EVENT group), gaps (coordinates 0 with residual -1) and more
// than 65,535 frames (header 65535 + TRIAL:ACTUAL_START/END_FIELD + POINT:FRAMES
// as a float). Files are written atomically (temporary file + rename).
#pragma once

#include "io/Take.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace md::io {

// The complete file image.
std::vector<uint8_t> encodeC3d(const Take& take);

// Writes encodeC3d(take) to `path` atomically; throws std::runtime_error naming the file.
void writeC3d(const Take& take, const std::filesystem::path& path);

}  // namespace md::io
