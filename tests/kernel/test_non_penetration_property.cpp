// Property tests of relation() against the independent Nef oracle (nef_relation).
//
// For each model pair, 2000 exact rational poses (fixed seed, std::mt19937_64) are drawn:
//  * rotations: random small integer quaternions, or one of the 24 axis-aligned rotations;
//  * translations, one of
//      generic   — a random rational point around B,
//      coincide  — a point of A (vertex, rational point of an edge or of a face triangle) is
//                  put exactly on a point of B (vertex, edge point, face point),
//      support   — A's extreme vertex along the inward normal of a face of B is put exactly
//                  in that face plane, near the face,
//      scripted  — pair-specific exact contact families (sliding in the slot, resting on a
//                  face, interlocking L's), with exact 0 / ±10^-k perturbations.
// Every answer must equal the oracle's, and the swapped query relation(B, A, C^-1) must give
// the same answer. The counts of each class are printed and each class must occur often, so
// the test cannot pass trivially. A second test moves the whole scene by random rational
// rigid motions (B's points by g, A's by h, pose' = g ∘ C ∘ h^-1, both bodies decomposed
// again in their moved frames) and requires the same answers (all poses against relation on
// the unmoved scene, a subset also against the oracle on the moved scene).
#include "cstate/kernel/internal/nef_oracle.hpp"
#include "cstate/kernel/internal/surface_relation.hpp"
#include "cstate/kernel/non_penetration.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

using cstate::Body;
using cstate::Integer;
using cstate::Nef_body;
using cstate::Polyhedron;
using cstate::Pose;
using cstate::Quaternion;
using cstate::Rational;
using cstate::Relation;
using cstate::Vec3;

constexpr int poses_per_pair = 2000;

std::string model_path(const std::string& name) {
  return std::string(CSTATE_SOURCE_DIR) + "/datasets/models/" + name + ".off";
}

Rational pow10_inv(int e) {
  Integer d;
  mpz_ui_pow_ui(d.get_mpz_t(), 10, static_cast<unsigned long>(e));
  return Rational(Integer(1), d);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  long integer(long lo, long hi) { return std::uniform_int_distribution<long>(lo, hi)(g_); }
  bool coin(double p = 0.5) { return std::uniform_real_distribution<double>(0, 1)(g_) < p; }
  // A rational in [lo, hi] with denominator from a small set.
  Rational rational(const Rational& lo, const Rational& hi) {
    static const long dens[] = {1, 2, 3, 4, 5, 8, 16};
    long d = dens[integer(0, 6)];
    Rational f(integer(0, d), d);
    f.canonicalize();  // mpq_class(n, d) is not canonical by itself
    return lo + (hi - lo) * f;
  }
  Rational unit() { return rational(0, 1); }
  template <class T>
  const T& pick(const std::vector<T>& v) { return v[static_cast<std::size_t>(integer(0, static_cast<long>(v.size()) - 1))]; }

 private:
  std::mt19937_64 g_;
};

// The 24 rotations that map the coordinate axes onto coordinate axes.
std::vector<Quaternion> axis_rotations() {
  std::set<std::array<long, 4>> seen;
  std::vector<Quaternion> out;
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int c = -1; c <= 1; ++c)
        for (int d = -1; d <= 1; ++d) {
          int nz = (a != 0) + (b != 0) + (c != 0) + (d != 0);
          if (nz == 0 || nz == 3) continue;  // nz = 3 gives a non-octahedral rotation
          Quaternion q(a, b, c, d);
          std::array<long, 4> key{q.w().get_si(), q.x().get_si(), q.y().get_si(), q.z().get_si()};
          if (seen.insert(key).second) out.push_back(q);
        }
  return out;
}

// Small components one time in three, otherwise components up to ±30000, whose
// coordinates exceed 53 bits once moved, so that the interval stage cannot settle exact
// ties and the exact (mpz) stage is exercised against the oracle too.
Quaternion random_quaternion(Rng& rng) {
  const long r = rng.integer(0, 2) == 0 ? 3 : 30000;
  for (;;) {
    long w = rng.integer(-r, r), x = rng.integer(-r, r), y = rng.integer(-r, r), z = rng.integer(-r, r);
    if (w != 0 || x != 0 || y != 0 || z != 0) return Quaternion(w, x, y, z);
  }
}

