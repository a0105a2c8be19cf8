// The words of `--formats` (motiondiff-cli report) and of ReportOptions:
// header only and free of Qt, so motiondiff-cli names them in its help
// without loading the report library.
#pragma once

#include <array>
#include <cctype>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace md::report {

enum class Format { Png, Svg, Pdf, Csv, Json, C3d, Trc, Mp4 };

inline constexpr std::array<std::pair<Format, const char*>, 8> kFormatWords{{{Format::Png, "png"},
                                                                             {Format::Svg, "svg"},
                                                                             {Format::Pdf, "pdf"},
                                                                             {Format::Csv, "csv"},
                                                                             {Format::Json, "json"},
                                                                             {Format::C3d, "c3d"},
                                                                             {Format::Trc, "trc"},
                                                                             {Format::Mp4, "mp4"}}};

// "png,svg,pdf,csv,json,c3d,trc,mp4" (every format, in that order).
inline std::string allFormats() {
  std::string s;
  for (const auto& [f, w] : kFormatWords) {
    if (!s.empty()) s += ',';
    s += w;
  }
  return s;
}

// A comma-separated list of those words (any case, blanks ignored); throws
// std::invalid_argument naming the word and the valid ones.
inline std::set<Format> parseFormats(const std::string& list) {
  std::set<Format> out;
  std::string word;
  auto take = [&] {
    if (word.empty()) return;
    bool known = false;
    for (const auto& [f, w] : kFormatWords)
      if (word == w) {
        out.insert(f);
        known = true;
      }
    if (!known)
      throw std::invalid_argument("formats: '" + word + "' is not a format; use " + allFormats());
    word.clear();
  };
  for (char c : list) {
    if (c == ',')
      take();
    else if (!std::isspace(static_cast<unsigned char>(c)))
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  take();
  if (out.empty()) throw std::invalid_argument("formats: none given; use " + allFormats());
  return out;
}

}  // namespace md::report
