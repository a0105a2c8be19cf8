// The one error type every reader throws: it names the file, where in it
// (byte offset or line, -1 when not applicable) and what is wrong, so the
// CLI and the GUI can show one clear sentence.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace md {

class ReadError : public std::runtime_error {
 public:
  enum class Where { None, Byte, Line };

  ReadError(const std::filesystem::path& file, const std::string& what, Where where = Where::None,
            int64_t at = -1);

  const std::filesystem::path& file() const { return file_; }
  const std::string& problem() const { return problem_; }
  Where where() const { return where_; }
  int64_t at() const { return at_; }

 private:
  std::filesystem::path file_;
  std::string problem_;
  Where where_;
  int64_t at_;
};

}  // namespace md