// A model with everything the test needs.
struct Model {
  Polyhedron poly;
  Body body;
  Body surface;  // the same body decided by the surface method (no convex pieces)
  std::unique_ptr<Nef_body> nef;
  explicit Model(Polyhedron p, bool with_nef = true)
      : poly(std::move(p)), body(cstate::internal::make_body(poly, cstate::internal::Relation_method::convex_pieces)),
        surface(cstate::internal::make_body(poly, cstate::internal::Relation_method::surface)) {
    if (with_nef) nef = std::make_unique<Nef_body>(poly);
  }
};

Polyhedron moved_polyhedron(const Polyhedron& p, const Pose& g) {
  std::vector<Vec3> pts;
  for (const Vec3& x : p.input_points()) pts.push_back(g.apply(x));
  std::vector<std::vector<int>> faces;
  for (const auto& t : p.triangles()) faces.push_back({t[0], t[1], t[2]});
  return Polyhedron(pts, faces, p.name() + " (moved)");
}

// Random exact points on the elements of a polyhedron.
Vec3 point_on_vertex(const Polyhedron& p, Rng& rng) {
  return p.vertex(static_cast<int>(rng.integer(0, static_cast<long>(p.vertices().size()) - 1))).point;
}
Vec3 point_on_edge(const Polyhedron& p, Rng& rng) {
  int e = static_cast<int>(rng.integer(0, static_cast<long>(p.edges().size()) - 1));
  return p.edge_source(e) + rng.unit() * p.edge_direction(e);
}
Vec3 point_in_triangle(const Polyhedron& p, std::size_t t, Rng& rng) {
  const auto& tri = p.triangles()[t];
  Rational u = rng.unit(), v = rng.unit();
  if (u + v > 1) {
    u = 1 - u;
    v = 1 - v;
  }
  const auto& pts = p.input_points();
  const Vec3& a = pts[static_cast<std::size_t>(tri[0])];
  return a + u * (pts[static_cast<std::size_t>(tri[1])] - a) + v * (pts[static_cast<std::size_t>(tri[2])] - a);
}
Vec3 point_on_face(const Polyhedron& p, Rng& rng) {
  return point_in_triangle(p, static_cast<std::size_t>(rng.integer(0, static_cast<long>(p.triangles().size()) - 1)), rng);
}
Vec3 point_on_element(const Polyhedron& p, Rng& rng) {
  switch (rng.integer(0, 2)) {
    case 0: return point_on_vertex(p, rng);
    case 1: return point_on_edge(p, rng);
    default: return point_on_face(p, rng);
  }
}

std::array<Vec3, 2> bounds(const std::vector<Vec3>& pts) {
  Vec3 lo = pts[0], hi = pts[0];
  for (const Vec3& x : pts)
    for (int i = 0; i < 3; ++i) {
      if (x[i] < lo[i]) lo[i] = x[i];
      if (x[i] > hi[i]) hi[i] = x[i];
    }
  return {lo, hi};
}

// A small exact perturbation: 0 (half the time) or ±10^-k.
Rational perturbation(Rng& rng) {
  if (rng.coin()) return Rational(0);
  Rational e = pow10_inv(static_cast<int>(rng.integer(3, 9)));
  return rng.coin() ? e : Rational(-e);
}

using Scripted = std::function<Pose(Rng&)>;

struct Pair_case {
  const char* a;
  const char* b;
  Scripted scripted;  // may be empty
};

