// Tests of contact/neighbours.hpp against the paper's topological definitions (Xiao & Ji
// §2.2): LCN PCs (one contacting element replaced by one of its boundary elements), LCN CFs,
// MCN PCs and CFs.
//
// Element ids of test::box(...) (an extrude of the square (x0,y0),(x1,y0),(x1,y1),(x0,y1)),
// from the id rules of polyhedron.hpp:
//   v0..v3 the bottom corners (x0,y0),(x1,y0),(x1,y1),(x0,y1) at z0, v4..v7 the same at z1;
//   f0 bottom (normal −z), f1 top (+z), f2 y = y0, f3 x = x1, f4 y = y1, f5 x = x0;
//   edges sorted by (lower, higher) vertex id: e0 (0,1), e1 (0,3), e2 (0,4), e3 (1,2),
//   e4 (1,5), e5 (2,3), e6 (2,6), e7 (3,7), e8 (4,5), e9 (4,7), e10 (5,6), e11 (6,7).
// So f0 has edges {e0,e1,e3,e5} and vertices {v0..v3}; f1 has edges {e8,e9,e10,e11} and
// vertices {v4..v7}. Every element of a box is convex.
#include "cstate/contact/neighbours.hpp"
#include "cstate/contact/detect.hpp"
#include "cstate/kernel/error.hpp"
#include "constraint_scenes.hpp"
#include "scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

