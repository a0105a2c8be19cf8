// Small text-parsing helpers shared by the line-oriented readers (TRC, BVH)
// and the text writers. They work on string_views into one buffer holding
// the whole file, so parsing a cell never allocates, and numbers go through
// std::from_chars / std::to_chars: locale-independent and fast.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace md::io::detail {

// The whole file as bytes (a UTF-8 byte-order mark removed). Throws
// md::ReadError naming the file when it is missing, a directory or unreadable.
std::string readTextFile(const std::filesystem::path& path);

// True when `head`, after an optional UTF-8 byte-order mark and blanks,
// starts with `word` (the format sniffers of the text readers).
bool startsWithWord(std::span<const uint8_t> head, std::string_view word);

// Blanks are spaces, tabs, CR and LF.
bool isBlank(char c);
std::string_view trim(std::string_view s);
bool isBlankLine(std::string_view s);

// Parses the whole (trimmed) cell as a number; a leading '+' is accepted.
// "nan" and "inf" parse (callers decide what they mean). False on anything else.
bool parseDouble(std::string_view s, double& out);
bool parseInt64(std::string_view s, int64_t& out);

// Walks a text line by line; lines end at LF, a CR before it is dropped.
// Line numbers start at 1, as editors show them.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  // False at the end of the text.
  bool next(std::string_view& line);
  // Number of the line last returned by next().
  int64_t lineNumber() const { return line_; }
  // The text after the line last returned.
  std::string_view rest() const { return text_.substr(pos_); }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int64_t line_ = 0;
};

// Calls f(field, index) for each `sep`-separated field of `line` (empty fields included).
template <class F>
void forEachField(std::string_view line, char sep, F&& f) {
  size_t index = 0, start = 0;
  while (true) {
    const size_t end = line.find(sep, start);
    if (end == std::string_view::npos) {
      f(line.substr(start), index);
      return;
    }
    f(line.substr(start, end - start), index++);
    start = end + 1;
  }
}

// Calls f(token) for each run of non-blank characters of `line`.
template <class F>
void forEachToken(std::string_view line, F&& f) {
  size_t i = 0;
  const size_t n = line.size();
  while (i < n) {
    while (i < n && isBlank(line[i])) ++i;
    const size_t b = i;
    while (i < n && !isBlank(line[i])) ++i;
    if (i > b) f(line.substr(b, i - b));
  }
}

// Appends `v` with exactly `decimals` digits after the point ("-12.500000").
void appendFixed(std::string& out, double v, int decimals);
// Appends the shortest text that reads back as exactly `v` ("120", "0.5").
void appendShortest(std::string& out, double v);

// A printable excerpt of a cell for error messages (at most 40 characters).
std::string excerpt(std::string_view s);

}  // namespace md::io::detail
