// Exact rotations and poses (DESIGN.md §3). Expected matrices are derived by hand from
// M(q) = [[w²+x²−y²−z², 2(xy−wz), 2(xz+wy)], [2(xy+wz), w²−x²+y²−z², 2(yz−wx)],
//         [2(xz−wy), 2(yz+wx), w²−x²−y²+z²]] / |q|².
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/pose.hpp"

#include <gtest/gtest.h>

#include <random>

using cstate::Input_error;
using cstate::Pose;
using cstate::Quaternion;
using cstate::Rational;
using cstate::Rotation_matrix;
using cstate::Vec3;

namespace {

Quaternion random_quaternion(std::mt19937_64& rng, int range) {
  std::uniform_int_distribution<int> d(-range, range);
  for (;;) {
    int w = d(rng), x = d(rng), y = d(rng), z = d(rng);
    if (w || x || y || z) return Quaternion(w, x, y, z);
  }
}

// mpq_class(n, d) is not canonicalized by GMP; comparisons need canonical values.
Rational frac(long n, long d) {
  Rational r(n, d);
  r.canonicalize();
  return r;
}

Vec3 random_point(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> n(-50, 50), den(1, 9);
  return {frac(n(rng), den(rng)), frac(n(rng), den(rng)), frac(n(rng), den(rng))};
}

Pose random_pose(std::mt19937_64& rng) { return Pose(random_quaternion(rng, 6), random_point(rng)); }

}  // namespace

TEST(Quaternion, Canonical) {
  // (2, 0, 0, 2) ~ (1, 0, 0, 1); (−1, 0, 0, −1) ~ (1, 0, 0, 1): same rotation.
  EXPECT_EQ(Quaternion(2, 0, 0, 2), Quaternion(1, 0, 0, 1));
  EXPECT_EQ(Quaternion(-1, 0, 0, -1), Quaternion(1, 0, 0, 1));
  EXPECT_EQ(Quaternion(0, -3, 6, 0), Quaternion(0, 1, -2, 0));
  EXPECT_THROW(Quaternion(0, 0, 0, 0), Input_error);
  // Rational components: (1/2, 1/2, 0, 0) ~ (1, 1, 0, 0).
  EXPECT_EQ(Quaternion::from_rationals(Rational(1, 2), Rational(1, 2), 0, 0), Quaternion(1, 1, 0, 0));
}

TEST(Rotation, QuarterTurnAboutZ) {
  // q = (1, 0, 0, 1): |q|² = 2, M = [[0, −2, 0], [2, 0, 0], [0, 0, 2]] → R = 90° about +z.
  Rotation_matrix R(Quaternion(1, 0, 0, 1));
  EXPECT_EQ(R.den, 2);
  EXPECT_EQ(R.apply(Vec3(1, 0, 0)), Vec3(0, 1, 0));
  EXPECT_EQ(R.apply(Vec3(0, 1, 0)), Vec3(-1, 0, 0));
  EXPECT_EQ(R.apply(Vec3(0, 0, 1)), Vec3(0, 0, 1));
}

TEST(Rotation, PythagoreanRotation) {
  // q = (2, 0, 0, 1): |q|² = 5, M = [[3, −4, 0], [4, 3, 0], [0, 0, 5]]: cos θ = 3/5, sin θ = 4/5.
  Rotation_matrix R(Quaternion(2, 0, 0, 1));
  EXPECT_EQ(R.entry(0, 0), Rational(3, 5));
  EXPECT_EQ(R.entry(0, 1), Rational(-4, 5));
  EXPECT_EQ(R.entry(1, 0), Rational(4, 5));
  EXPECT_EQ(R.entry(2, 2), Rational(1));
  EXPECT_EQ(R.apply(Vec3(5, 0, 0)), Vec3(3, 4, 0));
}

