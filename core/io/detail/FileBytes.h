// Reading files for the decoders: whole (most readers decode from memory, one
// open and one read sequence per file) or by ranges (the C3D data section
// streams through a reused buffer, so a large take is not held twice).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

namespace md::io::detail {

class FileReader {
 public:
  // Throws md::ReadError for a missing path, a directory, an unreadable or an
  // empty file.
  explicit FileReader(const std::filesystem::path& path);
  size_t size() const { return size_; }
  // Bytes [offset, offset + len) into `out` (resized); ReadError past the end.
  void readInto(size_t offset, size_t len, std::vector<uint8_t>& out);
  std::vector<uint8_t> read(size_t offset, size_t len);

 private:
  std::filesystem::path path_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  size_t size_ = 0;
  size_t position_ = 0;
};

// The whole file, or its first `limit` bytes (0 = all): used to sniff headers.
std::vector<uint8_t> readFileBytes(const std::filesystem::path& path, size_t limit = 0);

}  // namespace md::io::detail