namespace cstate {
namespace {

using test::box;
using test::ct::edge_between;
using test::ct::face_with;
using test::make;
using test::ct::vertex_at;

using Pcs = std::vector<Principal_contact>;

Principal_contact pc(Pc_type t, int a, int b) { return {t, a, b}; }
Pcs sorted(Pcs v) {
  std::sort(v.begin(), v.end());
  return v;
}
Contact_formation cf_of(Pcs v) { return Contact_formation(std::move(v)); }

struct Boxes : ::testing::Test {
  Polyhedron a = make(box(0, 0, 0, 1, 1, 1), "A");
  Polyhedron b = make(box(-2, -2, -1, 3, 3, 0), "B");
};

TEST_F(Boxes, IdConventionsUsedBelow) {
  ASSERT_EQ(a.faces().size(), 6u);
  ASSERT_EQ(a.edges().size(), 12u);
  EXPECT_EQ(a.face(0).normal, Vec3(0, 0, -1));
  EXPECT_EQ(b.face(1).normal, Vec3(0, 0, 1));
  EXPECT_EQ(a.face(0).edges, (std::vector<int>{0, 1, 3, 5}));
  EXPECT_EQ(a.face(0).vertices, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(b.face(1).edges, (std::vector<int>{8, 9, 10, 11}));
  EXPECT_EQ(b.face(1).vertices, (std::vector<int>{4, 5, 6, 7}));
  EXPECT_EQ(a.edge(0).vertices, (std::array<int, 2>{0, 1}));
  EXPECT_EQ(a.edge(1).vertices, (std::array<int, 2>{0, 3}));
}

// f-f(f0, f1): A's face → its 4 edges (e-f) or its 4 vertices (v-f); B's face → its 4 edges
// (f-e) or 4 vertices (f-v): 16.
TEST_F(Boxes, LcnPcsOfFaceFace) {
  Pcs expected;
  for (int e : {0, 1, 3, 5}) expected.push_back(pc(Pc_type::e_f, e, 1));
  for (int v : {0, 1, 2, 3}) expected.push_back(pc(Pc_type::v_f, v, 1));
  for (int e : {8, 9, 10, 11}) expected.push_back(pc(Pc_type::f_e, 0, e));
  for (int v : {4, 5, 6, 7}) expected.push_back(pc(Pc_type::f_v, 0, v));
  const Pcs got = lcn_pcs(a, b, pc(Pc_type::f_f, 0, 1));
  EXPECT_EQ(got.size(), 16u);
  EXPECT_EQ(got, sorted(expected));
}

// e-f(e0, f1): e0's two vertices → v-f ×2; f1's 4 edges → e-e-cross ×4 and, all edges
// convex, e-e-touch ×4; f1's 4 vertices (convex, e0 convex) → e-v ×4: 14.
TEST_F(Boxes, LcnPcsOfEdgeFace) {
  Pcs expected{pc(Pc_type::v_f, 0, 1), pc(Pc_type::v_f, 1, 1)};
  for (int e : {8, 9, 10, 11}) {
    expected.push_back(pc(Pc_type::e_e_cross, 0, e));
    expected.push_back(pc(Pc_type::e_e_touch, 0, e));
  }
  for (int v : {4, 5, 6, 7}) expected.push_back(pc(Pc_type::e_v, 0, v));
  const Pcs got = lcn_pcs(a, b, pc(Pc_type::e_f, 0, 1));
  EXPECT_EQ(got.size(), 14u);
  EXPECT_EQ(got, sorted(expected));
}

// Down the chain: v-f(v0,f1) → v-e ×4 + v-v ×4 = 8; e-e-cross(e0,e8) → v-e(v0|v1, e8) and
// e-v(e0, v4|v5) = 4 (e-e-touch the same 4); v-e(v0,e8) → v-v(v0, v4|v5) = 2; v-v: none.
TEST_F(Boxes, LcnPcsDownTheChain) {
  EXPECT_EQ(lcn_pcs(a, b, pc(Pc_type::v_f, 0, 1)).size(), 8u);
  const Pcs ee{pc(Pc_type::e_v, 0, 4), pc(Pc_type::e_v, 0, 5), pc(Pc_type::v_e, 0, 8), pc(Pc_type::v_e, 1, 8)};
  EXPECT_EQ(lcn_pcs(a, b, pc(Pc_type::e_e_cross, 0, 8)), sorted(ee));
  EXPECT_EQ(lcn_pcs(a, b, pc(Pc_type::e_e_touch, 0, 8)), sorted(ee));
  EXPECT_EQ(lcn_pcs(a, b, pc(Pc_type::v_e, 0, 8)), (Pcs{pc(Pc_type::v_v, 0, 4), pc(Pc_type::v_v, 0, 5)}));
  EXPECT_TRUE(lcn_pcs(a, b, pc(Pc_type::v_v, 0, 4)).empty());
}

// MCN PCs, hand-counted: v-f(v0,f1): v0 bounds 3 edges (e-f) and 3 faces (f-f), f1 bounds
// nothing → 6. e-f(e0,f1): e0 bounds f0 and f2 → f-f ×2. v-v(v0,v4): A side 3 e-v + 3 f-v,
// B side 3 v-e + 3 v-f → 12. f-f: none.
TEST_F(Boxes, McnPcsHandCounts) {
  const Pcs vf{pc(Pc_type::f_f, 0, 1), pc(Pc_type::f_f, 2, 1), pc(Pc_type::f_f, 5, 1),
               pc(Pc_type::e_f, 0, 1), pc(Pc_type::e_f, 1, 1), pc(Pc_type::e_f, 2, 1)};
  EXPECT_EQ(mcn_pcs(a, b, pc(Pc_type::v_f, 0, 1)), sorted(vf));
  EXPECT_EQ(mcn_pcs(a, b, pc(Pc_type::e_f, 0, 1)), (Pcs{pc(Pc_type::f_f, 0, 1), pc(Pc_type::f_f, 2, 1)}));
  EXPECT_EQ(mcn_pcs(a, b, pc(Pc_type::v_v, 0, 4)).size(), 12u);
  EXPECT_TRUE(mcn_pcs(a, b, pc(Pc_type::f_f, 0, 1)).empty());
}

// B = the L prism (constraint_scenes.hpp); its floor y = 0 is bounded by the concave edge x = y = 0 along
// z (between floor and wall) and three convex edges; the floor's two vertices on the concave
// edge are saddles (one concave and two convex incident edges), the other two convex.
// The vocabulary (contact/README.md): e-e-touch needs two convex edges, e-v a convex edge
// and a convex or saddle vertex, v-v two convex vertices; non-degenerate types any elements.
// e-f(e0 of the box, floor): A's side: v-f ×2 (e0's vertices); B's side, the floor's 4 edges
// and 4 vertices: e-e-cross ×4, e-e-touch ×3 (not with the concave edge), e-v ×4 (the two
// convex vertices and the two saddles) = 13. v-f(v0, floor): v-e ×3 (the convex edges) +
// v-v ×2 (the convex vertices; not the saddles) = 5.
TEST(Neighbours, DegenerateLcnPcsNeedConvexElements) {
  const Polyhedron a = make(box(0, 0, 0, 1, 1, 1), "A"), b = make(test::ct::l_prism(), "L");
  const int floor = face_with(b, Vec3(0, 1, 0), 0);
  const int concave = edge_between(b, Vec3(0, 0, -1), Vec3(0, 0, 2));
  ASSERT_FALSE(b.edge(concave).convex);
  ASSERT_EQ(b.face(floor).edges.size(), 4u);
  const Pcs ef = lcn_pcs(a, b, pc(Pc_type::e_f, 0, floor));
  EXPECT_EQ(ef.size(), 13u);
  auto count = [&](Pc_type t) { return std::count_if(ef.begin(), ef.end(), [&](auto& p) { return p.type == t; }); };
  EXPECT_EQ(count(Pc_type::v_f), 2);
  EXPECT_EQ(count(Pc_type::e_e_cross), 4);
  EXPECT_EQ(count(Pc_type::e_e_touch), 3);
  EXPECT_EQ(count(Pc_type::e_v), 4);
  EXPECT_EQ(std::find(ef.begin(), ef.end(), pc(Pc_type::e_e_touch, 0, concave)), ef.end());
  EXPECT_NE(std::find(ef.begin(), ef.end(), pc(Pc_type::e_e_cross, 0, concave)), ef.end());
  // ... which the stricter local test removes: a convex edge crossing a groove's apex line
  // inside a plane through it penetrates one of the groove's faces.
  EXPECT_FALSE(convexity_allows(a, b, pc(Pc_type::e_e_cross, 0, concave)));
  EXPECT_EQ(lcn_pcs(a, b, pc(Pc_type::v_f, 0, floor)).size(), 5u);
  // The saddle vertex at (0,0,−1) is a partner of e-v (a convex edge through a saddle, the
  // concave rule's kept case) but not of v-v.
  const int saddle = vertex_at(b, Vec3(0, 0, -1));
  EXPECT_EQ(b.vertex(saddle).kind, Vertex_kind::saddle);
  EXPECT_NE(std::find(ef.begin(), ef.end(), pc(Pc_type::e_v, 0, saddle)), ef.end());
  EXPECT_TRUE(is_admissible(a, b, pc(Pc_type::e_v, 0, saddle)));
  EXPECT_FALSE(is_admissible(a, b, pc(Pc_type::v_v, 0, saddle)));
  // v-e(v0, concave edge) is no PC (the concave rule turns it into two v-f): it has neither
  // LCN nor MCN PCs, and the reason names the concave edge.
  EXPECT_FALSE(is_admissible(a, b, pc(Pc_type::v_e, 0, concave)));
  EXPECT_TRUE(lcn_pcs(a, b, pc(Pc_type::v_e, 0, concave)).empty());
  EXPECT_TRUE(mcn_pcs(a, b, pc(Pc_type::v_e, 0, concave)).empty());
  EXPECT_EQ(*inadmissibility_reason(a, b, pc(Pc_type::v_e, 0, concave)),
            "v-e(v0,e" + std::to_string(concave) + ") cannot be a principal contact: v0 is a convex vertex and e" +
                std::to_string(concave) +
                " a concave edge, but v-e needs a convex or saddle vertex and a convex edge (contact/README.md, PC "
                "vocabulary)");
}

// The vocabulary and the stricter convexity test, row by row, on the L prism (B) and a box
// (A): the L prism's concave edge (x = y = 0 along z), a saddle at its end, and the box's
// convex elements; A's side from the L prism as A against the box. Each row follows from the
// tangent cones (contact/README.md).
TEST(Neighbours, VocabularyRows) {
  const Polyhedron box_p = make(box(0, 0, 0, 1, 1, 1), "A"), l = make(test::ct::l_prism(), "L");
  const int floor = face_with(l, Vec3(0, 1, 0), 0);
  const int concave = edge_between(l, Vec3(0, 0, -1), Vec3(0, 0, 2));
  const int saddle = vertex_at(l, Vec3(0, 0, -1));
  // The box's v0 is convex and e0 a convex edge; f0 a face.
  struct Row {
    Pc_type type;
    int a, b;
    bool admissible, allowed;
  } rows[] = {
      {Pc_type::f_f, 0, floor, true, true},          {Pc_type::f_e, 0, concave, true, false},
      {Pc_type::f_v, 0, saddle, true, true},         {Pc_type::e_e_cross, 0, concave, true, false},
      {Pc_type::e_e_touch, 0, concave, false, false}, {Pc_type::e_v, 0, saddle, true, true},
      {Pc_type::v_e, 0, concave, false, false},      {Pc_type::v_v, 0, saddle, false, false},
  };
  for (const auto& r : rows) {
    EXPECT_EQ(is_admissible(box_p, l, pc(r.type, r.a, r.b)), r.admissible) << to_string(pc(r.type, r.a, r.b));
    EXPECT_EQ(convexity_allows(box_p, l, pc(r.type, r.a, r.b)), r.allowed) << to_string(pc(r.type, r.a, r.b));
  }
  // Mirrored: the L prism moves. Its concave edge cannot lie in the box's face (e-f), its
  // saddle may touch it (v-f) and may sit in a convex edge (v-e).
  EXPECT_TRUE(is_admissible(l, box_p, pc(Pc_type::e_f, concave, 0)));
  EXPECT_FALSE(convexity_allows(l, box_p, pc(Pc_type::e_f, concave, 0)));
  EXPECT_TRUE(convexity_allows(l, box_p, pc(Pc_type::v_f, saddle, 0)));
  EXPECT_TRUE(convexity_allows(l, box_p, pc(Pc_type::v_e, saddle, 0)));
  EXPECT_FALSE(is_admissible(l, box_p, pc(Pc_type::e_v, concave, 0)));
  // A concave vertex (corner_notch's v7 = origin, three concave edges) touches nothing but by
  // the concave rule's faces: neither v-f nor f-v nor any degenerate PC.
  const Polyhedron notch = make(test::corner_notch(), "notch");
  ASSERT_EQ(notch.vertex(7).kind, Vertex_kind::concave);
  EXPECT_FALSE(convexity_allows(notch, box_p, pc(Pc_type::v_f, 7, 0)));
  EXPECT_FALSE(convexity_allows(box_p, notch, pc(Pc_type::f_v, 0, 7)));
  EXPECT_FALSE(is_admissible(box_p, notch, pc(Pc_type::e_v, 0, 7)));
  EXPECT_FALSE(is_admissible(box_p, notch, pc(Pc_type::v_v, 0, 7)));
  EXPECT_TRUE(is_admissible(box_p, notch, pc(Pc_type::v_f, 0, 6)));
}

// MCN from free space: the first contacts are the single admissible PCs of the candidate
// pairs. Box A on box B: (f0, f1) gives f-f; (e0, e8) gives e-e-cross and e-e-touch (both
// edges convex); (v0, f1) gives v-f. --max-added is irrelevant from none (one PC at a time).
TEST_F(Boxes, McnCfsFromNoneAreFirstContacts) {
  const std::vector<Element_pair> cand{{{Element_kind::face, 0}, {Element_kind::face, 1}},
                                       {{Element_kind::edge, 0}, {Element_kind::edge, 8}},
                                       {{Element_kind::vertex, 0}, {Element_kind::face, 1}}};
  const std::vector<Contact_formation> expected = [] {
    std::vector<Contact_formation> v{cf_of({pc(Pc_type::f_f, 0, 1)}), cf_of({pc(Pc_type::e_e_cross, 0, 8)}),
                                     cf_of({pc(Pc_type::e_e_touch, 0, 8)}), cf_of({pc(Pc_type::v_f, 0, 1)})};
    std::sort(v.begin(), v.end());
    return v;
  }();
  EXPECT_EQ(mcn_cfs(a, b, Contact_formation(), cand), expected);
  EXPECT_EQ(mcn_cfs(a, b, Contact_formation(), cand, {.max_added = 3}), expected);
  // On the L prism the concave edge forms no e-e-touch: only e-e-cross from (e0, concave).
  const Polyhedron l = make(test::ct::l_prism(), "L");
  const int concave = edge_between(l, Vec3(0, 0, -1), Vec3(0, 0, 2));
  EXPECT_EQ(mcn_cfs(a, l, Contact_formation(), {{{Element_kind::edge, 0}, {Element_kind::edge, concave}}}),
            (std::vector<Contact_formation>{cf_of({pc(Pc_type::e_e_cross, 0, concave)})}));
}

// An inadmissible CF is refused by the enumerations (Precondition_error with the reason).
TEST(Neighbours, EnumerationsRefuseInadmissibleCfs) {
  const Polyhedron a = make(box(0, 0, 0, 1, 1, 1), "A"), l = make(test::ct::l_prism(), "L");
  const int concave = edge_between(l, Vec3(0, 0, -1), Vec3(0, 0, 2));
  const Contact_formation bad = cf_of({pc(Pc_type::v_e, 0, concave)});
  try {
    lcn_cfs(a, l, bad);
    ADD_FAILURE();
  } catch (const Precondition_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("lcn_cfs: v-e(v0,e", 0), 0u) << e.what();
  }
  EXPECT_THROW(mcn_cfs(a, l, bad, {}), Precondition_error);
  EXPECT_THROW(check_admissible(a, l, bad), Input_error);
  EXPECT_FALSE(is_lcn_cf(a, l, bad, cf_of({pc(Pc_type::v_e, 0, concave), pc(Pc_type::f_f, 0, 2)})));
}

// One vocabulary: every PC that detect returns is admissible, is reached from its neighbours
// (an f-f is an MCN PC of each of its LCN PCs; any other PC is an LCN PC of each of its MCN
// PCs, and it has some), and lcn_pcs / mcn_pcs are inverse on it. Over the hand-made scenes
// of the detect tests (convex and non-convex pairs) at random contact poses: A's vertex or an
// edge point put exactly on a vertex, an edge point or a face point of B, at an axis-aligned
// or random rotation.
TEST(Neighbours, DetectedPcsAreTheVocabulary) {
  using test::Mesh;
  const std::vector<std::pair<Mesh, Mesh>> pairs = {
      {box(0, 0, 0, 1, 1, 1), test::ct::l_prism()},
      {box(0, 0, 0, 1, 1, 1), test::corner_notch()},
      {test::spike(), test::v_groove(2)},
      {test::diamond_prism(0, 2), test::v_groove(1)},
      {box(0, 0, 0, 1, 1, 1), test::u_slot()},
      {test::l_block(), test::l_block()},
      {test::tetrahedron(Vec3(0, 0, 2), Vec3(2, 2, 0), Vec3(2, 2, 2), Vec3(2, 3, 3)), test::l_block()},
      {test::ct::l_prism(), box(0, 0, 0, 1, 1, 1)},
  };
  static const int rotations[][4] = {{1, 0, 0, 0}, {1, 0, 0, 1}, {0, 0, 0, 1}, {1, 1, 0, 0}, {0, 1, 0, 0},
                                     {1, 0, 1, 0}, {1, 1, 1, 1}, {0, 1, 1, 0}, {1, -1, -1, 1}, {2, 1, 0, 0}};
  std::mt19937_64 g(20261215);
  std::map<Pc_type, int> seen;
  int contacts = 0;
  auto check = [&](const Polyhedron& a, const Polyhedron& b, const Principal_contact& p) {
    ASSERT_TRUE(is_admissible(a, b, p)) << *inadmissibility_reason(a, b, p);
    ASSERT_TRUE(convexity_allows(a, b, p)) << *convexity_conflict(a, b, p);
    const auto l = lcn_pcs(a, b, p), m = mcn_pcs(a, b, p);
    for (const auto& q : l) {
      const auto back = mcn_pcs(a, b, q);
      ASSERT_TRUE(std::binary_search(back.begin(), back.end(), p)) << to_string(p) << " / " << to_string(q);
    }
    for (const auto& q : m) {
      const auto back = lcn_pcs(a, b, q);
      ASSERT_TRUE(std::binary_search(back.begin(), back.end(), p)) << to_string(p) << " / " << to_string(q);
    }
    if (p.type == Pc_type::f_f)
      ASSERT_FALSE(l.empty()) << to_string(p);
    else
      ASSERT_FALSE(m.empty()) << to_string(p);
    ++seen[p.type];
  };
  for (const auto& [ma, mb] : pairs) {
    const Contact_body a(make(ma, "A")), b(make(mb, "B"));
    const Polyhedron &pa = a.polyhedron(), &pb = b.polyhedron();
    auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(g); };
    auto point_on = [&](const Polyhedron& p, const Pose& m) -> Vec3 {
      switch (g() % 3) {
        case 0: return m.apply(p.vertices()[pick(p.vertices().size())].point);
        case 1: {
          const int e = static_cast<int>(pick(p.edges().size()));
          const Rational s = Rational(static_cast<long>(1 + g() % 3)) / 4;
          return m.apply(p.edge_source(e) + s * p.edge_direction(e));
        }
        default: {  // a point of an input triangle: (2 x0 + x1 + x2) / 4 or the centroid
          const auto& t = p.triangles()[pick(p.triangles().size())];
          const auto& x = p.input_points();
          const Vec3 c = g() % 2 ? (Rational(2) * x[t[0]] + x[t[1]] + x[t[2]]) / Rational(4)
                                 : (x[t[0]] + x[t[1]] + x[t[2]]) / Rational(3);
          return m.apply(c);
        }
      }
    };
    for (int k = 0; k < 400; ++k) {
      const int* r = rotations[g() % std::size(rotations)];
      const Pose rot(Quaternion(r[0], r[1], r[2], r[3]), Vec3());
      const Vec3 from = g() % 2 ? rot.apply(pa.vertices()[pick(pa.vertices().size())].point) : point_on(pa, rot);
      const Vec3 to = point_on(pb, Pose());
      const Pose pose(rot.rotation(), to - from);
      const Detect_result d = detect(a, b, pose);
      if (d.status != Detect_status::contact) continue;
      ++contacts;
      for (const auto& p : d.cf.pcs()) check(pa, pb, p);
    }
  }
  // The fixed scene of the concave rule's kept row: an edge through a saddle vertex, e-v.
  {
    const Contact_body a(make(test::tetrahedron(Vec3(0, 0, 2), Vec3(2, 2, 0), Vec3(2, 2, 2), Vec3(2, 3, 3)), "A"));
    const Contact_body b(make(test::l_block(), "B"));
    const Detect_result d = detect(a, b, Pose());
    ASSERT_EQ(to_string(d.cf), "e-v(e0,v9)");
    EXPECT_EQ(b.polyhedron().vertex(9).kind, Vertex_kind::saddle);
    check(a.polyhedron(), b.polyhedron(), d.cf.pcs()[0]);
  }
  EXPECT_GT(contacts, 300);
  std::string summary;
  for (const auto& [t, n] : seen) summary += std::string(to_string(t)) + " " + std::to_string(n) + ", ";
  // Random contact poses reach every non-degenerate type and some degenerate ones.
  for (Pc_type t : {Pc_type::f_f, Pc_type::f_e, Pc_type::e_f, Pc_type::f_v, Pc_type::v_f, Pc_type::e_e_cross,
                    Pc_type::e_v})
    EXPECT_GT(seen[t], 0) << to_string(t) << " never seen: " << summary;
}

/// Every type-consistent PC between a and b (all element pairs; edge–edge both types).
Pcs all_pcs(const Polyhedron& a, const Polyhedron& b) {
  auto count = [](const Polyhedron& p, Element_kind k) {
    return static_cast<int>(k == Element_kind::vertex ? p.vertices().size()
                                                      : k == Element_kind::edge ? p.edges().size() : p.faces().size());
  };
  Pcs out;
  for (Pc_type t : all_pc_types)
    for (int i = 0; i < count(a, a_kind(t)); ++i)
      for (int j = 0; j < count(b, b_kind(t)); ++j) out.push_back(pc(t, i, j));
  return out;
}

// q ∈ mcn_pcs(p) ⇔ p ∈ lcn_pcs(q), over every PC between a box and the L prism (both orders);
// and lcn_pcs commutes with mirroring.
TEST(Neighbours, McnIsTheConverseOfLcnAndMirroringCommutes) {
  const Polyhedron box_p = make(box(0, 0, 0, 1, 1, 1), "A"), l = make(test::ct::l_prism(), "L");
  for (const auto& [a, b] : {std::pair<const Polyhedron*, const Polyhedron*>{&box_p, &l}, {&l, &box_p}}) {
    std::set<std::pair<Principal_contact, Principal_contact>> lcn_rel, mcn_rel;  // (more, less) constrained
    for (const auto& p : all_pcs(*a, *b)) {
      for (const auto& q : lcn_pcs(*a, *b, p)) lcn_rel.insert({p, q});
      for (const auto& q : mcn_pcs(*a, *b, p)) mcn_rel.insert({q, p});
      Pcs mirrored_lcn;
      for (const auto& q : lcn_pcs(*a, *b, p)) mirrored_lcn.push_back({mirrored(q.type), q.b, q.a});
      EXPECT_EQ(lcn_pcs(*b, *a, {mirrored(p.type), p.b, p.a}), sorted(mirrored_lcn)) << to_string(p);
    }
    EXPECT_EQ(lcn_rel, mcn_rel);
    EXPECT_GT(lcn_rel.size(), 1000u);
  }
}

// The three f-f of the box in the corner block (constraint_scenes.hpp): A's faces x = 0, y = 0, z = 0
// against B's inner faces x = 0, y = 0, z = 0. Every face has 4 edges and 4 vertices, so each
// PC has 16 LCN PCs (LcnPcsOfFaceFace) and 18 choices: keep, drop, or one of the 16.
// The 48 LCN PCs are pairwise different and differ from the f-f: an e-f or v-f carries its
// PC's B face and an f-e or f-v its PC's A face, and these are distinct across the three PCs.
// So different choices give different sets (each PC contributes at most one, from its own
// pool) and no set has a PC of CF_i relaxed twice: every choice but the unchanged one and the
// all-drop one is an LCN CF, 18³ − 2 = 5830: by size, 3 PCs: 17³ − 1 = 4912; 2 PCs:
// 3·17² = 867; 1 PC: 3·17 = 51.
TEST(Neighbours, LcnCfsOfThreeFaceFacesInACorner) {
  const Polyhedron a = make(box(0, 0, 0, 1, 1, 1), "A"), b = make(test::ct::corner_block(), "corner");
  Pcs pcs;
  for (int k = 0; k < 3; ++k) {
    Vec3 n;
    n[k] = 1;
    const int fa = face_with(a, -n, 0), fb = face_with(b, n, 0);
    ASSERT_EQ(b.face(fb).edges.size(), 4u);
    ASSERT_EQ(b.face(fb).vertices.size(), 4u);
    pcs.push_back(pc(Pc_type::f_f, fa, fb));
  }
  const Contact_formation cf = cf_of(pcs);
  const auto lcns = lcn_cfs(a, b, cf);
  EXPECT_EQ(lcns.size(), 5830u);
  std::size_t by_size[4] = {0, 0, 0, 0};
  // Each PC of an LCN CF comes from the pool of one f-f (itself or one of its 16 LCN PCs;
  // the three pools are disjoint, see above), and no pool gives two PCs.
  std::vector<Pcs> pools;
  for (const auto& p : cf.pcs()) {
    Pcs pool = lcn_pcs(a, b, p);
    pool.push_back(p);
    pools.push_back(sorted(pool));
  }
  for (const auto& c : lcns) {
    ++by_size[c.size()];
    int used[3] = {0, 0, 0};
    for (const auto& p : c.pcs()) {
      int in = 0;
      for (int k = 0; k < 3; ++k)
        if (std::binary_search(pools[k].begin(), pools[k].end(), p)) ++used[k], ++in;
      ASSERT_EQ(in, 1) << to_string(p) << " in " << to_string(c);
    }
    ASSERT_TRUE(used[0] <= 1 && used[1] <= 1 && used[2] <= 1) << to_string(c);
  }
  // The convexity filter: each inner face of the corner block has 2 concave edges (along the
  // other inner faces) and the concave corner vertex (three concave edges) among its 4 edges
  // and 4 vertices; f-e with a concave edge and f-v with a concave vertex cannot hold. So 13
  // of the 16 LCN PCs stay, 15 choices per PC: 15³ − 2 = 3373 hypotheses pass.
  const auto passes = std::count_if(lcns.begin(), lcns.end(), [&](const Contact_formation& c) {
    return std::all_of(c.pcs().begin(), c.pcs().end(), [&](const Principal_contact& p) { return convexity_allows(a, b, p); });
  });
  EXPECT_EQ(passes, 3373);
  EXPECT_EQ(by_size[3], 4912u);
  EXPECT_EQ(by_size[2], 867u);
  EXPECT_EQ(by_size[1], 51u);
  EXPECT_TRUE(std::is_sorted(lcns.begin(), lcns.end()));
  EXPECT_EQ(std::adjacent_find(lcns.begin(), lcns.end()), lcns.end());
  // The count is the product 18³ = 5832: a smaller limit is refused.
  EXPECT_THROW(lcn_cfs(a, b, cf, {.limit = 5831}), Precondition_error);
  EXPECT_EQ(lcn_cfs(a, b, cf, {.limit = 5832}).size(), 5830u);
  // Mirrored symmetry: the LCN CFs of the mirrored CF are the mirrored LCN CFs.
  std::vector<Contact_formation> mirrored_lcns;
  for (const auto& c : lcns) mirrored_lcns.push_back(mirrored(c));
  std::sort(mirrored_lcns.begin(), mirrored_lcns.end());
  EXPECT_EQ(lcn_cfs(b, a, mirrored(cf)), mirrored_lcns);
}

// Two e-f of edges sharing a vertex (topologically; on a box both edges on one plane would
// mean f-f, but the relation is pure topology): CF_i = {e-f(e0,f1), e-f(e1,f1)}, e0 = (v0,v1),
// e1 = (v0,v3). Each PC has 14 LCN PCs (LcnPcsOfEdgeFace), 16 choices: 16² − 2 = 254 choice
// pairs. The only LCN PC the two share is v-f(v0,f1); the pairs (v-f(v0), v-f(v0)),
// (v-f(v0), drop), (drop, v-f(v0)) all give {v-f(v0,f1)}, and no other two pairs give the same
// set: 254 − 2 = 252. {v-f(v0,f1)} is an LCN CF (assigned to one parent, the other dropped).
TEST_F(Boxes, LcnCfsDeduplicateSharedRelaxations) {
  const Contact_formation cf = cf_of({pc(Pc_type::e_f, 0, 1), pc(Pc_type::e_f, 1, 1)});
  const auto lcns = lcn_cfs(a, b, cf);
  EXPECT_EQ(lcns.size(), 252u);
  const Contact_formation v0 = cf_of({pc(Pc_type::v_f, 0, 1)});
  EXPECT_TRUE(std::binary_search(lcns.begin(), lcns.end(), v0));
  EXPECT_TRUE(is_lcn_cf(a, b, v0, cf));
  // v-f(v1) only relaxes e0, v-f(v0) either: assign v0 → e1 — an LCN CF.
  EXPECT_TRUE(is_lcn_cf(a, b, cf_of({pc(Pc_type::v_f, 1, 1), pc(Pc_type::v_f, 0, 1)}), cf));
  // v-f(v1) and e-e-cross(e0,e8) both relax only e0: not an LCN CF.
  const Contact_formation twice = cf_of({pc(Pc_type::v_f, 1, 1), pc(Pc_type::e_e_cross, 0, 8)});
  EXPECT_FALSE(is_lcn_cf(a, b, twice, cf));
  EXPECT_FALSE(std::binary_search(lcns.begin(), lcns.end(), twice));
  for (const auto& c : lcns) ASSERT_TRUE(is_lcn_cf(a, b, c, cf));
  // Lcn_test, cf's relaxations computed once, answers the same: every LCN CF, and the cases
  // above that are not (relaxing e0 twice, cf itself, free space, a PC of neither, and cf
  // as a candidate of one of its own LCN CFs); a bad element id is refused the same way.
  const Lcn_test is_lcn(a, b, cf);
  for (const auto& c : lcns) ASSERT_TRUE(is_lcn(c));
  EXPECT_TRUE(is_lcn(v0));
  EXPECT_FALSE(is_lcn(twice));
  EXPECT_FALSE(is_lcn(cf));
  EXPECT_FALSE(is_lcn(Contact_formation()));
  EXPECT_FALSE(is_lcn(cf_of({pc(Pc_type::v_f, 4, 1)})));
  EXPECT_FALSE(Lcn_test(a, b, v0)(cf));
  EXPECT_THROW(is_lcn(cf_of({pc(Pc_type::v_f, 99, 1)})), Input_error);
}

TEST_F(Boxes, IsLcnCfNegativeCases) {
  const Principal_contact ff = pc(Pc_type::f_f, 0, 1);
  const Contact_formation cf = cf_of({ff});
  // Positive controls.
  EXPECT_TRUE(is_lcn_cf(a, b, cf_of({pc(Pc_type::e_f, 0, 1)}), cf));
  EXPECT_TRUE(is_lcn_cf(a, b, cf_of({pc(Pc_type::f_v, 0, 4)}), cf));
  // More PCs than CF_i (both are LCN PCs of ff).
  EXPECT_FALSE(is_lcn_cf(a, b, cf_of({pc(Pc_type::e_f, 0, 1), pc(Pc_type::v_f, 2, 1)}), cf));
  // Equal, empty.
  EXPECT_FALSE(is_lcn_cf(a, b, cf, cf));
  EXPECT_FALSE(is_lcn_cf(a, b, Contact_formation(), cf));
  // Unrelated: v4 is a top vertex of A, not a boundary element of f0.
  EXPECT_FALSE(is_lcn_cf(a, b, cf_of({pc(Pc_type::v_f, 4, 1)}), cf));
  // Two steps down (both elements changed) is not an LCN PC.
  EXPECT_FALSE(is_lcn_cf(a, b, cf_of({pc(Pc_type::v_e, 0, 8)}), cf));
  // More constrained is not less constrained.
  EXPECT_FALSE(is_lcn_cf(a, b, cf, cf_of({pc(Pc_type::e_f, 0, 1)})));
  // Two PCs both LCNs of the same PC of CF_i, with the other PC of CF_i unrelated to both.
  const Contact_formation cf2 = cf_of({ff, pc(Pc_type::f_f, 1, 0)});
  EXPECT_FALSE(is_lcn_cf(a, b, cf_of({pc(Pc_type::e_f, 0, 1), pc(Pc_type::v_f, 0, 1)}), cf2));
  EXPECT_TRUE(is_lcn_cf(a, b, cf_of({pc(Pc_type::e_f, 0, 1), pc(Pc_type::f_v, 1, 0)}), cf2));
  // A kept PC uses itself up: {ff, e-f(e0,f1)} from {ff, X}: e-f(e0,f1) relaxes only ff.
  const Contact_formation cf3 = cf_of({ff, pc(Pc_type::v_v, 7, 7)});
  EXPECT_FALSE(is_lcn_cf(a, b, cf_of({ff, pc(Pc_type::e_f, 0, 1)}), cf3));
  // The literal definition also lets a PC of CF_j that belongs to CF_i serve as the LCN PC of
  // another PC of CF_i: CF_i = {ff, e-f(e0,f1)}, CF_j = {e-f(e0,f1), e-e-cross(e0,e8)}:
  // e-f(e0,f1) relaxes ff, e-e-cross(e0,e8) relaxes e-f(e0,f1) (and not ff: two elements
  // changed) — every PC has its own parent. lcn_cfs produces it (ff → e-f, e-f → e-e-cross).
  const Contact_formation cf4 = cf_of({ff, pc(Pc_type::e_f, 0, 1)});
  const Contact_formation chain = cf_of({pc(Pc_type::e_f, 0, 1), pc(Pc_type::e_e_cross, 0, 8)});
  EXPECT_TRUE(is_lcn_cf(a, b, chain, cf4));
  const auto l4 = lcn_cfs(a, b, cf4);
  EXPECT_TRUE(std::binary_search(l4.begin(), l4.end(), chain));
  // Unknown elements are input errors.
  EXPECT_THROW(is_lcn_cf(a, b, cf_of({pc(Pc_type::v_f, 99, 1)}), cf), Input_error);
  EXPECT_THROW(lcn_pcs(a, b, pc(Pc_type::f_f, 0, 99)), Input_error);
}

// lcn_cfs enumerates exactly the CFs that is_lcn_cf accepts: checked against a brute force
// over every CF of at most 2 PCs drawn from the PCs of CF_i and their LCN PCs.
TEST_F(Boxes, LcnCfsEqualsTheDefinitionByBruteForce) {
  for (const Contact_formation& cf : {cf_of({pc(Pc_type::f_f, 0, 1), pc(Pc_type::e_f, 0, 1)}),
                                      cf_of({pc(Pc_type::e_f, 0, 1), pc(Pc_type::e_f, 1, 1)}),
                                      cf_of({pc(Pc_type::e_e_cross, 0, 8), pc(Pc_type::v_f, 2, 1)})}) {
    Pcs pool(cf.pcs());
    for (const auto& p : cf.pcs())
      for (const auto& q : lcn_pcs(a, b, p)) pool.push_back(q);
    std::sort(pool.begin(), pool.end());
    pool.erase(std::unique(pool.begin(), pool.end()), pool.end());
    std::vector<Contact_formation> brute;
    for (std::size_t i = 0; i < pool.size(); ++i) {
      if (is_lcn_cf(a, b, cf_of({pool[i]}), cf)) brute.push_back(cf_of({pool[i]}));
      for (std::size_t j = i + 1; j < pool.size(); ++j)
        if (is_lcn_cf(a, b, cf_of({pool[i], pool[j]}), cf)) brute.push_back(cf_of({pool[i], pool[j]}));
    }
    std::sort(brute.begin(), brute.end());
    EXPECT_EQ(lcn_cfs(a, b, cf), brute) << to_string(cf);
  }
}

// MCN CFs of {v-f(v0,f1)} with candidates (e0,f1) and (f0,f1) (v0 bounds both), one addition
// allowed. Per PC: keep, → e-f(e0,f1), → f-f(f0,f1); additions: none, e-f(e0,f1), f-f(f0,f1).
// Distinct results ≠ CF_i: {v-f, e-f}, {v-f, f-f}, {e-f}, {f-f}, {e-f, f-f}; each has CF_i as
// an LCN CF (v-f(v0,f1) belongs to it or relaxes its e-f or f-f): 5.
TEST_F(Boxes, McnCfs) {
  const Principal_contact vf = pc(Pc_type::v_f, 0, 1), ef = pc(Pc_type::e_f, 0, 1), ff = pc(Pc_type::f_f, 0, 1);
  const Contact_formation cf = cf_of({vf});
  const std::vector<Element_pair> cand{{{Element_kind::edge, 0}, {Element_kind::face, 1}},
                                       {{Element_kind::face, 0}, {Element_kind::face, 1}}};
  std::vector<Contact_formation> expected{cf_of({vf, ef}), cf_of({vf, ff}), cf_of({ef}), cf_of({ff}), cf_of({ef, ff})};
  std::sort(expected.begin(), expected.end());
  const auto got = mcn_cfs(a, b, cf, cand);
  EXPECT_EQ(got, expected);
  // Cross-check with the other direction's enumeration: CF_i is among the LCN CFs of each.
  for (const auto& r : got) {
    const auto l = lcn_cfs(a, b, r);
    EXPECT_TRUE(std::binary_search(l.begin(), l.end(), cf)) << to_string(r);
  }
  // Without additions: {e-f}, {f-f}.
  EXPECT_EQ(mcn_cfs(a, b, cf, cand, {.max_added = 0}), (std::vector<Contact_formation>{cf_of({ff}), cf_of({ef})}));

  // {v-f(v0,f1), v-f(v1,f1)} with the candidate (e0,f1), e0 = (v0,v1), no additions: each PC
  // keep or → e-f(e0,f1): {v-f(v0), e-f}, {e-f, v-f(v1)}, {e-f}. The last has fewer PCs than
  // CF_i, so CF_i is not its LCN CF: 2 results.
  const Contact_formation two = cf_of({vf, pc(Pc_type::v_f, 1, 1)});
  const auto got2 = mcn_cfs(a, b, two, {cand[0]}, {.max_added = 0});
  EXPECT_EQ(got2, (std::vector<Contact_formation>{cf_of({ef, vf}), cf_of({ef, pc(Pc_type::v_f, 1, 1)})}));
  EXPECT_THROW(mcn_cfs(a, b, two, {cand[0]}, {.max_added = 0, .limit = 3}), Precondition_error);  // 2·2 choices > 3
  EXPECT_THROW(mcn_cfs(a, b, cf, {{{Element_kind::edge, 99}, {Element_kind::face, 1}}}), Input_error);
}

// Consistency on the corner: every MCN CF of an LCN CF hypothesis, with the corner's element
// pairs as candidates, has that LCN CF as an LCN CF; and the corner CF itself is found as an
// MCN CF of each of its one-step relaxations.
TEST(Neighbours, McnCfsConsistency) {
  const Polyhedron a = make(box(0, 0, 0, 1, 1, 1), "A"), b = make(test::ct::corner_block(), "corner");
  Pcs pcs;
  std::vector<Element_pair> cand;
  for (int k = 0; k < 3; ++k) {
    Vec3 n;
    n[k] = 1;
    const int fa = face_with(a, -n, 0), fb = face_with(b, n, 0);
    pcs.push_back(pc(Pc_type::f_f, fa, fb));
    cand.push_back({{Element_kind::face, fa}, {Element_kind::face, fb}});
  }
  const Contact_formation corner = cf_of(pcs);
  const auto lcns = lcn_cfs(a, b, corner);
  std::size_t checked = 0;
  std::map<Contact_formation, std::vector<Contact_formation>> lcn_of;  // lcn_cfs, computed once per CF
  std::size_t cross_checked = 0;
  for (std::size_t i = 0; i < lcns.size(); i += 97) {  // a spread-out sample
    const auto mcns = mcn_cfs(a, b, lcns[i], cand, {.max_added = 1});
    // Cross-check by the other enumeration: lcns[i] is an LCN CF of every result (for the
    // corner itself and the results of at most 2 PCs, whose enumerations are small).
    for (const auto& r : mcns) {
      if (r.size() > 2 && r != corner) continue;
      ++cross_checked;
      auto it = lcn_of.find(r);
      if (it == lcn_of.end()) it = lcn_of.emplace(r, lcn_cfs(a, b, r)).first;
      ASSERT_TRUE(std::binary_search(it->second.begin(), it->second.end(), lcns[i])) << to_string(r);
    }
    // With one addition allowed, the corner CF is found again from every LCN CF that lost at
    // most one PC: each remaining PC upgrades back to its f-f, the dropped f-f is added.
    if (lcns[i].size() + 1 >= corner.size()) {
      EXPECT_TRUE(std::binary_search(mcns.begin(), mcns.end(), corner)) << to_string(lcns[i]);
      ++checked;
    }
  }
  EXPECT_GT(checked, 10u);
  EXPECT_GT(cross_checked, 50u);
}

}  // namespace
}  // namespace cstate
