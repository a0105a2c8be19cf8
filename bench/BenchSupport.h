// Helpers shared by the benchmark programs: peak-memory measurement (Linux
// /proc) and the machine load, noted with every figure (the machine is shared).
#pragma once

#include "io/ReadTake.h"
#include "io/Take.h"
#include "signal/Resample.h"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <malloc.h>

namespace md::bench {

// MB from a "Name:   123 kB" line of /proc/self/status (-1 when absent).
inline double statusMB(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string k = std::string(key) + ":";
  while (std::getline(in, line))
    if (line.rfind(k, 0) == 0) return std::stod(line.substr(k.size())) / 1024.0;
  return -1;
}

// Hands freed heap pages back, then resets VmHWM to the current resident set
// (Linux >= 4.0), so the next VmHWM - VmRSS is what the code measured grew by.
inline bool resetPeak() {
  ::malloc_trim(0);
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

// The 1-minute load average (/proc/loadavg), -1 when unknown.
inline double loadAverage() {
  std::ifstream in("/proc/loadavg");
  double l = -1;
  in >> l;
  return l;
}

// `file` resampled to `rate` Hz and repeated (whole copies, then a part) to
// `frames` frames: a long session made from a real take.
inline Take repeated(const std::filesystem::path& file, int64_t frames, double rate = 200.0) {
  const Take one = signal::resample(io::readTake(file), rate);
  Take t = one;
  t.resize(frames, one.markerCount());
  const int64_t n = one.frameCount();
  for (int64_t f = 0; f < frames; ++f) {
    t.positions.row(f) = one.positions.row(f % n);
    t.valid.row(f) = one.valid.row(f % n);
  }
  t.events.clear();
  return t;
}

}  // namespace md::bench
