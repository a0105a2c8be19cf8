#include "io/detail/TextParse.h"

#include "io/ReadError.h"

#include <charconv>
#include <fstream>
#include <system_error>

namespace md::io::detail {

std::string readTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw ReadError(path, "file not found");
  if (std::filesystem::is_directory(status)) throw ReadError(path, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReadError(path, "cannot open the file for reading");
  // Read by chunks rather than trusting file_size(): the size of special
  // files (pipes, /proc) is not known in advance, and growth is bounded by
  // what the file actually delivers.
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<size_t>(in.gcount()));
    if (in.eof()) break;
  }
  if (in.bad()) throw ReadError(path, "read error");
  if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  return text;
}

bool startsWithWord(std::span<const uint8_t> head, std::string_view word) {
  std::string_view s(reinterpret_cast<const char*>(head.data()), head.size());
  if (s.starts_with("\xEF\xBB\xBF")) s.remove_prefix(3);
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  return s.starts_with(word);
}

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string_view trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && isBlank(s[b])) ++b;
  while (e > b && isBlank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

bool isBlankLine(std::string_view s) { return trim(s).empty(); }

namespace {
// The whole field must be the number: blanks around it and a leading '+' allowed.
template <class T>
bool parseNumber(std::string_view s, T& out) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}
}  // namespace

bool parseDouble(std::string_view s, double& out) { return parseNumber(s, out); }

bool parseInt64(std::string_view s, int64_t& out) { return parseNumber(s, out); }

bool LineReader::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  size_t end = text_.find('\n', pos_);
  size_t after = end + 1;
  if (end == std::string_view::npos) end = after = text_.size();
  line = text_.substr(pos_, end - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = after;
  ++line_;
  return true;
}

void appendFixed(std::string& out, double v, int decimals) {
  char buf[400];  // DBL_MAX in fixed notation is 309 digits plus sign, point and decimals
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (r.ec == std::errc()) out.append(buf, r.ptr);
}

void appendShortest(std::string& out, double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  if (r.ec == std::errc()) out.append(buf, r.ptr);
}

std::string excerpt(std::string_view s) {
  std::string q = "'";
  for (char c : s.substr(0, 40)) q += (static_cast<unsigned char>(c) < 0x20) ? '?' : c;
  if (s.size() > 40) q += "...";
  return q + "'";
}

}  // namespace md::io::detail
