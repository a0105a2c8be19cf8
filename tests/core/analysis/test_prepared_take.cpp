// loadPreparedTake reads a take in the unit the settings give and notes a
// take of no person's size, which the CLI prints and the GUI shows on load.
#include "analysis/PreparedTake.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "TestData.h"

using namespace md;

namespace {
bool anyNoteHas(const analysis::PreparedTake& p, const std::string& text) {
  return std::any_of(p.notes.begin(), p.notes.end(),
                     [&](const std::string& n) { return n.find(text) != std::string::npos; });
}
}  // namespace

TEST(PreparedTake, ACmuConversionInItsOwnUnitIsAPersonAndInCentimetresIsNoted) {
  // CMU 94_01 as converted keeps the ASF unit (1/0.45 inch = 56.44 mm): read
  // in centimetres it spans 0.22 m at its median frame, in its own unit 1.24 m.
  MD_REQUIRE_SHARED_DATA();
  const auto file =
      test::sharedData("bvh/example-processing-alternate/stefang_MocapBVH/data/94_01.bvh");
  analysis::MatchSettings s;
  const auto cm = analysis::loadPreparedTake(file, std::nullopt, s);
  EXPECT_TRUE(anyNoteHas(cm,
                         "94_01.bvh: the skeleton spans only 0.22 m (median frame) with its "
                         "unit taken as cm"));
  s.read.bvh_unit_mm = 56.44;
  const auto own = analysis::loadPreparedTake(file, std::nullopt, s);
  EXPECT_FALSE(anyNoteHas(own, "with its unit taken as"))
      << (own.notes.empty() ? "" : own.notes[0]);
  EXPECT_EQ(own.take.original_unit, "56.44 mm");
  EXPECT_NEAR(own.take.positions(0, 2) / cm.take.positions(0, 2), 5.644, 1e-9);
}
