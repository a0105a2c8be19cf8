// Helpers shared by the benchmark programs: peak-memory measurement (Linux
// /proc) and the machine load, noted with every figure (the machine is shared).
#pragma once

#include <cstdlib>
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

}  // namespace md::bench
