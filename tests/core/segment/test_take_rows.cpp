#include "segment/TakeRows.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace md;
using namespace md::segment;

namespace {

// Marker 0 at x = frame number, marker 1 likewise but a gap at frame 9.
Take ramp(int frames) {
  Take t;
  t.name = "ramp";
  t.rate_hz = 100;
  t.first_frame = 7;
  t.labels = {"a", "b"};
  t.names = t.labels;
  t.resize(frames, 2);
  for (int f = 0; f < frames; ++f)
    for (int m = 0; m < 2; ++m) {
      t.positions.row(f).segment<3>(3 * m) << f, m, 0;
      t.valid(f, m) = true;
    }
  t.positions.row(9).segment<3>(3).setConstant(std::nan(""));
  t.valid(9, 1) = false;
  return t;
}

}  // namespace

TEST(TakeRows, CutsAStretchAndThinsItByBoxMeans) {
  const Take t = ramp(20);
  const Take w = takeRows(t, 4, 8);
  ASSERT_EQ(w.frameCount(), 5);
  EXPECT_DOUBLE_EQ(w.positions(0, 0), 4);
  EXPECT_DOUBLE_EQ(w.rate_hz, 100);
  EXPECT_EQ(w.first_frame, 7 + 4);
  EXPECT_EQ(w.names, t.names);

  const Take c = takeRows(t, 3, 17, 5);  // means of frames 3..7, 8..12, 13..17
  ASSERT_EQ(c.frameCount(), 3);
  EXPECT_DOUBLE_EQ(c.rate_hz, 20);
  EXPECT_DOUBLE_EQ(c.positions(0, 0), 5);
  EXPECT_DOUBLE_EQ(c.positions(2, 0), 15);
  EXPECT_DOUBLE_EQ(c.positions(2, 4), 1);
  // A box that holds a gap is a gap.
  EXPECT_TRUE(c.valid(1, 0));
  EXPECT_FALSE(c.valid(1, 1));
  EXPECT_TRUE(std::isnan(c.positions(1, 3)));
  // The last box stops at `last`.
  EXPECT_DOUBLE_EQ(takeRows(t, 3, 15, 5).positions(2, 0), 14);
}

TEST(TakeRows, RefusesARangeOutsideTheTake) {
  const Take t = ramp(10);
  EXPECT_THROW(takeRows(t, 5, 10), std::out_of_range);
  EXPECT_THROW(takeRows(t, -1, 3), std::out_of_range);
  EXPECT_THROW(takeRows(t, 5, 4), std::out_of_range);
  EXPECT_THROW(takeRows(t, 0, 5, 0), std::out_of_range);
}
