#include "io/AtomicWrite.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace md::io {

namespace {
std::filesystem::path temporaryBeside(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  // Appended piecewise: g++ 12 warns falsely (-Wrestrict) on chained operator+.
  std::string name = ".";
  name.append(path.filename().string());
  name.append(".tmp-");
  name.append(std::to_string(::getpid()));
  name.append("-");
  name.append(std::to_string(counter++));
  return path.parent_path() / name;
}
}  // namespace

void writeAtomically(const std::filesystem::path& path,
                     const std::function<void(std::ostream&)>& fill) {
  const auto tmp = temporaryBeside(path);
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    if (!os) throw std::runtime_error(path.string() + ": cannot create a file in this folder");
    try {
      fill(os);
    } catch (...) {
      os.close();
      std::filesystem::remove(tmp);
      throw;
    }
    os.flush();
    if (!os) {
      os.close();
      std::filesystem::remove(tmp);
      throw std::runtime_error(path.string() + ": write failed (disk full?)");
    }
  }
  // fsync so that the rename never exposes a file whose data is not on disk.
  if (int fd = ::open(tmp.c_str(), O_RDONLY); fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(path.string() + ": cannot replace the file: " + ec.message());
  }
}

void writeAtomically(const std::filesystem::path& path, std::string_view bytes) {
  writeAtomically(path, [&](std::ostream& os) { os.write(bytes.data(), bytes.size()); });
}

}  // namespace md::io
