// Entry point of the readers: picks the format from the file's content and
// extension and returns a Take in millimetres, or throws md::ReadError.
#pragma once

#include "io/Take.h"

#include <filesystem>

namespace md::io {

Take readTake(const std::filesystem::path& path);

}  // namespace md::io