TEST(Rotation, RationalVectorsOverOneCommonDenominator) {
  // q = (2, 1, 0, 0): |q|² = 5, M = [[5, 0, 0], [0, 3, −4], [0, 4, 3]] (a turn about x).
  // v = (1/2, 1/3, 1/4), denominators all different (common denominator 12):
  //   R v  = (1/2, (3·1/3 − 4·1/4)/5, (4·1/3 + 3·1/4)/5) = (1/2, 0, 5/12);
  //   Rᵀ v = (1/2, (3·1/3 + 4·1/4)/5, (−4·1/3 + 3·1/4)/5) = (1/2, 2/5, −7/60).
  // And one shared denominator: R (1/7, 2/7, 3/7) = (1/7, (6 − 12)/35, (8 + 9)/35).
  Rotation_matrix R(Quaternion(2, 1, 0, 0));
  const Vec3 v(Rational(1, 2), Rational(1, 3), Rational(1, 4));
  EXPECT_EQ(R.apply(v), Vec3(Rational(1, 2), 0, Rational(5, 12)));
  EXPECT_EQ(R.apply_transpose(v), Vec3(Rational(1, 2), Rational(2, 5), Rational(-7, 60)));
  EXPECT_EQ(R.apply_transpose(R.apply(v)), v);
  EXPECT_EQ(R.apply(Vec3(Rational(1, 7), Rational(2, 7), Rational(3, 7))),
            Vec3(Rational(1, 7), Rational(-6, 35), Rational(17, 35)));
}

TEST(Rotation, ExactlyOrthogonalDetOne) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 200; ++k) {
    Rotation_matrix R(random_quaternion(rng, 20));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        Rational s = 0;
        for (int l = 0; l < 3; ++l) s += R.entry(l, i) * R.entry(l, j);
        EXPECT_EQ(s, Rational(i == j ? 1 : 0));
      }
    Vec3 c0(R.entry(0, 0), R.entry(1, 0), R.entry(2, 0)), c1(R.entry(0, 1), R.entry(1, 1), R.entry(2, 1)),
        c2(R.entry(0, 2), R.entry(1, 2), R.entry(2, 2));
    EXPECT_EQ(cstate::det(c0, c1, c2), Rational(1));
  }
}

TEST(Pose, ComposeInverseApply) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 300; ++k) {
    Pose a = random_pose(rng), b = random_pose(rng);
    Vec3 x = random_point(rng);
    EXPECT_EQ(a.compose(b).apply(x), a.apply(b.apply(x)));
    EXPECT_EQ(a.inverse().apply(a.apply(x)), x);
    EXPECT_EQ(a.compose(a.inverse()), Pose());
    EXPECT_EQ(a.inverse().inverse(), a);
  }
}

TEST(Pose, RotationAboutAxisFixesTheAxis) {
  // Axis through p = (1, 2, 3) along a = (0, 0, 1) with s = 1: quaternion (1, 0, 0, 1),
  // a quarter turn about the vertical line x = 1, y = 2. (2, 2, 0) → (1, 3, 0).
  Pose r = Pose::rotation_about_axis(Vec3(1, 2, 3), Vec3(0, 0, 1), Rational(1));
  EXPECT_EQ(r.rotation(), Quaternion(1, 0, 0, 1));
  EXPECT_EQ(r.apply(Vec3(1, 2, 7)), Vec3(1, 2, 7));
  EXPECT_EQ(r.apply(Vec3(2, 2, 0)), Vec3(1, 3, 0));
  // Random rational axes: points on the axis are fixed, distances preserved.
  std::mt19937_64 rng(3);
  for (int k = 0; k < 100; ++k) {
    Vec3 p = random_point(rng), a = random_point(rng), x = random_point(rng);
    if (a.is_zero()) continue;
    Rational s = frac(static_cast<long>(rng() % 7) - 3, 1 + static_cast<long>(rng() % 5));
    Pose m = Pose::rotation_about_axis(p, a, s);
    EXPECT_EQ(m.apply(p + Rational(2, 3) * a), p + Rational(2, 3) * a);
    Vec3 d0 = x - p, d1 = m.apply(x) - p;
    EXPECT_EQ(cstate::dot(d0, d0), cstate::dot(d1, d1));
  }
  EXPECT_THROW(Pose::rotation_about_axis(Vec3(), Vec3(), Rational(1)), Input_error);
}

