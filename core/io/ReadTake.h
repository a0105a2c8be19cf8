// Entry point of the readers: picks the format from the file's content and
// extension and returns a Take in millimetres, or throws md::ReadError.
#pragma once

#include "io/ReadOptions.h"
#include "io/Take.h"
#include "io/TakeSummary.h"

#include <filesystem>

namespace md::io {

Take readTake(const std::filesystem::path& path, const ReadOptions& options = {});

// What readTake's Take would say without its positions (io::summarize of it);
// a C3D streams through a small buffer instead (io::summarizeC3d). Same errors.
TakeSummary summarizeTake(const std::filesystem::path& path, const ReadOptions& options = {});

}  // namespace md::io
