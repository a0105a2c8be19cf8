// Reads the SciPy reference files with core's JSON parser (md::json).
#pragma once

#include "io/Json.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace md::test {

inline json::Value readJsonFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return json::parse(ss.str());
}

inline std::vector<double> numbers(const json::Value& v) {
  std::vector<double> out;
  for (const auto& e : v.asArray()) out.push_back(e.asNumber());
  return out;
}

}  // namespace md::test
