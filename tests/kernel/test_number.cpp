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

// Limits (number.hpp): at most max_number_digits = 10000 digits per digit string, decimal
// exponents of magnitude at most max_decimal_exponent = 1000; past them a clear error that
// quotes at most ~60 characters of the token.
TEST(ParseRational, ExponentLimit) {
  Rational ten_to_1000(mpz_class(1));
  for (int i = 0; i < 1000; ++i) ten_to_1000 *= 10;
  EXPECT_EQ(parse_rational("1e1000"), ten_to_1000);
  EXPECT_EQ(parse_rational("1e+1000"), ten_to_1000);
  EXPECT_EQ(parse_rational("1e0001000"), ten_to_1000);  // leading zeros of the exponent carry no value
  EXPECT_EQ(parse_rational("-1e-1000"), -1 / ten_to_1000);
  for (const char* bad : {"1e1001", "1e-1001", "1e999999", "2.5e1000000000000"}) {
    EXPECT_FALSE(cstate::is_rational_token(bad)) << bad;
    try {
      parse_rational(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const Input_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("(its magnitude may be at most 1000)"), std::string::npos) << what;
      EXPECT_NE(what.find(std::string("'") + bad + "'"), std::string::npos) << what;
    }
  }
}

TEST(ParseRational, DigitLimit) {
  const std::string nines(10000, '9');
  // 10^10000 − 1 exactly: the longest integer accepted.
  Rational expected(mpz_class(1));
  for (int i = 0; i < 10000; ++i) expected *= 10;
  expected -= 1;
  EXPECT_EQ(parse_rational(nines), expected);
  EXPECT_EQ(parse_rational("1/" + nines), 1 / expected);
  // ".000…01" with 10000 fraction digits is 10^−10000; with the leading "0" it has 10001.
  EXPECT_EQ(parse_rational("." + std::string(9999, '0') + "1"), 1 / (expected + 1));
  EXPECT_FALSE(cstate::is_rational_token("0." + std::string(9999, '0') + "1"));
  for (const std::string& bad : {nines + "9", "1/" + nines + "9", nines + ".5", "." + nines + "9"}) {
    EXPECT_FALSE(cstate::is_rational_token(bad));
    try {
      parse_rational(bad);
      ADD_FAILURE() << "accepted";
    } catch (const Input_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("has 10001 digits (at most 10000 are accepted)"), std::string::npos) << what;
      EXPECT_LT(what.size(), 160u) << what;  // the token is quoted by an excerpt only
    }
  }
}

TEST(ParseRational, LongGarbageIsQuotedShort) {
  const std::string junk(1000000, 'x');
  try {
    parse_rational(junk);
    FAIL();
  } catch (const Input_error& e) {
    const std::string what = e.what();
    // 57 characters of the token, "...", its length, then the explanation.
    EXPECT_NE(what.find("'" + std::string(57, 'x') + "...(1000000 characters)' is not an exact number"), std::string::npos)
        << what.substr(0, 200);
    EXPECT_LT(what.size(), 160u);
  }
  EXPECT_EQ(cstate::excerpt(std::string(60, 'y')), std::string(60, 'y'));  // 60 characters are quoted in full
  EXPECT_EQ(cstate::excerpt(std::string(61, 'y')), std::string(57, 'y') + "...(61 characters)");
}

TEST(Errors, InternalErrorIsNotAnInputError) {
  const cstate::Internal_error e("two edges join v1 and v2");
  EXPECT_EQ(std::string(e.what()), "internal error: two edges join v1 and v2");
  const std::logic_error& base = e;  // a logic error (a bug), never a user's bad file
  EXPECT_EQ(dynamic_cast<const Input_error*>(&base), nullptr);
}
