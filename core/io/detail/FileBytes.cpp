#include "io/detail/FileBytes.h"

#include "io/ReadError.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

namespace md::io::detail {

std::vector<uint8_t> readFileBytes(const std::filesystem::path& path, size_t limit) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw ReadError(path, "no such file");
  if (std::filesystem::is_directory(st)) throw ReadError(path, "is a directory, not a file");
  if (!std::filesystem::is_regular_file(st)) throw ReadError(path, "not a regular file");

  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw ReadError(path, std::string("cannot open: ") + std::strerror(errno));
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw ReadError(path, "cannot determine the file size: " + ec.message());
  if (size == 0) throw ReadError(path, "empty file (0 bytes)");
  const size_t want = limit ? std::min<uintmax_t>(size, limit) : size;
  std::vector<uint8_t> bytes(want);
  const size_t got = std::fread(bytes.data(), 1, want, f.get());
  if (got != want)
    throw ReadError(
        path, "read error after " + std::to_string(got) + " of " + std::to_string(want) + " bytes",
        ReadError::Where::Byte, static_cast<int64_t>(got));
  return bytes;
}

}  // namespace md::io::detail
