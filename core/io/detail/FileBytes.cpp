#include "io/detail/FileBytes.h"

#include "io/ReadError.h"

#include <cerrno>
#include <cstring>
#include <string>

namespace md::io::detail {

FileReader::FileReader(const std::filesystem::path& path)
    : path_(path), file_(nullptr, &std::fclose) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw ReadError(path, "no such file");
  if (std::filesystem::is_directory(st)) throw ReadError(path, "is a directory, not a file");
  if (!std::filesystem::is_regular_file(st)) throw ReadError(path, "not a regular file");
  file_.reset(std::fopen(path.c_str(), "rb"));
  if (!file_) throw ReadError(path, std::string("cannot open: ") + std::strerror(errno));
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw ReadError(path, "cannot determine the file size: " + ec.message());
  if (size == 0) throw ReadError(path, "empty file (0 bytes)");
  size_ = static_cast<size_t>(size);
}

void FileReader::readInto(size_t offset, size_t len, std::vector<uint8_t>& out) {
  if (offset > size_ || len > size_ - offset)
    throw ReadError(path_, "read past the end of the file", ReadError::Where::Byte,
                    static_cast<int64_t>(offset));
  out.resize(len);
  if (len == 0) return;
  // Sequential reads (the data section chunk after chunk) need no seek.
  if (offset != position_ && std::fseek(file_.get(), static_cast<long>(offset), SEEK_SET) != 0)
    throw ReadError(path_, std::string("cannot seek: ") + std::strerror(errno),
                    ReadError::Where::Byte, static_cast<int64_t>(offset));
  const size_t got = std::fread(out.data(), 1, len, file_.get());
  position_ = offset + got;
  if (got != len)
    throw ReadError(path_,
                    "read error after " + std::to_string(offset + got) + " of " +
                        std::to_string(size_) + " bytes",
                    ReadError::Where::Byte, static_cast<int64_t>(offset + got));
}

std::vector<uint8_t> FileReader::read(size_t offset, size_t len) {
  std::vector<uint8_t> out;
  readInto(offset, len, out);
  return out;
}

std::vector<uint8_t> readFileBytes(const std::filesystem::path& path, size_t limit) {
  FileReader f(path);
  return f.read(0, limit ? std::min(f.size(), limit) : f.size());
}

}  // namespace md::io::detail
