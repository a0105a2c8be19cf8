// Every input the fuzz targets (tests/fuzz/, docs/fuzzing.md) ever tripped
// on, kept under tests/data/fuzz-regressions/<format>/: each must read cleanly
// or fail with md::ReadError, and a take that reads must keep the Take
// invariants (shapes agree; NaN exactly where not valid, finite elsewhere).
#include "TestData.h"
#include "io/BvhReader.h"
#include "io/C3dReader.h"
#include "io/ReadError.h"
#include "io/TrcReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

md::Take readAs(const std::string& format, const fs::path& file) {
  if (format == "c3d") return md::io::readC3d(file);
  if (format == "trc") return md::io::readTrc(file);
  if (format == "bvh") return md::io::readBvh(file);
  ADD_FAILURE() << "unknown format folder '" << format << "' for " << file;
  return {};
}

// Empty when the take is consistent, else what is wrong.
std::string inconsistency(const md::Take& t) {
  if (t.positions.rows() != t.valid.rows()) return "positions and valid differ in frames";
  if (t.positions.cols() != 3 * t.valid.cols()) return "positions are not 3 x valid columns";
  if (t.valid.cols() != t.markerCount()) return "valid columns differ from the labels";
  if (t.names.size() != t.labels.size()) return "names and labels differ in count";
  for (Eigen::Index f = 0; f < t.positions.rows(); ++f)
    for (Eigen::Index c = 0; c < t.positions.cols(); ++c) {
      const double v = t.positions(f, c);
      if (t.valid(f, c / 3) ? !std::isfinite(v) : !std::isnan(v))
        return "frame " + std::to_string(f) + " column " + std::to_string(c) + " is " +
               std::to_string(v) + " with valid = " + (t.valid(f, c / 3) ? "true" : "false");
    }
  return {};
}

}  // namespace

TEST(FuzzRegressions, EveryReproducerReadsOrFailsCleanly) {
  const fs::path root = md::test::testData("fuzz-regressions");
  ASSERT_TRUE(fs::is_directory(root)) << root;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() && e.path().filename().string().front() != '.' &&
        e.path().extension() != ".md")
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty()) << "no reproducers under " << root;
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const std::string format = file.parent_path().filename().string();
    try {
      const md::Take t = readAs(format, file);
      EXPECT_EQ(inconsistency(t), "");
    } catch (const md::ReadError& e) {
      EXPECT_NE(std::string(e.what()), "");  // a clean, explained refusal
    } catch (const std::exception& e) {
      ADD_FAILURE() << "threw something other than md::ReadError: " << e.what();
    }
  }
}
