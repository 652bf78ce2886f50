// Adversarial tests of the filter stages of relation() (issue 6, item 5): near-degenerate
// queries at offsets of 2^-40 ... 2^-60 from touching, where the certified double stage's
// error bound (proofs/relation-double-filter.md) is closest to wrong. Every answer is
// compared with the exact stage alone (internal::relation_exact: every pair, every axis, in
// GMP), with the swapped query, and, for the scenes built by hand, with the answer derived
// from the geometry.
#include "cstate/kernel/internal/relation_builds.hpp"
#include "cstate/kernel/non_penetration.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include "test_models.hpp"

#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using cstate::Body;
using cstate::Polyhedron;
using cstate::Pose;
using cstate::Quaternion;
using cstate::Rational;
using cstate::Relation;
using cstate::Vec3;

// A test mesh, moved exactly by g, as a validated polyhedron (through the OFF reader).
Polyhedron polyhedron(const cstate::test::Mesh& m, const Pose& g, const std::string& name) {
  std::ostringstream off;
  off << "OFF\n" << m.points.size() << " " << m.faces.size() << " 0\n";
  for (const Vec3& p : m.points) {
    const Vec3 q = g.apply(p);
    off << cstate::to_string(q.x) << " " << cstate::to_string(q.y) << " " << cstate::to_string(q.z) << "\n";
  }
  for (const auto& f : m.faces) {
    off << f.size();
    for (int v : f) off << " " << v;
    off << "\n";
  }
  return cstate::parse_off(off.str(), name);
}

Rational pow2(int k) {  // 2^k, k may be negative
  Rational r(1);
  for (int i = 0; i < (k < 0 ? -k : k); ++i) r *= 2;
  return k < 0 ? Rational(1) / r : r;
}

// The offsets: 0 and ±2^-k for k = 40, 42, ..., 60.
std::vector<Rational> offsets() {
  std::vector<Rational> out{Rational(0)};
  for (int k = 40; k <= 60; k += 2) {
    out.push_back(pow2(-k));
    out.push_back(-pow2(-k));
  }
  return out;
}

struct Scene {
  Polyhedron a, b;
  Body ba, bb;
  Scene(Polyhedron a_, Polyhedron b_) : a(std::move(a_)), b(std::move(b_)), ba(a), bb(b) {}
};

// relation() against the exact stage alone and the swapped query; returns relation().
Relation checked(const Scene& s, const Pose& pose, cstate::Relation_stats& st) {
  const Relation r = cstate::relation(s.ba, s.bb, pose, &st);
  EXPECT_EQ(r, cstate::internal::relation_exact(s.ba, s.bb, pose)) << cstate::to_string(pose);
  EXPECT_EQ(r, cstate::relation(s.bb, s.ba, pose.inverse())) << cstate::to_string(pose);
  return r;
}

// The whole-scene motions G: the identity and rational rotations with translations (so the
// face planes of B are no longer axis-aligned and the coordinates have denominators).
std::vector<Pose> scene_motions() {
  return {Pose(),
          Pose(Quaternion(3, 1, 1, 1), Vec3(Rational(1) / 3, -2, Rational(5) / 7)),
          Pose(Quaternion(7, 2, -3, 5), Vec3(Rational(-11) / 13, Rational(1) / 17, 3))};
}

// Scene by hand. B = the box [0,4]² × [0,1] (top face z = 1, centre c = (2,2,1)). A is
// rotated by R(q); let L be the set of A's vertices lowest in z after the rotation (one
// vertex, an edge or a face, by the choice of q) and m their centroid, a point of the lowest
// feature of A (convex A: the centroid of a face's or edge's vertices lies in it; for the
// L-block under rotations about z the lowest feature is the L-shaped bottom face and m =
// (1,1,0) rotated, its reflex corner, a point of that face). A is translated by
// t = c + δ e_z − R m, so A ⊂ {z ≥ 1 + δ} and p = (2,2,1+δ) ∈ A. Then:
//   δ > 0: A ⊂ {z ≥ 1 + δ} and B ⊂ {z ≤ 1} are disjoint                 → separated;
//   δ = 0: the interiors lie in {z > 1} and {z < 1}; p = c is in both      → touching;
//   δ < 0 (|δ| < 1): p lies strictly inside B ([0,4]² × (0,1)), so a
//          neighbourhood of p is in B and meets int A (A is a closed solid) → penetrating.
// Under a whole-scene rigid motion G (B moved to G(B), A's pose composed with G) the answer
// is the same: relations are invariant under rigid motions.
Relation expected(const Rational& d) {
  return sgn(d) > 0 ? Relation::separated : (sgn(d) == 0 ? Relation::touching : Relation::penetrating);
}