Pose random_pose(const Model& a, const Model& b, const Pair_case& pc, Rng& rng) {
  static const std::vector<Quaternion> axis = axis_rotations();
  const int mode = static_cast<int>(rng.integer(0, pc.scripted ? 3 : 2));
  if (mode == 3) return pc.scripted(rng);
  Quaternion q = rng.coin() ? rng.pick(axis) : random_quaternion(rng);
  Pose rot(q, Vec3());
  switch (mode) {
    case 0: {  // generic: A's reference point anywhere around B
      auto bb = bounds(b.poly.input_points());
      Vec3 t;
      for (int i = 0; i < 3; ++i) t[i] = rng.rational(bb[0][i] - 2, bb[1][i] + 1);
      return Pose(q, t);
    }
    case 1: {  // a point of A onto a point of B
      Vec3 pa = point_on_element(a.poly, rng);
      Vec3 pb = point_on_element(b.poly, rng);
      return Pose(q, pb - rot.apply(pa));
    }
    default: {  // A's extreme vertex along -n into the plane of a face of B, near the face
      const auto& faces = b.poly.faces();
      int f = static_cast<int>(rng.integer(0, static_cast<long>(faces.size()) - 1));
      const Vec3& n = faces[static_cast<std::size_t>(f)].normal;
      const Rational& off = faces[static_cast<std::size_t>(f)].offset;
      // Lowest vertex of R·A along n.
      Vec3 low;
      Rational m;
      bool first = true;
      for (const auto& v : a.poly.vertices()) {
        Vec3 x = rot.apply(v.point);
        Rational d = cstate::dot(n, x);
        if (first || d < m) {
          m = d;
          low = x;
          first = false;
        }
      }
      // A point of face f (a triangle of one of its input faces), then project t onto
      // n·(low + t) = off.
      std::vector<std::size_t> tris;
      const auto& tf = b.poly.triangle_input_face();
      const auto& iff = b.poly.input_face_to_face();
      for (std::size_t t = 0; t < tf.size(); ++t)
        if (iff[static_cast<std::size_t>(tf[t])] == f) tris.push_back(t);
      Vec3 target = point_in_triangle(b.poly, rng.pick(tris), rng);
      Vec3 t0 = target - low;
      if (rng.coin()) t0 += Vec3(rng.rational(-1, 1), rng.rational(-1, 1), rng.rational(-1, 1));
      Vec3 t = t0 + ((off - m - cstate::dot(n, t0)) / cstate::dot(n, n)) * n;
      return Pose(q, t);
    }
  }
}

struct Counts {
  int n[3] = {0, 0, 0};
  void add(Relation r) { ++n[static_cast<int>(r)]; }
  int sep() const { return n[0]; }
  int touch() const { return n[1]; }
  int pen() const { return n[2]; }
};

// Scripted families.
Pose box_in_slot(Rng& rng) {
  // box [0,2]x[0,2]x[0,1] in slot [1,3]x(y)x[1,2]: the rotations about z by multiples of 90
  // degrees, optionally composed with 180 degrees about x, keep the box's footprint 2x2 and
  // height 1; t puts the rotated box's min corner at (1, s, 1) plus exact perturbations.
  static const std::vector<Quaternion> qs = {
      Quaternion(1, 0, 0, 0), Quaternion(1, 0, 0, 1), Quaternion(0, 0, 0, 1), Quaternion(1, 0, 0, -1),
      Quaternion(0, 1, 0, 0), Quaternion(0, 1, 1, 0), Quaternion(0, 0, 1, 0), Quaternion(0, 1, -1, 0)};
  Quaternion q = rng.pick(qs);
  Pose rot(q, Vec3());
  std::vector<Vec3> pts;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) pts.push_back(rot.apply(Vec3(2 * i, 2 * j, k)));
  Vec3 lo = bounds(pts)[0];
  Vec3 corner(1 + perturbation(rng), rng.rational(-3, 3), 1 + perturbation(rng));
  return Pose(q, corner - lo);
}

Pose cube_on_box(Rng& rng) {
  // cube resting on or next to the box [0,2]x[0,2]x[0,1], axis-aligned, exact offsets.
  Vec3 t(rng.rational(-1, 2), rng.rational(-1, 2), 1 + perturbation(rng));
  if (rng.coin()) t = Vec3(2 + perturbation(rng), rng.rational(-1, 2), rng.rational(-1, 1));
  return Pose::translation_by(t);
}

