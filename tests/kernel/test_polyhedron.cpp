// Polyhedron elements, ids, merging and classification on hand-counted models.
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/internal/self_intersection.hpp"
#include "cstate/kernel/polyhedron.hpp"
#include "cstate/kernel/pose.hpp"
#include "test_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using cstate::Element_kind;
using cstate::Element_ref;
using cstate::Input_error;
using cstate::Polyhedron;
using cstate::Rational;
using cstate::Vec3;
using cstate::Vertex_kind;
namespace T = cstate::test;

TEST(Polyhedron, BoxCountsAndIds) {
  // Box [0,2]x[0,2]x[0,1] from extrude(): points 0-3 bottom (CCW), 4-7 top; faces: 0 bottom,
  // 1 top, 2..5 walls. 8 vertices, 12 edges, 6 faces, all edges convex, volume 2*2*1 = 4.
  Polyhedron p = T::make(T::box(0, 0, 0, 2, 2, 1));
  EXPECT_EQ(p.vertices().size(), 8u);
  EXPECT_EQ(p.edges().size(), 12u);
  EXPECT_EQ(p.faces().size(), 6u);
  EXPECT_EQ(p.convex_edge_count(), 12u);
  EXPECT_TRUE(p.is_convex());
  EXPECT_EQ(p.volume(), Rational(4));
  // Face ids follow the input order; normals outward, coprime integers; offsets n·x.
  EXPECT_EQ(p.face(0).normal, Vec3(0, 0, -1));
  EXPECT_EQ(p.face(0).offset, Rational(0));
  EXPECT_EQ(p.face(1).normal, Vec3(0, 0, 1));
  EXPECT_EQ(p.face(1).offset, Rational(1));
  EXPECT_EQ(p.face(2).normal, Vec3(0, -1, 0));  // wall through points 0 (0,0) and 1 (2,0)
  EXPECT_EQ(p.face(3).normal, Vec3(1, 0, 0));
  EXPECT_EQ(p.face(3).offset, Rational(2));
  // Edges sorted by (v0, v1): e0 = v0-v1, e1 = v0-v3, e2 = v0-v4, e3 = v1-v2, ...
  EXPECT_EQ(p.edge(0).vertices, (std::array<int, 2>{0, 1}));
  EXPECT_EQ(p.edge(1).vertices, (std::array<int, 2>{0, 3}));
  EXPECT_EQ(p.edge(2).vertices, (std::array<int, 2>{0, 4}));
  EXPECT_EQ(p.edge(11).vertices, (std::array<int, 2>{6, 7}));
  // e0 = v0 -> v1 is traversed forward by the front wall f2 {0,1,5,4} and backward by the
  // bottom f0 {3,2,1,0}: left f2, right f0. (n_left × n_right)·d = ((0,-1,0)×(0,0,-1))·(2,0,0)
  // = (1,0,0)·(2,0,0) = 2 > 0: convex.
  EXPECT_EQ(p.edge(0).face_left, 2);
  EXPECT_EQ(p.edge(0).face_right, 0);
  EXPECT_TRUE(p.edge(0).convex);
  // Boundary relations: the top face has vertices 4..7 and the 4 top edges.
  EXPECT_EQ(p.face(1).vertices, (std::vector<int>{4, 5, 6, 7}));
  EXPECT_EQ(p.face(1).loops.size(), 1u);
  EXPECT_EQ(p.face(1).loops[0], (std::vector<int>{4, 5, 6, 7}));  // CCW about +z, from the smallest id
  EXPECT_EQ(p.face(1).edges.size(), 4u);
  EXPECT_EQ(p.vertex(0).edges, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(p.vertex(0).faces, (std::vector<int>{0, 2, 5}));
  for (const auto& v : p.vertices()) EXPECT_EQ(v.kind, Vertex_kind::convex);
}

TEST(Polyhedron, CoplanarTrianglesMergeAndInteriorVerticesVanish) {
  // Unit cube with its top split into 4 triangles around a centre point (1/2,1/2,1) and
  // every other face split into 2 triangles: 12 + 2 = 14 triangles, 9 points. After merging:
  // the cube again (8 vertices, 12 edges, 6 faces); the centre point is interior to f1.
  std::vector<Vec3> pts = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1},
                           {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {Rational(1, 2), Rational(1, 2), 1}};
  std::vector<std::vector<int>> f = {{0, 3, 2}, {0, 2, 1}, {4, 5, 8}, {5, 6, 8}, {6, 7, 8}, {7, 4, 8}, {0, 1, 5},
                                     {0, 5, 4}, {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  Polyhedron p(pts, f, "split-cube");
  EXPECT_EQ(p.vertices().size(), 8u);
  EXPECT_EQ(p.edges().size(), 12u);
  EXPECT_EQ(p.faces().size(), 6u);
  // Face ids by smallest input face: f0 = {0,1} bottom, f1 = {2,3,4,5} top, f2 = {6,7}, ...
  EXPECT_EQ(p.face(1).input_faces, (std::vector<int>{2, 3, 4, 5}));
  EXPECT_EQ(p.face(1).normal, Vec3(0, 0, 1));
  EXPECT_EQ(p.input_face_to_face()[13], 5);
  EXPECT_EQ(p.triangles().size(), 14u);
  for (const auto& v : p.vertices()) EXPECT_NE(v.point, Vec3(Rational(1, 2), Rational(1, 2), 1));
}

TEST(Polyhedron, CollinearEdgesMerge) {
  // Box [0,2]x[0,2]x[0,1] with the midpoint m = (1,0,0) of the bottom-front edge listed in
  // both adjacent faces: m has exactly two collinear boundary segments, so it is no vertex
  // and the edge v0-v1 is one edge whose input chain is 0, 8, 1.
  std::vector<Vec3> pts = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {0, 0, 1},
                           {2, 0, 1}, {2, 2, 1}, {0, 2, 1}, {1, 0, 0}};
  std::vector<std::vector<int>> f = {{0, 3, 2, 1, 8}, {4, 5, 6, 7}, {0, 8, 1, 5, 4},
                                     {1, 2, 6, 5},    {2, 3, 7, 6}, {3, 0, 4, 7}};
  Polyhedron p(pts, f, "box-with-midpoint");
  EXPECT_EQ(p.vertices().size(), 8u);
  EXPECT_EQ(p.edges().size(), 12u);
  EXPECT_EQ(p.edge(0).vertices, (std::array<int, 2>{0, 1}));
  EXPECT_EQ(p.edge(0).input_chain, (std::vector<int>{0, 8, 1}));
  EXPECT_EQ(p.face(0).loops[0].size(), 4u);        // corners only
  EXPECT_EQ(p.face(0).input_loops[0].size(), 5u);  // with the midpoint
}

TEST(Polyhedron, LBlockConcaveEdgeAndSaddleVertices) {
  // L profile (0,0),(2,0),(2,1),(1,1),(1,2),(0,2) over z in [0,1]: 12 vertices, 8 faces
  // (2 caps + 6 walls), 18 edges (6 bottom, 6 top, 6 vertical). The only reflex corner of the
  // profile is (1,1): its vertical edge v3-v9 is concave, the other 17 convex. Its two ends
  // (1,1,0) = v3 and (1,1,1) = v9 meet one concave and two convex edges: saddle. Volume 3.
  Polyhedron p = T::make(T::l_block());
  EXPECT_EQ(p.vertices().size(), 12u);
  EXPECT_EQ(p.faces().size(), 8u);
  EXPECT_EQ(p.edges().size(), 18u);
  EXPECT_EQ(p.concave_edge_count(), 1u);
  EXPECT_EQ(p.convex_edge_count(), 17u);
  EXPECT_EQ(p.volume(), Rational(3));
  int concave = -1;
  for (std::size_t e = 0; e < p.edges().size(); ++e)
    if (!p.edge(static_cast<int>(e)).convex) concave = static_cast<int>(e);
  ASSERT_GE(concave, 0);
  EXPECT_EQ(p.edge(concave).vertices, (std::array<int, 2>{3, 9}));
  for (int v = 0; v < 12; ++v)
    EXPECT_EQ(p.vertex(v).kind, (v == 3 || v == 9) ? Vertex_kind::saddle : Vertex_kind::convex) << v;
}

TEST(Polyhedron, FaceWithHole) {
  // Plate [0,3]² × [0,1] with hole [1,2]²: 16 vertices, 10 faces (top, bottom, 4 outer and 4
  // inner walls), 24 edges (8 top, 8 bottom, 8 vertical); the 4 inner vertical edges are
  // concave. Euler with holes: V − E + F − (hole loops) = 16 − 24 + 10 − 2 = 0 = 2 − 2·genus
  // for genus 1. Volume 9 − 1 = 8. Top face: outer loop CCW about +z, one hole loop (CW).
  Polyhedron p = T::make(T::plate_with_hole());
  EXPECT_EQ(p.vertices().size(), 16u);
  EXPECT_EQ(p.faces().size(), 10u);
  EXPECT_EQ(p.edges().size(), 24u);
  EXPECT_EQ(p.concave_edge_count(), 4u);
  EXPECT_EQ(p.volume(), Rational(8));
  const auto& top = p.face(0);  // the first input face is a top trapezoid
  EXPECT_EQ(top.normal, Vec3(0, 0, 1));
  ASSERT_EQ(top.loops.size(), 2u);
  EXPECT_EQ(top.loops[0].size(), 4u);
  EXPECT_EQ(top.loops[1].size(), 4u);
  EXPECT_EQ(top.input_faces.size(), 4u);
  EXPECT_EQ(top.edges.size(), 8u);
  // Hole corners (1,1,1) etc. are the top ends of concave edges and two convex top edges.
  for (const auto& v : p.vertices()) {
    bool inner = v.point.x >= 1 && v.point.x <= 2 && v.point.y >= 1 && v.point.y <= 2;
    EXPECT_EQ(v.kind, inner ? Vertex_kind::saddle : Vertex_kind::convex);
  }
}

TEST(Polyhedron, InvariantUnderRandomRigidMotions) {
  // Moving the model by a rational rigid motion changes coordinates, never the structure:
  // same ids, same convexity, same loops, same volume; normals rotate with the model.
  std::mt19937_64 rng(5);
  T::Mesh base = T::plate_with_hole();
  Polyhedron p0 = T::make(base);
  for (int k = 0; k < 20; ++k) {
    std::uniform_int_distribution<int> d(-5, 5);
    cstate::Quaternion q(1 + (k % 3), d(rng), d(rng), d(rng));
    cstate::Pose g(q, Vec3(Rational(d(rng)) / 3, Rational(d(rng)) / 7, d(rng)));
    T::Mesh moved = base;
    for (auto& pt : moved.points) pt = g.apply(pt);
    Polyhedron p = T::make(moved);
    ASSERT_EQ(p.edges().size(), p0.edges().size());
    for (std::size_t e = 0; e < p.edges().size(); ++e) {
      EXPECT_EQ(p.edges()[e].vertices, p0.edges()[e].vertices);
      EXPECT_EQ(p.edges()[e].convex, p0.edges()[e].convex);
      EXPECT_EQ(p.edges()[e].face_left, p0.edges()[e].face_left);
    }
    for (std::size_t f = 0; f < p.faces().size(); ++f) {
      EXPECT_EQ(p.faces()[f].loops, p0.faces()[f].loops);
      EXPECT_TRUE(cstate::parallel(p.faces()[f].normal, g.apply_to_vector(p0.faces()[f].normal)));
      EXPECT_GT(cstate::dot(p.faces()[f].normal, g.apply_to_vector(p0.faces()[f].normal)), 0);
    }
    EXPECT_EQ(p.volume(), p0.volume());
  }
}

TEST(ElementRef, ParseAndCheck) {
  EXPECT_EQ(cstate::parse_element_ref("v3"), (Element_ref{Element_kind::vertex, 3}));
  EXPECT_EQ(cstate::parse_element_ref("e12"), (Element_ref{Element_kind::edge, 12}));
  EXPECT_EQ(cstate::parse_element_ref("f0"), (Element_ref{Element_kind::face, 0}));
  EXPECT_EQ(cstate::to_string(Element_ref{Element_kind::edge, 7}), "e7");
  for (const char* bad : {"", "v", "x3", "v-1", "v03", "e1.5", "F2", "v 1", "f12345678901"})
    EXPECT_THROW(cstate::parse_element_ref(bad), Input_error) << bad;
  Polyhedron p = T::make(T::box(0, 0, 0, 1, 1, 1), "box");
  EXPECT_TRUE(p.has({Element_kind::edge, 11}));
  EXPECT_FALSE(p.has({Element_kind::edge, 12}));
  try {
    p.check({Element_kind::edge, 99});
    FAIL();
  } catch (const Input_error& e) {
    EXPECT_STREQ(e.what(), "model 'box' has no element e99 (it has 12 edges)");
  }
}

TEST(Polyhedron, RejectsZeroThicknessFold) {
  // Two coplanar triangles with opposite orientation glued along all edges: closed and
  // consistently oriented but zero volume and folded onto itself.
  std::vector<Vec3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  std::vector<std::vector<int>> f = {{0, 1, 2}, {0, 2, 1}, {1, 3, 2}, {1, 2, 3}};
  EXPECT_THROW(Polyhedron(pts, f, "fold"), Input_error);
}

// ---- Many-sided and long, thin models (faces of more than 32 vertices take the plane
// sweep / constrained Delaunay path of internal/polygon2; the self-intersection sweep runs
// in all three axes) ----

namespace {

// The convex polygon P_i = (i, i²), i = 0..k, closed by the chord back to P_0 (CCW: the
// parabola is below the chord y = k x). Twice its area by the shoelace formula:
// Σ_{i<k} (i (i+1)² − (i+1) i²) + (k·0 − 0·k²) = Σ_{i<k} i (i+1) = (k−1) k (k+1) / 3.
std::vector<std::pair<Rational, Rational>> parabola(int k) {
  std::vector<std::pair<Rational, Rational>> p;
  for (int i = 0; i <= k; ++i) p.emplace_back(i, i * i);
  return p;
}

std::string message(const T::Mesh& m) {
  try {
    T::make(m, "m");
  } catch (const Input_error& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

// Coordinates given as rationals that gmpxx has not canonicalized (2/2, 4/4, 6/3 built from
// their numerators and denominators) are the box [0,1]² × [0,2] all the same: its vertices
// compare equal to the canonical points. A coordinate with denominator 0 is refused by name.
TEST(Polyhedron, NonCanonicalCoordinatesAreTheirValues) {
  const Rational one(2, 2), also_one(4, 4), two(6, 3);
  ASSERT_NE(one.get_den(), 1);  // gmpxx keeps what it was given
  const Polyhedron p = T::make(T::box(0, 0, 0, one, also_one, two));
  EXPECT_EQ(p.volume(), Rational(2));
  for (const auto& x : {Vec3(1, 1, 2), Vec3(0, 1, 0), Vec3(1, 0, 2)})
    EXPECT_TRUE(std::any_of(p.vertices().begin(), p.vertices().end(), [&](const auto& v) { return v.point == x; }))
        << cstate::to_string(x);
  T::Mesh bad = T::box(0, 0, 0, 1, 1, 1);
  mpq_set_si(bad.points[0].x.get_mpq_t(), 1, 0);
  EXPECT_EQ(message(bad), "m: a vertex coordinate has denominator 0");
}

TEST(Polyhedron, ManySidedPrism) {
  for (int k : {20, 31, 32, 100, 1000}) {  // caps of k + 1 vertices: both sides of the 32 threshold
    Polyhedron p = T::make(T::extrude(parabola(k), 0, 1));
    const std::size_t n = static_cast<std::size_t>(k) + 1;  // polygon vertices
    // Volume = area × height 1 = (k−1) k (k+1) / 6.
    EXPECT_EQ(p.volume(), Rational((k - 1) * k * (k + 1)) / 6) << k;
    EXPECT_EQ(p.faces().size(), n + 2) << k;
    EXPECT_EQ(p.edges().size(), 3 * n) << k;
    EXPECT_EQ(p.vertices().size(), 2 * n) << k;
    EXPECT_TRUE(p.is_convex()) << k;
    // Each cap is triangulated into n − 2 triangles, each wall into 2.
    EXPECT_EQ(p.triangles().size(), 2 * (n - 2) + 2 * n) << k;
    EXPECT_EQ(p.face(1).loops.size(), 1u);
    EXPECT_EQ(p.face(1).loops[0].size(), n);
  }
}

TEST(Polyhedron, ManySidedFacesRejectedAsBefore) {
  for (int k : {20, 100}) {  // the same defects, small-polygon path and plane-sweep path
    // Two neighbours swapped: P4 P6 P5 P7: segment P4P6 (slope 10) passes above P5 = (5, 25)
    // (it is at 26 there) and below P7's segment at x = 6 (36 < 37): the cap crosses itself.
    auto crossing = parabola(k);
    std::swap(crossing[5], crossing[6]);
    EXPECT_NE(message(T::extrude(crossing, 0, 1)).find("m: face 0 is not a simple polygon"), std::string::npos) << k;
    // Folding back: after P_k comes the midpoint of P_{k−1} P_k, on the edge just walked.
    auto fold = parabola(k);
    fold.emplace_back((fold[static_cast<std::size_t>(k) - 1].first + fold.back().first) / 2,
                      (fold[static_cast<std::size_t>(k) - 1].second + fold.back().second) / 2);
    EXPECT_NE(message(T::extrude(fold, 0, 1)).find("m: face 0 is not a simple polygon"), std::string::npos) << k;
    // A vertex of the cap touching a non-adjacent edge: the extra vertex X = (k/2, k²/2)
    // inserted between P_2 and P_3 lies on the chord y = k x (the edge P_k -> P_0).
    auto touch = parabola(k);
    touch.insert(touch.begin() + 3, {Rational(k) / 2, Rational(k * k) / 2});
    EXPECT_NE(message(T::extrude(touch, 0, 1)).find("m: face 0 is not a simple polygon"), std::string::npos) << k;
  }
  // Collinear neighbours are allowed on both paths: the midpoint of the chord is inserted
  // (not a corner: it lies in the middle of a straight edge), the wall over the chord is
  // given as two quads that merge. Volume and counts as without it.
  for (int k : {20, 100}) {
    auto with_mid = parabola(k);
    with_mid.emplace_back(Rational(k) / 2, Rational(k * k) / 2);
    Polyhedron p = T::make(T::extrude(with_mid, 0, 1));
    const std::size_t n = static_cast<std::size_t>(k) + 1;
    EXPECT_EQ(p.volume(), Rational((k - 1) * k * (k + 1)) / 6) << k;
    EXPECT_EQ(p.faces().size(), n + 2) << k;
    EXPECT_EQ(p.vertices().size(), 2 * n) << k;
    EXPECT_EQ(p.edges().size(), 3 * n) << k;
  }
}

TEST(Polyhedron, LongThinRod) {
  // A square tube along y: ring j (j = 0..L) has corners (0, j, z), (1/10, j, z),
  // (1/10, j, z + 1/10), (0, j, z + 1/10) with z = (j mod 2)/20: the bottom and top quads
  // tilt alternately (never coplanar with a neighbour), the two walls x = 0 and x = 1/10
  // merge into one (2L+2)-gon each. Every box overlaps every other along x.
  const int L = 400;
  T::Mesh m;
  for (int j = 0; j <= L; ++j) {
    const Rational z = Rational(j % 2) / 20, y = j;
    const Rational w = Rational(1) / 10;
    m.points.emplace_back(0, y, z);
    m.points.emplace_back(w, y, z);
    m.points.emplace_back(w, y, z + w);
    m.points.emplace_back(0, y, z + w);
  }
  for (int j = 0; j < L; ++j)
    for (int k = 0; k < 4; ++k) m.faces.push_back({4 * j + k, 4 * (j + 1) + k, 4 * (j + 1) + (k + 1) % 4, 4 * j + (k + 1) % 4});
  m.faces.push_back({0, 1, 2, 3});
  m.faces.push_back({4 * L + 3, 4 * L + 2, 4 * L + 1, 4 * L});
  Polyhedron p = T::make(m);
  // Volume: the cross-section (1/10)² = 1/100 swept along y (the z offset of each ring
  // shears the tube but keeps the area of every y-section): L/100.
  EXPECT_EQ(p.volume(), Rational(L) / 100);
  // Faces: 2L tilted bottom/top quads + 2 merged walls + 2 caps; every input vertex is a corner.
  EXPECT_EQ(p.faces().size(), static_cast<std::size_t>(2 * L + 4));
  EXPECT_EQ(p.vertices().size(), static_cast<std::size_t>(4 * (L + 1)));
  // The wall x = 0 is the face of the input quad k = 3 of ring 0 (input face 3).
  const auto& wall = p.face(p.input_face_to_face()[3]);
  EXPECT_EQ(wall.normal, Vec3(-1, 0, 0));
  EXPECT_EQ(wall.input_faces.size(), static_cast<std::size_t>(L));
  EXPECT_EQ(wall.loops[0].size(), static_cast<std::size_t>(2 * L + 2));
  // Saddle vertices along the walls' zig-zag: at a ring 0 < j < L the bottom edge bends.
  std::size_t saddles = 0;
  for (const auto& v : p.vertices()) saddles += v.kind == Vertex_kind::saddle;
  EXPECT_GT(saddles, 0u);
  // Pushing ring L/2 through the neighbouring ring's wall makes it self-intersect: move
  // ring 200 to y = 201.5, past ring 201 (the tube folds back onto itself).
  for (int k = 0; k < 4; ++k) m.points[static_cast<std::size_t>(4 * (L / 2) + k)].y = Rational(403, 2);
  const std::string msg = message(m);
  EXPECT_NE(msg.find("intersect each other (self-intersection)"), std::string::npos) << msg;
}

// find_self_intersection on coplanar triangle pairs of different faces (decided in 2-D: in
// 3-D every orientation among coplanar points is exactly zero). All in the plane z = 1/3,
// face 0 = T0 = (0,0) (4,0) (0,4), CCW about +z.
TEST(SelfIntersection, CoplanarPairs) {
  using P2 = std::pair<Rational, Rational>;
  auto run = [](const std::vector<P2>& t1, bool flip) {
    std::vector<Vec3> pts;
    for (const P2& p : std::vector<P2>{{0, 0}, {4, 0}, {0, 4}}) pts.emplace_back(p.first, p.second, Rational(1) / 3);
    std::array<int, 3> second{0, 0, 0};
    for (std::size_t k = 0; k < 3; ++k) {
      // A point equal to one of T0's is shared (same index), as in a mesh.
      int idx = -1;
      for (std::size_t i = 0; i < pts.size(); ++i)
        if (pts[i] == Vec3(t1[k].first, t1[k].second, Rational(1) / 3)) idx = static_cast<int>(i);
      if (idx < 0) {
        pts.emplace_back(t1[k].first, t1[k].second, Rational(1) / 3);
        idx = static_cast<int>(pts.size()) - 1;
      }
      second[k] = idx;
    }
    if (flip) std::swap(second[1], second[2]);  // face 1 with the opposite normal
    const std::vector<std::array<int, 3>> tris{{0, 1, 2}, second};
    const std::vector<Vec3> normals{Vec3(0, 0, 1), flip ? Vec3(0, 0, -1) : Vec3(0, 0, 1)};
    return cstate::internal::find_self_intersection(pts, tris, {0, 1}, normals, {}, {}).has_value();
  };
  for (bool flip : {false, true}) {
    // No shared vertex, overlapping: (1,1) lies inside T0 (1 + 1 < 4).
    EXPECT_TRUE(run({{1, 1}, {5, 1}, {1, 5}}, flip));
    // No shared vertex, apart: (5,5) (9,5) (5,9) all have x + y > 4.
    EXPECT_FALSE(run({{5, 5}, {9, 5}, {5, 9}}, flip));
    // No shared vertex, touching at one point: (2,2) lies on T0's edge x + y = 4.
    EXPECT_TRUE(run({{2, 2}, {5, 2}, {2, 5}}, flip));
    // Shared vertex (0,0), the other triangle in the opposite quadrant: they meet only there.
    EXPECT_FALSE(run({{0, 0}, {-4, 0}, {0, -4}}, flip));
    // Shared vertex (0,0), (0,0) (4,4) (-1,4): its edge to (4,4) enters T0 (e.g. (1,1)).
    EXPECT_TRUE(run({{0, 0}, {4, 4}, {-1, 4}}, flip));
    // Shared vertex (0,0), sharing the direction of T0's edge along x beyond (4,0):
    // (0,0) (8,0) (8,-1) overlaps T0's edge [0,4] x {0} along a segment.
    EXPECT_TRUE(run({{0, 0}, {8, -1}, {8, 0}}, flip));
  }
}
