// Where test data lives: small copies in tests/data, the large real suite in
// ../shared/data (skipped with a clear message when absent).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace md::test {

std::filesystem::path testData(const std::string& rel);
std::filesystem::path sharedData(const std::string& rel = {});
bool haveSharedData();
std::filesystem::path sourceDir();
// A bundled demo file (resources/demo: the two Cha-cha takes and their segments).
std::filesystem::path demoFile(const std::string& name);
// A fresh empty directory under the system temp dir, unique per call.
std::filesystem::path tempDir(const std::string& tag);
// Every take file (.c3d, .trc, .bvh, any case) below ../shared/data/<folder>, sorted.
std::vector<std::filesystem::path> sharedTakes(const std::string& folder);

}  // namespace md::test

// Skips the current test with a clear message when the shared suite is absent.
#define MD_REQUIRE_SHARED_DATA()                                                    \
  do {                                                                              \
    if (!::md::test::haveSharedData())                                              \
      GTEST_SKIP() << "shared data suite not found at " << ::md::test::sharedData() \
                   << " (skipped)";                                                 \
  } while (0)
