// Reader for Motion Analysis TRC marker files (the text format OpenSim uses).
// Layout: line 1 "PathFileType ...", line 2 header keys, line 3 their values,
// line 4 "Frame# Time name..." (each name over its X/Y/Z columns), line 5
// "X1 Y1 Z1 ...", then one row per frame. See docs/formats-text.md.
#pragma once

#include "io/Take.h"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace md::io {

// True when `head` (the first bytes of a file) starts with "PathFileType"
// (after an optional UTF-8 byte-order mark and blanks).
bool looksLikeTrc(std::span<const uint8_t> head);

// Reads a TRC file into a Take in millimetres. Throws md::ReadError naming the
// file, the line and the problem.
Take readTrc(const std::filesystem::path& path);

// The same from text already in memory; `source` names it in errors and in the Take.
Take parseTrc(std::string_view text, const std::filesystem::path& source);

// The vertical axis of a marker take whose file does not say (TRC never does):
// pelvis/shoulder markers above foot markers, else the axis of the largest
// per-frame extent, else Y (the OpenSim convention). `why` receives the rule.
Axis detectTrcVertical(const Take& take, std::string* why = nullptr);

}  // namespace md::io