// A translation given as rationals gmpxx has not canonicalized (6/10 built from 6 and 10) is
// its value: the pose equals the one with 3/5 and prints it; denominator 0 is refused.
TEST(Pose, NonCanonicalTranslationIsItsValue) {
  const Rational six_tenths(6, 10);
  ASSERT_NE(six_tenths.get_den(), 5);  // gmpxx keeps what it was given
  const Pose p(Quaternion(2, 0, 0, 1), Vec3(six_tenths, Rational(4, 2), 0));
  EXPECT_EQ(p, Pose(Quaternion(2, 0, 0, 1), Vec3(Rational(3, 5), 2, 0)));
  EXPECT_EQ(cstate::to_string(p), "q=2,0,0,1 t=3/5,2,0");
  Rational zero_den;
  mpq_set_si(zero_den.get_mpq_t(), 1, 0);
  try {
    Pose(Quaternion(), Vec3(0, zero_den, 0));
    FAIL() << "accepted a denominator 0";
  } catch (const Input_error& e) {
    EXPECT_STREQ(e.what(), "pose: a translation component has denominator 0");
  }
}

TEST(Pose, ParseAndPrint) {
  Pose p = cstate::parse_pose("q=1,0,0,1 t=0.5,-1/3,2");
  EXPECT_EQ(p.rotation(), Quaternion(1, 0, 0, 1));
  EXPECT_EQ(p.translation(), Vec3(Rational(1, 2), Rational(-1, 3), 2));
  EXPECT_EQ(cstate::to_string(p), "q=1,0,0,1 t=1/2,-1/3,2");
  EXPECT_EQ(cstate::parse_pose(cstate::to_string(p)), p);
  // Rational quaternion components are scaled: (0.5, 0, 0, 0.5) ~ (1, 0, 0, 1).
  EXPECT_EQ(cstate::parse_pose("q=0.5,0,0,0.5 t=0,0,0").rotation(), Quaternion(1, 0, 0, 1));
  EXPECT_EQ(cstate::parse_pose("  q=1,0,0,0   t=0,0,0 "), Pose());
}

TEST(Pose, ParseErrorsNameTheProblem) {
  struct Case {
    const char* text;
    const char* message;
  } cases[] = {
      {"q=0,0,0,0 t=0,0,0", "q=0,0,0,0 is not a rotation"},
      {"q=1,0,0 t=0,0,0", "'q' needs 4 comma-separated numbers, got 3"},
      {"q=1,0,0,0 t=0,0", "'t' needs 3 comma-separated numbers, got 2"},
      {"q=1,0,0,0", "must have two fields"},
      {"t=0,0,0 q=1,0,0,0", "must start with q= and then t="},
      {"q=1,0,nan,0 t=0,0,0", "'nan' is not an exact number"},
      {"q=1,0,0,0 t=0,0,1/0", "'1/0' is not an exact number"},
      {"", "must have two fields"},
  };
  for (const auto& c : cases) {
    try {
      cstate::parse_pose(c.text);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const Input_error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.text << " -> " << e.what();
    }
  }
}

TEST(Pose, BitGrowthStaysBoundedWithPrimitiveQuaternions) {
  // Composing 50 quarter turns about z returns to the identity class with no growth:
  // (1,0,0,1)^4 = (−4, 0, 0, 0) ~ (1, 0, 0, 0) once made primitive.
  Pose step(Quaternion(1, 0, 0, 1), Vec3(0, 0, 0));
  Pose acc;
  for (int k = 0; k < 52; ++k) acc = acc.compose(step);
  EXPECT_EQ(acc, Pose());
}
