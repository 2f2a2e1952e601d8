// The number formats of core/format.hpp, on hand-worked values.
#include <gtest/gtest.h>

#include <limits>

#include "core/format.hpp"

namespace laylearn {
namespace {

TEST(Format, ShortestRoundTrip) {
  EXPECT_EQ(fmt_num(0.1), "0.1");
  EXPECT_EQ(fmt_num(245), "245");
  EXPECT_EQ(fmt_num(1e-9), "1e-09");
  EXPECT_EQ(fmt_num(-32.29859825913395), "-32.29859825913395");
}

TEST(Format, SignificantDigits) {
  EXPECT_EQ(fmt_sig(1.0 / 6, 4), "0.1667");
  EXPECT_EQ(fmt_sig(372.4999, 4), "372.5");
  EXPECT_EQ(fmt_sig(1e-5, 4), "1e-05");
  EXPECT_EQ(fmt_sig(0.1, 17), "0.10000000000000001");  // what precision(17) writes
  EXPECT_EQ(fmt_sig(2, 4), "2");
}

TEST(Format, FixedAndTrimmed) {
  EXPECT_EQ(fmt_fixed(2.5, 1), "2.5");
  EXPECT_EQ(fmt_fixed(0.26, 0), "0");
  EXPECT_EQ(fmt_fixed(100 * 0.0612, 1), "6.1");
  EXPECT_EQ(fmt_fixed(-0.04, 1), "-0.0");  // as %f does
  EXPECT_EQ(fmt_trimmed(2.5, 6), "2.5");
  EXPECT_EQ(fmt_trimmed(60, 6), "60");
  EXPECT_EQ(fmt_trimmed(0.008, 6), "0.008");
  EXPECT_EQ(fmt_trimmed(1.0 / 3, 6), "0.333333");
  EXPECT_EQ(fmt_trimmed(150, 0), "150");
}

}  // namespace
}  // namespace laylearn