Pose placed(const Polyhedron& a, const Quaternion& q, const Rational& d) {
  const Pose rot(q, Vec3());
  Rational low;
  bool first = true;
  for (const auto& v : a.vertices()) {
    const Rational z = rot.apply(v.point).z;
    if (first || z < low) low = z;
    first = false;
  }
  Vec3 m;
  long n = 0;
  for (const auto& v : a.vertices()) {
    const Vec3 x = rot.apply(v.point);
    if (x.z == low) {
      m += x;
      ++n;
    }
  }
  m = m / Rational(n);
  return Pose(q, Vec3(2, 2, Rational(1) + d) - m);
}

struct Hand_case {
  const char* what;
  cstate::test::Mesh a;
  Quaternion q;
};

TEST(NonPenetrationAdversarial, FaceEdgeVertexContactsOffsetByTinyAmounts) {
  const cstate::test::Mesh box_b = cstate::test::box(0, 0, 0, 4, 4, 1);
  const cstate::test::Mesh cube = cstate::test::box(0, 0, 0, 1, 1, 1);
  const std::vector<Hand_case> cases = {
      {"cube face (identity)", cube, Quaternion(1, 0, 0, 0)},
      {"cube face (about z, cos 3/5)", cube, Quaternion(2, 0, 0, 1)},
      {"cube edge (about x, cos 3/5)", cube, Quaternion(2, 1, 0, 0)},
      {"cube edge (about y, cos 4/5)", cube, Quaternion(3, 0, 1, 0)},
      {"cube vertex (generic)", cube, Quaternion(3, 1, 2, 1)},
      {"cube vertex (generic)", cube, Quaternion(7, 2, 3, 5)},
      {"L-block face", cstate::test::l_block(), Quaternion(1, 0, 0, 0)},
      {"L-block face (about z)", cstate::test::l_block(), Quaternion(5, 0, 0, 3)},
  };
  cstate::Relation_stats st;
  int queries = 0;
  for (const Pose& g : scene_motions()) {
    for (const Hand_case& hc : cases) {
      // A at its file coordinates (it moves by its pose); B moved by G.
      Scene s(polyhedron(hc.a, Pose(), "a.off"), polyhedron(box_b, g, "b.off"));
      for (const Rational& d : offsets()) {
        const Pose pose = g.compose(placed(s.a, hc.q, d));
        EXPECT_EQ(checked(s, pose, st), expected(d)) << hc.what << ", offset " << cstate::to_string(d);
        ++queries;
      }
    }
  }
  EXPECT_EQ(queries, 3 * 8 * 23);
  // The offsets are far below what doubles resolve on these magnitudes, so the exact stages
  // must have run on many of them (the filters did not answer what they cannot prove).
  EXPECT_GE(st.queries_with_exact, static_cast<std::uint64_t>(queries / 4));
}

// Generic near-degenerate poses: a random rational rotation of A; A's lowest vertex along
// the outward normal n of a random face f of B is put exactly on f's plane at a vertex of
// f, at the midpoint of an edge of f, or at f's vertex centroid (vertex-vertex, vertex-edge,
// vertex-face contacts; with other features of A near B these make edge-edge contacts too),
// then moved by δ · u for δ among the offsets and u one of n, −n, an edge direction of f, or
// a random small integer direction. No answer is derived by hand here: every one must equal
// the exact stage's, and the swapped query's.
TEST(NonPenetrationAdversarial, RandomContactsOffsetByTinyAmounts) {
  const std::vector<std::pair<cstate::test::Mesh, cstate::test::Mesh>> pairs = {
      {cstate::test::box(0, 0, 0, 1, 1, 1), cstate::test::box(0, 0, 0, 2, 3, 1)},
      {cstate::test::l_block(), cstate::test::l_block()},
      {cstate::test::box(0, 0, 0, 1, 2, 1), cstate::test::plate_with_hole()},
  };
  std::mt19937_64 rng(0xad7e5a11u);
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  std::uniform_int_distribution<long> small(-4, 4);
  cstate::Relation_stats st;
  int queries = 0, counts[3] = {0, 0, 0};
  for (const auto& [ma, mb] : pairs) {
    for (const Pose& g : scene_motions()) {
      Scene s(polyhedron(ma, Pose(), "a.off"), polyhedron(mb, g, "b.off"));
      const auto offs = offsets();
      for (int trial = 0; trial < 24; ++trial) {
        long w = small(rng), x = small(rng), y = small(rng), z = small(rng);
        if (w == 0 && x == 0 && y == 0 && z == 0) w = 1;
        const Quaternion q(w, x, y, z);
        const Pose rot(q, Vec3());
        const auto& f = s.b.faces()[pick(s.b.faces().size())];
        const auto& loop = f.loops[0];
        // The target point on f.
        Vec3 target;
        const int mode = static_cast<int>(pick(3));
        const std::size_t k = pick(loop.size());
        const Vec3& v0 = s.b.vertex(loop[k]).point;
        const Vec3& v1 = s.b.vertex(loop[(k + 1) % loop.size()]).point;
        if (mode == 0) target = v0;
        else if (mode == 1) target = (v0 + v1) / Rational(2);
        else {
          for (int v : loop) target += s.b.vertex(v).point;
          target = target / Rational(static_cast<long>(loop.size()));
        }
        // A's lowest vertex along n.
        Vec3 low;
        bool first = true;
        Rational m;
        for (const auto& v : s.a.vertices()) {
          const Vec3 x = rot.apply(v.point);
          const Rational h = cstate::dot(f.normal, x);
          if (first || h < m) {
            m = h;
            low = x;
            first = false;
          }
        }
        const Vec3 dirs[4] = {f.normal, -f.normal, v1 - v0, Vec3(small(rng), small(rng), small(rng))};
        for (const Vec3& u : dirs)
          for (const Rational& d : offs) {
            const Pose pose(q, target - low + d * u);
            ++counts[static_cast<int>(checked(s, pose, st))];
            ++queries;
          }
      }
    }
  }
  EXPECT_EQ(queries, 3 * 3 * 24 * 4 * 23);
  // A rich mix: each answer on at least 10% of the queries, and the exact stages ran often.
  for (int c : counts) EXPECT_GE(c, queries / 10);
  EXPECT_GE(st.queries_with_exact, static_cast<std::uint64_t>(queries / 10));
}

}  // namespace

