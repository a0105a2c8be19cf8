// Entry point of the readers: picks the format from the file's content and
// extension and returns a Take in millimetres, or throws md::ReadError.
#pragma once

#include "io/BvhReader.h"
#include "io/Take.h"
#include "io/TakeSummary.h"

#include <filesystem>

namespace md::io {

// What a file does not say for itself. C3D and TRC state their units; BVH
// does not, so the user may give it (io/LengthUnit.h names the units).
struct ReadOptions {
  double bvh_unit_mm = BvhOptions{}.unit_mm;  // millimetres per BVH unit [cm]
};

Take readTake(const std::filesystem::path& path, const ReadOptions& options = {});

// What readTake's Take would say without its positions (io::summarize of it);
// a C3D streams through a small buffer instead (io::summarizeC3d). Same errors.
TakeSummary summarizeTake(const std::filesystem::path& path, const ReadOptions& options = {});

}  // namespace md::io