Pose interlocked_l(Rng& rng) {
  // Two L's interlocked (180 degrees about y, t = (3, s, 3)), slid along y and perturbed.
  return Pose(Quaternion(0, 0, 1, 0), Vec3(3 + perturbation(rng), rng.rational(-2, 2), 3 + perturbation(rng)));
}

Pose cube_in_hole(Rng& rng) {
  // Cube sliding through the hole [1,2]x[1,2] of the plate along z, perturbed sideways.
  return Pose::translation_by(Vec3(1 + perturbation(rng), 1 + perturbation(rng), rng.rational(-2, 2)));
}

Pose l_in_slot(Rng& rng) {
  // The L (2 wide in x) exactly fills the slot width: t = (1, s, 1), slid along y, perturbed.
  return Pose::translation_by(Vec3(1 + perturbation(rng), rng.rational(-2, 2), 1 + perturbation(rng)));
}

const std::vector<Pair_case>& pair_cases() {
  static const std::vector<Pair_case> cases = {
      {"cube", "box", cube_on_box},              // convex / convex
      {"l_block", "l_block", interlocked_l},     // non-convex / non-convex
      {"box", "slot", box_in_slot},              // tight slot
      {"cube", "plate_with_hole", cube_in_hole}, // genus 1
      {"l_block", "slot", l_in_slot},            // non-convex / non-convex
      // Surface_method only (below): the remaining models of datasets/models.
      {"comb_25", "comb_25", nullptr},           // 102 faces each, 48 concave edges
      {"cube", "comb", nullptr},                 // 1,002 faces, 251 convex pieces
      {"plate_with_hole", "l_block", nullptr},
  };
  return cases;
}

std::map<std::string, std::unique_ptr<Model>>& model_cache() {
  static std::map<std::string, std::unique_ptr<Model>> m;
  return m;
}
const Model& model(const std::string& name) {
  auto& m = model_cache();
  auto it = m.find(name);
  if (it == m.end()) it = m.emplace(name, std::make_unique<Model>(cstate::read_polyhedron(model_path(name)))).first;
  return *it->second;
}

std::vector<Pose> poses_for(std::size_t index) {
  const Pair_case& pc = pair_cases()[index];
  const Model& a = model(pc.a);
  const Model& b = model(pc.b);
  Rng rng(0x5eed0000u + index);
  std::vector<Pose> out;
  for (int k = 0; k < poses_per_pair; ++k) out.push_back(random_pose(a, b, pc, rng));
  return out;
}

class Against_oracle : public ::testing::TestWithParam<std::size_t> {};

TEST_P(Against_oracle, AgreesOnEveryPose) {
  const Pair_case& pc = pair_cases()[GetParam()];
  const Model& a = model(pc.a);
  const Model& b = model(pc.b);
  auto start = std::chrono::steady_clock::now();
  std::vector<Pose> poses = poses_for(GetParam());
  Counts counts;
  cstate::Relation_stats stats;
  int mismatches = 0;
  for (const Pose& c : poses) {
    Relation r = cstate::relation(a.body, b.body, c, &stats);
    Relation oracle = cstate::nef_relation(a.poly, *b.nef, c);
    Relation swapped = cstate::relation(b.body, a.body, c.inverse());
    counts.add(oracle);
    if (r != oracle || swapped != oracle) {
      ++mismatches;
      if (mismatches <= 10)
        ADD_FAILURE() << pc.a << " vs " << pc.b << " pose " << cstate::to_string(c) << ": relation "
                      << cstate::to_string(r) << ", swapped " << cstate::to_string(swapped) << ", oracle "
                      << cstate::to_string(oracle);
    }
  }
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ counts   ] %s vs %s: %d poses: separated %d, touching %d, penetrating %d; "
              "queries with exact path %llu of %llu, exact axis tests %llu of %llu; %.1f s\n",
              pc.a, pc.b, poses_per_pair, counts.sep(), counts.touch(), counts.pen(),
              static_cast<unsigned long long>(stats.queries_with_exact), static_cast<unsigned long long>(stats.queries),
              static_cast<unsigned long long>(stats.exact_axis_tests), static_cast<unsigned long long>(stats.axis_tests),
              secs);
  EXPECT_EQ(mismatches, 0);
  // The mix must be rich: every class at least 10% of the poses, and at least 4% of the
  // queries need the exact path (exact ties the intervals cannot settle).
  EXPECT_GE(counts.sep(), poses_per_pair / 10);
  EXPECT_GE(counts.touch(), poses_per_pair / 10);
  EXPECT_GE(counts.pen(), poses_per_pair / 10);
  EXPECT_GE(stats.queries_with_exact, static_cast<std::uint64_t>(poses_per_pair / 25));
}

