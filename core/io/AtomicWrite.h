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

// Gives `path` the permissions a new file of the user gets (0666 less the
// umask): for files written through a private temporary (mode 0600) by
// other means, such as a video encoder, before they are renamed into place.
// Throws std::runtime_error naming the file when they cannot be set.
void setNewFilePermissions(const std::filesystem::path& path);

}  // namespace md::io
