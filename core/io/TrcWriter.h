// Writes a Take as a TRC file (millimetres, tab-separated, gaps as empty
// cells) that readTrc reads back to the written precision.
#pragma once

#include "io/Take.h"

#include <filesystem>
#include <string>

namespace md::io {

// Digits after the point of every coordinate: 1e-6 mm, far below any capture's noise.
inline constexpr int kTrcDecimals = 6;

// The whole file as text.
std::string formatTrc(const Take& take, const std::string& fileName = "take.trc");

// Writes atomically (temporary file beside the target, then rename): a reader
// never sees half a file. Throws std::invalid_argument for an inconsistent
// Take and std::runtime_error naming the file when writing fails.
void writeTrc(const Take& take, const std::filesystem::path& path);

}  // namespace md::io
