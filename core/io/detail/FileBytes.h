// Reads a whole file into memory in one go: the readers decode from memory,
// so each file is opened once and read with one system call sequence.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace md::io::detail {

// Throws md::ReadError for a missing path, a directory, an unreadable or an
// empty file. `limit` caps how much is read (0 = all): used to sniff headers.
std::vector<uint8_t> readFileBytes(const std::filesystem::path& path, size_t limit = 0);

}  // namespace md::io::detail
