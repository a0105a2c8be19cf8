// C3D reader: all six encodings (Intel/DEC/MIPS x integer/float), the
// parameter section, >65,535 frames, events, gaps, units and the lab's
// vertical axis. Decodes from one in-memory copy of the file; every problem
// is a md::ReadError naming the file, the byte offset and what is wrong.
#pragma once

#include "io/Take.h"
#include "io/TakeSummary.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>

namespace md::io {

// True when `head` (the first bytes of a file) carries the C3D key byte.
bool looksLikeC3d(std::span<const uint8_t> head);

Take readC3d(const std::filesystem::path& path);

// Decodes a C3D image already in memory; `path` names it in messages and Take::source.
Take decodeC3d(std::span<const uint8_t> file, const std::filesystem::path& path);

// What `motiondiff-cli info` reports, without materialising the positions: the
// frames stream through a small buffer for the gap counts (and the vertical
// axis cues when the file names none). Equals summarize(readC3d(path)) field
// by field and refuses the same files with the same errors.
TakeSummary summarizeC3d(const std::filesystem::path& path);
TakeSummary summarizeC3d(std::span<const uint8_t> file, const std::filesystem::path& path);

namespace detail {
// For tests: the summary decoding chunks of about `chunkBytes` (default 64 kB),
// so that small files take every path a large one takes.
TakeSummary summarizeC3d(std::span<const uint8_t> file, const std::filesystem::path& path,
                         size_t chunkBytes);
}  // namespace detail

}  // namespace md::io
