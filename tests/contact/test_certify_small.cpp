// certify's exact scalar (internal/sigma.hpp) has a fast representation — polynomials with
// checked 128-bit coefficients, falling back to GMP on overflow — beside the GMP-only one.
// On many random segments (rotations, translations, screws of the cube over the table and of
// a box in a concave corner, from poses in contact, near contact and apart), segment_cells
// gives the same cells (same ends, same instants) and the same states both ways; some
// starts have large quaternion entries, so that coefficients cross the 128-bit boundary.
#include "cstate/contact/certify.hpp"

#include "constraint_scenes.hpp"
#include "cstate/contact/internal/sigma.hpp"
#include "cstate/contact/path.hpp"

#include <gtest/gtest.h>

#include <random>

namespace cstate::test {
namespace {

struct Small_off {
  Small_off() { internal::Sigma::small_enabled() = false; }
  ~Small_off() { internal::Sigma::small_enabled() = true; }
};

struct Outcome {
  std::vector<Path_cell> cells;
  std::string error;  // the exception's message, when one is thrown
};

Outcome run(const Contact_body& a, const Contact_body& b, const Segment_curve& c) {
  Outcome o;
  try {
    o.cells = segment_cells(a, b, c);
  } catch (const std::exception& e) {
    o.error = e.what();
  }
  return o;
}

void expect_same(Outcome& fast, Outcome& gmp, const std::string& what) {
  ASSERT_EQ(fast.error, gmp.error) << what;
  ASSERT_EQ(fast.cells.size(), gmp.cells.size()) << what;
  for (std::size_t i = 0; i < fast.cells.size(); ++i) {
    Path_cell &x = fast.cells[i], &y = gmp.cells[i];
    EXPECT_EQ(x.instant, y.instant) << what << " cell " << i;
    EXPECT_EQ(compare(x.from, y.from), 0) << what << " cell " << i;
    EXPECT_EQ(compare(x.to, y.to), 0) << what << " cell " << i;
    EXPECT_EQ(x.state, y.state) << what << " cell " << i;
  }
}

Rational small_rational(std::mt19937& rng, int range, int den) {
  std::uniform_int_distribution<int> n(-range, range), d(1, den);
  return Rational(n(rng)) / d(rng);
}

TEST(CertifySmall, FastAndGmpScalarsGiveTheSameCellsOnRandomSegments) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube");
  const Polyhedron table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const Polyhedron corner = make(ct::corner_block(), "corner");
  const Contact_body A(cube), B(table), C(corner);
  std::mt19937 rng(20261216);
  std::uniform_int_distribution<int> kind(0, 2), q(-2, 2), lift(0, 3), scene(0, 3);
  int contact_cells = 0, total = 0;
  for (int trial = 0; trial < 240; ++trial) {
    // Start: flat on the table (or in the corner), lifted a little, or turned a little.
    const Contact_body& other = scene(rng) == 0 ? C : B;
    Quaternion r;
    if (trial % 3 == 2) {
      int x = q(rng), y = q(rng), z = q(rng);
      r = Quaternion(8, x, y, z);
    } else if (trial % 6 == 1) {
      // Large quaternion entries: coefficients around and beyond 125 bits (the boundary
      // between the 128-bit and the GMP representations).
      const Integer big = Integer(1) << (20 + trial % 24);
      r = Quaternion(big * 8 + q(rng), big * q(rng), big * q(rng) + 1, big * q(rng));
    }
    const Rational h = Rational(lift(rng)) / 10;
    const Pose from(r, Vec3(0, 0, h));
    const Rational S = Rational(1 + lift(rng), 4);
    Vec3 a(Rational(q(rng)), Rational(q(rng)), Rational(q(rng)));
    if (a == Vec3()) a = Vec3(0, 1, 0);
    const Vec3 p(small_rational(rng, 2, 2), small_rational(rng, 2, 2), small_rational(rng, 1, 2));
    const Vec3 d(small_rational(rng, 1, 4), small_rational(rng, 1, 4), small_rational(rng, 1, 4));
    Path_segment seg;
    switch (kind(rng)) {
      case 0: seg = rotation_segment(from, p, a, S, {}); break;
      case 1: seg = translation_segment(from, d == Vec3() ? Vec3(0, 0, -1) : d, S, {}); break;
      default: seg = screw_segment(from, p, a, d, S, {}); break;
    }
    const Segment_curve c = curve_from(from, seg);
    Outcome fast = run(A, other, c);
    Outcome gmp;
    {
      Small_off off;
      gmp = run(A, other, c);
    }
    expect_same(fast, gmp, "trial " + std::to_string(trial) + " from " + to_string(from));
    for (const auto& cell : fast.cells) {
      ++total;
      if (cell.state.status == Detect_status::contact) ++contact_cells;
    }
  }
  EXPECT_GT(contact_cells, 50);  // the comparison covers contact as well as separation
  EXPECT_GT(total, 700);
}

// anchored_segment: the material point X0 of A at world c moves inside A by w (in the start
// frame) and in the world by d. With q0 = (2, 1, 0, 0) (a turn of 2·atan(1/2) about x), the
// step axis a = (0, 1/3, 0) and X1 = X0 + R0ᵀ w: at every σ, R(σ)(X0 + σ R0ᵀ w) + t(σ) is
// c + σ d, where R(σ) = R(1, σa) R0 (the defining identity, checked exactly at σ = 0, 1/2, 1).
// Sums and differences across the two representations, updated in place: a small value
// (coefficients within 2^125) plus or minus a large one (a coefficient 2^130 + 7), the large
// one minus a small one, and a value minus itself (the same object on both sides), each the
// integer polynomial that Polynomial's own arithmetic gives.
TEST(CertifySmall, SumsAcrossTheRepresentationsAreTheIntegerPolynomials) {
  Integer big_c;
  mpz_ui_pow_ui(big_c.get_mpz_t(), 2, 130);
  big_c += 7;
  const Polynomial ps({Integer(3), Integer(-5), Integer(2)});  // 2σ² − 5σ + 3
  const Polynomial pb({Integer(1), big_c});                     // (2^130 + 7)σ + 1
  const internal::Sigma s(ps), b(pb);
  ASSERT_TRUE(s.is_small());
  ASSERT_FALSE(b.is_small());
  Polynomial want = ps;
  want += pb;
  EXPECT_EQ((s + b).polynomial(), want);
  want = ps;
  want -= pb;
  EXPECT_EQ((s - b).polynomial(), want);
  want = pb;
  want -= ps;
  EXPECT_EQ((b - s).polynomial(), want);
  internal::Sigma x = b;
  x -= x;
  EXPECT_EQ(x.polynomial(), Polynomial());
  x = b;
  x += x;
  want = pb;
  want += pb;
  EXPECT_EQ(x.polynomial(), want);
  EXPECT_EQ(b.polynomial(), pb);  // the operands are unchanged
  EXPECT_EQ(s.polynomial(), ps);
}

TEST(Path, AnchoredSegmentKeepsTheMovingAnchorOnItsLine) {
  const Pose from(Quaternion(2, 1, 0, 0), Vec3(1, Rational(-2, 3), 5));
  const Vec3 X0(Rational(1, 2), 0, Rational(1, 4)), w(Rational(1, 5), -1, 0), d(3, 0, Rational(-1, 7)), a(0, Rational(1, 3), 0);
  const Vec3 c = from.apply(X0);
  const Path_segment seg = anchored_segment(from, c, a, w, d, Rational(1), Contact_formation());
  const Vec3 Rtw = from.inverse().apply_to_vector(w);  // R0ᵀ w: the displacement in A's frame
  const Segment_curve curve = curve_from(from, seg);
  for (const Rational& sigma : {Rational(0), Rational(1, 2), Rational(1)}) {
    const Pose p = curve.at(sigma);
    EXPECT_EQ(p.apply(X0 + sigma * Rtw), c + sigma * d) << "sigma " << to_string(sigma);
    EXPECT_EQ(p.rotation(), Quaternion::from_rationals(Rational(1), sigma * a.x, sigma * a.y, sigma * a.z) * from.rotation());
  }
  EXPECT_EQ(curve.at(Rational(0)), from);
  // w = 0 is screw_segment (the same numerators), a = 0 a translation by d − w.
  EXPECT_EQ(anchored_segment(from, c, a, Vec3(), d, Rational(1), Contact_formation()).t,
            screw_segment(from, c, a, d, Rational(1), Contact_formation()).t);
  const Pose moved = traversal_end(from, anchored_segment(from, c, Vec3(), w, d, Rational(1), Contact_formation()));
  EXPECT_EQ(moved, Pose(from.rotation(), from.translation() + d - w));
}

}  // namespace
}  // namespace cstate::test
