#include "TestData.h"

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>

namespace md::test {

std::filesystem::path testData(const std::string& rel) {
  return std::filesystem::path(MD_TEST_DATA) / rel;
}

std::filesystem::path sharedData(const std::string& rel) {
  auto base = std::filesystem::path(MD_SHARED_DATA);
  return rel.empty() ? base : base / rel;
}

bool haveSharedData() { return std::filesystem::is_directory(sharedData("c3d-org")); }

std::filesystem::path sourceDir() { return std::filesystem::path(MD_SOURCE_DIR); }
std::filesystem::path demoFile(const std::string& name) {
  return sourceDir() / "resources/demo" / name;
}

std::filesystem::path tempDir(const std::string& tag) {
  static std::atomic<int> counter{0};
  auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  auto dir = std::filesystem::temp_directory_path() /
             ("motiondiff-test-" + tag + "-" + std::to_string(::getpid()) + "-" +
              std::to_string(stamp) + "-" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<std::filesystem::path> sharedTakes(const std::string& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(sharedData(folder))) {
    std::string ext = e.path().extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".c3d" || ext == ".trc" || ext == ".bvh") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace md::test
