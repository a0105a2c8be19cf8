#include "io/AtomicWrite.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <string>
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

namespace {
// The process umask without changing it (Linux: /proc/self/status; else the
// umask() round trip).
mode_t currentUmask() {
  if (std::ifstream st("/proc/self/status"); st) {
    for (std::string line; std::getline(st, line);)
      if (line.rfind("Umask:", 0) == 0)
        return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
  }
  const mode_t m = ::umask(022);
  ::umask(m);
  return m;
}
}  // namespace

void setNewFilePermissions(const std::filesystem::path& path) {
  const mode_t mode = static_cast<mode_t>(0666) & ~currentUmask();
  if (::chmod(path.c_str(), mode) != 0)
    throw std::runtime_error(path.string() + ": cannot set the file's permissions");
}

}  // namespace md::io