class Moved_scene : public ::testing::TestWithParam<std::size_t> {};

TEST_P(Moved_scene, SameAnswers) {
  const Pair_case& pc = pair_cases()[GetParam()];
  const Model& a = model(pc.a);
  const Model& b = model(pc.b);
  std::vector<Pose> poses = poses_for(GetParam());
  std::vector<Relation> expected;
  for (const Pose& c : poses) expected.push_back(cstate::relation(a.body, b.body, c));
  Rng rng(0xabcdef00u + GetParam());
  constexpr int motions = 2;
  constexpr int oracle_checks = 60;  // per motion, on the moved scene
  Counts counts;
  for (int m = 0; m < motions; ++m) {
    Pose g(random_quaternion(rng), Vec3(rng.rational(-5, 5), rng.rational(-5, 5), rng.rational(-5, 5)));
    Pose h(random_quaternion(rng), Vec3(rng.rational(-5, 5), rng.rational(-5, 5), rng.rational(-5, 5)));
    Model am(moved_polyhedron(a.poly, h), false);
    Model bm(moved_polyhedron(b.poly, g), true);
    Pose h_inv = h.inverse();
    int mismatches = 0;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      Pose c = g.compose(poses[k]).compose(h_inv);
      Relation r = cstate::relation(am.body, bm.body, c);
      counts.add(r);
      bool bad = r != expected[k];
      if (static_cast<int>(k) < oracle_checks) bad = bad || cstate::nef_relation(am.poly, *bm.nef, c) != expected[k];
      if (bad && ++mismatches <= 10)
        ADD_FAILURE() << pc.a << " vs " << pc.b << " motion g=" << cstate::to_string(g) << " h=" << cstate::to_string(h)
                      << " pose " << cstate::to_string(poses[k]) << ": moved scene " << cstate::to_string(r)
                      << ", expected " << cstate::to_string(expected[k]);
    }
    EXPECT_EQ(mismatches, 0);
  }
  std::printf("[ counts   ] moved %s vs %s: %d motions x %d poses: separated %d, touching %d, penetrating %d\n", pc.a,
              pc.b, motions, poses_per_pair, counts.sep(), counts.touch(), counts.pen());
  EXPECT_GE(counts.touch(), motions * poses_per_pair / 10);
}

// The surface method (forced on both bodies, and on one of them) against the convex pieces
// on every pose of every pair, and against the Nef oracle on the first poses. Both methods
// decide the same exact predicate, so any difference is a bug in one of them.
class Surface_method : public ::testing::TestWithParam<std::size_t> {};

