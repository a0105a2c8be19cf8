#include "io/ReadError.h"

namespace md {

namespace {
std::string compose(const std::filesystem::path& file, const std::string& what,
                    ReadError::Where where, int64_t at) {
  std::string s = file.string() + ": ";
  if (where == ReadError::Where::Byte) s += "at byte " + std::to_string(at) + ": ";
  if (where == ReadError::Where::Line) s += "line " + std::to_string(at) + ": ";
  return s + what;
}
}  // namespace

ReadError::ReadError(const std::filesystem::path& file, const std::string& what, Where where,
                     int64_t at)
    : std::runtime_error(compose(file, what, where, at)),
      file_(file),
      problem_(what),
      where_(where),
      at_(at) {}

}  // namespace md
