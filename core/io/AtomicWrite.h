// Writes a whole file so that readers see either the old or the new content,
// never half of it: write a temporary file beside the target, flush, rename.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace md::io {

// Calls `fill` with a stream on a temporary file in the target's directory,
// then renames it over `path`. Throws std::runtime_error naming the file.
void writeAtomically(const std::filesystem::path& path,
                     const std::function<void(std::ostream&)>& fill);

void writeAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace md::io