TEST_P(Surface_method, AgreesWithPiecesAndOracle) {
  const Pair_case& pc = pair_cases()[GetParam()];
  const Model& a = model(pc.a);
  const Model& b = model(pc.b);
  std::vector<Pose> poses = poses_for(GetParam());
  // The Nef oracle costs ~10 ms per query on small models, far more on the combs (the
  // pieces, checked against the oracle above, are the reference for every pose).
  const int oracle_checks = a.poly.faces().size() + b.poly.faces().size() > 100 ? 40 : 400;
  Counts counts;
  cstate::Relation_stats stats;
  int mismatches = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Pose& c = poses[k];
    const Relation expected = cstate::relation(a.body, b.body, c);
    const Relation r = cstate::relation(a.surface, b.surface, c, &stats);
    const Relation swapped = cstate::relation(b.surface, a.surface, c.inverse());
    const Relation mixed = cstate::relation(a.surface, b.body, c);  // one body forces the surface method
    counts.add(expected);
    bool bad = r != expected || swapped != expected || mixed != expected;
    if (static_cast<int>(k) < oracle_checks) bad = bad || cstate::nef_relation(a.poly, *b.nef, c) != expected;
    if (bad && ++mismatches <= 10)
      ADD_FAILURE() << pc.a << " vs " << pc.b << " pose " << cstate::to_string(c) << ": surface " << cstate::to_string(r)
                    << ", swapped " << cstate::to_string(swapped) << ", mixed " << cstate::to_string(mixed)
                    << ", pieces " << cstate::to_string(expected);
  }
  std::printf("[ counts   ] surface %s vs %s: separated %d, touching %d, penetrating %d; %llu surface queries, "
              "%llu triangle pairs\n",
              pc.a, pc.b, counts.sep(), counts.touch(), counts.pen(),
              static_cast<unsigned long long>(stats.surface_queries),
              static_cast<unsigned long long>(stats.triangle_pairs_tested));
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(stats.surface_queries, static_cast<std::uint64_t>(poses_per_pair));
  EXPECT_GE(counts.touch(), poses_per_pair / 10);
}

std::string pair_name(const ::testing::TestParamInfo<std::size_t>& info) {
  const Pair_case& pc = pair_cases()[info.param];
  return std::string(pc.a) + "_vs_" + pc.b;
}

INSTANTIATE_TEST_SUITE_P(Pairs, Against_oracle, ::testing::Range<std::size_t>(0, 5), pair_name);
INSTANTIATE_TEST_SUITE_P(Pairs, Moved_scene, ::testing::Range<std::size_t>(0, 5), pair_name);
INSTANTIATE_TEST_SUITE_P(Pairs, Surface_method, ::testing::Range<std::size_t>(0, pair_cases().size()), pair_name);

// After the pairs above (gtest runs suites in order of definition within this file; the test
// reruns one pair when run alone): every branch of the surface method's case analysis ran
// (proofs/relation-surface.md), so the agreement above covers each of them.
TEST(Surface_method_coverage, EveryCaseRuns) {
  using cstate::internal::surface_case_counts;
  if (surface_case_counts().face_face == 0) {  // run alone: exercise one pair
    const Model& a = model("l_block");
    const Model& b = model("slot");
    for (const Pose& c : poses_for(4)) (void)cstate::relation(a.surface, b.surface, c);
  }
  const auto c = surface_case_counts();
  std::printf("[ counts   ] surface cases: proper crossings %llu, face-face %llu, face-edge %llu, edge-edge %llu, "
              "face-vertex (i) %llu (ii) %llu (iii) %llu (iv) %llu, containment %llu\n",
              static_cast<unsigned long long>(c.proper_crossings), static_cast<unsigned long long>(c.face_face),
              static_cast<unsigned long long>(c.face_edge), static_cast<unsigned long long>(c.edge_edge),
              static_cast<unsigned long long>(c.face_vertex_ray_below),
              static_cast<unsigned long long>(c.face_vertex_flat_triangle),
              static_cast<unsigned long long>(c.face_vertex_flat_ray),
              static_cast<unsigned long long>(c.face_vertex_projection),
              static_cast<unsigned long long>(c.containment_tests));
  EXPECT_GT(c.proper_crossings, 0u);
  EXPECT_GT(c.face_face, 0u);
  EXPECT_GT(c.face_edge, 0u);
  EXPECT_GT(c.edge_edge, 0u);
  EXPECT_GT(c.face_vertex_ray_below, 0u);
  EXPECT_GT(c.face_vertex_flat_triangle, 0u);
  EXPECT_GT(c.face_vertex_flat_ray, 0u);
  EXPECT_GT(c.face_vertex_projection, 0u);
  EXPECT_GT(c.containment_tests, 0u);
}

}  // namespace
