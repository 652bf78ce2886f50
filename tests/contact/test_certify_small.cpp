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

}  // namespace
}  // namespace cstate::test