namespace {

// A comb profile (a bar y in [0,1] with `teeth` teeth [2i, 2i+1] × [1,3]) extruded over z
// in [0,1]: teeth + 1 convex pieces, all with edges along z.
cstate::test::Mesh comb_prism(int teeth) {
  std::vector<std::pair<Rational, Rational>> poly{{0, 0}, {2 * teeth - 1, 0}};
  for (int i = teeth - 1; i >= 0; --i) {
    poly.emplace_back(2 * i + 1, 1);
    poly.emplace_back(2 * i + 1, 3);
    poly.emplace_back(2 * i, 3);
    if (i > 0) poly.emplace_back(2 * i, 1);
  }
  return cstate::test::extrude(poly, 0, 1);
}

}  // namespace

// Rotations about z keep A's z-edges parallel to B's: their cross product is a zero axis,
// which the certified double stage cannot prove zero, so every piece pair stays open there,
// and relation() decides such a pair at once by the exact stage (in doubles or Int128) so
// that a penetrating pair still ends the traversal; pairs too large for that (translation
// denominators with more than 62 bits) stay open for the interval and GMP stages. Random
// poses of three sizes of numbers, one for each of those paths (small denominators; odd
// denominators near 2^26, beyond the bound of exact doubles; near 2^63, beyond Int128's
// inputs), each compared with the exact stage alone and with the swapped query.
TEST(NonPenetrationAdversarial, ParallelEdgesUnderRotationsAboutAnAxis) {
  Scene s(polyhedron(comb_prism(4), Pose(), "a.off"), polyhedron(comb_prism(4), Pose(), "b.off"));
  std::mt19937_64 rng(0x9a7a11e1u);
  std::uniform_int_distribution<long> coef(-5, 5);
  const long dens[3] = {8, (1L << 26) + 1, (1L << 62) + 1};
  cstate::Relation_stats st;
  int counts[3] = {0, 0, 0};
  for (const long den : dens) {
    for (int k = 0; k < 120; ++k) {
      long w = coef(rng), z = coef(rng);
      if (w == 0 && z == 0) w = 1;
      // About z, or about x or y (the model's x- and y-edges are parallel then).
      const int axis = k % 3;
      const Quaternion q(w, axis == 1 ? z : 0, axis == 2 ? z : 0, axis == 0 ? z : 0);
      auto coord = [&](long lo, long hi) -> Rational {
        const long n = std::uniform_int_distribution<long>(0, 64)(rng);
        return Rational(lo) + Rational(hi - lo) * Rational(n) / 64 +
               Rational(std::uniform_int_distribution<long>(-3, 3)(rng)) / Rational(mpz_class(std::to_string(den)));
      };
      const Pose pose(q, Vec3(coord(-4, 8), coord(-3, 4), coord(-2, 2)));
      ++counts[static_cast<int>(checked(s, pose, st))];
    }
  }
  // Mostly penetrating (A's box overlaps B's), with some of each other answer.
  EXPECT_GE(counts[static_cast<int>(Relation::penetrating)], 120);
  EXPECT_GE(counts[static_cast<int>(Relation::separated)], 10);
  EXPECT_GE(st.queries_with_exact, 60u);
}
