// Exact number parsing: every accepted form denotes exactly the rational it spells out.
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/number.hpp"
#include "cstate/kernel/vec3.hpp"

#include <gtest/gtest.h>

using cstate::Input_error;
using cstate::parse_rational;
using cstate::Rational;

TEST(ParseRational, Integers) {
  EXPECT_EQ(parse_rational("42"), Rational(42));
  EXPECT_EQ(parse_rational("-7"), Rational(-7));
  EXPECT_EQ(parse_rational("+3"), Rational(3));
  EXPECT_EQ(parse_rational("0"), Rational(0));
  // Far beyond 64 bits: 10^30 exactly.
  Rational big = parse_rational("1000000000000000000000000000000");
  EXPECT_EQ(big, Rational(mpz_class("1000000000000000000000000000000")));
}

TEST(ParseRational, Fractions) {
  EXPECT_EQ(parse_rational("1/3"), Rational(1, 3));
  EXPECT_EQ(parse_rational("-6/4"), Rational(-3, 2));  // canonicalized
  EXPECT_EQ(parse_rational("0/5"), Rational(0));
}

TEST(ParseRational, DecimalsAreExact) {
  // 0.1 is 1/10 — not the double 0.1000000000000000055511151231257827...
  EXPECT_EQ(parse_rational("0.1"), Rational(1, 10));
  EXPECT_NE(parse_rational("0.1"), Rational(0.1));
  EXPECT_EQ(parse_rational("-1.25"), Rational(-5, 4));
  EXPECT_EQ(parse_rational(".5"), Rational(1, 2));
  EXPECT_EQ(parse_rational("3."), Rational(3));
  EXPECT_EQ(parse_rational("1.5e2"), Rational(150));
  EXPECT_EQ(parse_rational("-2.5E-3"), Rational(-1, 400));  // 25/10000
  EXPECT_EQ(parse_rational("0.000"), Rational(0));
}

TEST(ParseRational, RejectsWithMessage) {
  for (const char* bad : {"", "nan", "NaN", "inf", "-inf", "1/0", "0x10", "1..2", "1.2.3", "1e", "e5", "+", "-",
                          "1/2/3", "1/-2", "abc", "1,5", "2 3", "1e+", ".", "1/", "/2"}) {
    EXPECT_THROW(parse_rational(bad), Input_error) << bad;
    EXPECT_FALSE(cstate::is_rational_token(bad)) << bad;
  }
  try {
    parse_rational("nan");
    FAIL();
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("'nan' is not an exact number"), std::string::npos) << e.what();
  }
}

TEST(Rational, ToString) {
  EXPECT_EQ(cstate::to_string(Rational(3, 4)), "3/4");
  EXPECT_EQ(cstate::to_string(Rational(-5)), "-5");
  EXPECT_EQ(cstate::to_string(parse_rational("0.25")), "1/4");
}

TEST(Vec3, PrimitiveDirection) {
  using cstate::Vec3;
  // (1/2, -3/4, 0) = (1/4)(2, -3, 0): coprime integers, same direction.
  EXPECT_EQ(cstate::primitive_direction(Vec3(Rational(1, 2), Rational(-3, 4), 0)), Vec3(2, -3, 0));
  EXPECT_EQ(cstate::primitive_direction(Vec3(-4, 6, 8)), Vec3(-2, 3, 4));
  EXPECT_TRUE(cstate::primitive_direction(Vec3()).is_zero());
}

TEST(Vec3, CrossDotOrientation) {
  using cstate::Vec3;
  Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  EXPECT_EQ(cstate::cross(x, y), z);  // right-handed
  EXPECT_EQ(cstate::det(x, y, z), Rational(1));
  // d above the plane through a, b, c (counter-clockwise seen from +z): det > 0.
  EXPECT_EQ(cstate::orientation(Vec3(), x, y, z), 1);
  EXPECT_EQ(cstate::orientation(Vec3(), x, y, Vec3(5, 7, 0)), 0);
}
