#include "TestData.h"

#include <unistd.h>
#include <atomic>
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

}  // namespace md::test
