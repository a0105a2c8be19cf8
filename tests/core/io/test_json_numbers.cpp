// Numbers as the JSON writer prints them: integral values as integers (frame
// counts such as 100000 must not read "1e+05"), others in their shortest
// round-trip form; every value parses back to the same double.
#include "io/Json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace md::json {
namespace {

TEST(JsonNumbers, IntegralValuesAreWrittenAsIntegers) {
  EXPECT_EQ(write(Value(int64_t{100000})), "100000");
  EXPECT_EQ(write(Value(int64_t{120000})), "120000");
  EXPECT_EQ(write(Value(1e6)), "1000000");
  EXPECT_EQ(write(Value(-42)), "-42");
  EXPECT_EQ(write(Value(0)), "0");
  EXPECT_EQ(write(Value(-0.0)), "-0");
  EXPECT_EQ(write(Value(int64_t{9007199254740991})), "9007199254740991");  // 2^53 - 1
  EXPECT_EQ(write(Value(Array{Value(1), Value(2.5), Value(int64_t{300000})})), "[1,2.5,300000]");
}

TEST(JsonNumbers, OthersKeepTheirShortestRoundTripForm) {
  EXPECT_EQ(write(Value(0.1)), "0.1");
  EXPECT_EQ(write(Value(64.1)), "64.1");
  EXPECT_EQ(write(Value(1e300)), "1e+300");  // beyond 2^53: not written digit by digit
  EXPECT_EQ(write(Value(std::nan(""))), "null");
  EXPECT_EQ(write(Value(std::numeric_limits<double>::infinity())), "null");
  for (double d : {0.1, 1.0 / 3, 123456789.125, 1e-300, -2.5e17, 9007199254740993.0, 4e15})
    EXPECT_EQ(parse(write(Value(d))).asNumber(), d) << write(Value(d));
}

}  // namespace
}  // namespace md::json
