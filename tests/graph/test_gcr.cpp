// GCR growth, merging, planning and exports (graph/gcr.hpp, graph/io.hpp) on scenes whose
// graphs are derived by hand.
#include "cstate/graph/gcr.hpp"

#include "../contact/constraint_scenes.hpp"
#include "cstate/contact/certify.hpp"
#include "cstate/contact/neighbours.hpp"
#include "cstate/graph/io.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sys/stat.h>
#include <map>
#include <set>

namespace cstate::test {
namespace {

using ct::face_with;

struct Cube_table {
  Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube");
  Polyhedron table = make(box(-5, -5, -1, 5, 5, 0), "table");
  Contact_body A{cube}, B{table};
  int bottom = face_with(cube, Vec3(0, 0, -1), 0);
  int top = face_with(table, Vec3(0, 0, 1), 0);
};

// The cube's GCR graph from the flat f-f seed, grown once for the tests below: ctest runs
// each test in its own process, so the first one writes it (atomically) into the build tree
// and the others read it back (GrowthIsDeterministic grows it again and compares bytes).
const Gcr_graph& cube_graph() {
  static const Gcr_graph g = [] {
    Cube_table s;
    // Keyed by this executable's modification time, so a rebuilt library never reads a
    // graph grown by an older one.
    struct stat exe {};
    ::stat("/proc/self/exe", &exe);
    const std::string file = std::string(CSTATE_BINARY_DIR) + "/tests/graph/cube_table_gcr_" +
                             std::to_string(static_cast<long long>(exe.st_mtime)) + ".json";
    if (std::ifstream in(file); in) {
      try {
        return gcr_graph_from_json(nlohmann::json::parse(in), file, &s.cube, &s.table);
      } catch (const std::exception&) {  // a stale or partial file: grow again
      }
    }
    Gcr_graph out;
    grow_gcr(s.A, s.B, Pose(), out);
    write_file_atomically(file, to_json(out).dump());
    return out;
  }();
  return g;
}

bool in_closure(const Polyhedron& p, const Element_ref& r, const Element_ref& of) {
  if (r == of) return true;
  const auto bd = p.boundary(of);
  return std::find(bd.begin(), bd.end(), r) != bd.end();
}

// Every CF of the graph relaxes the seed f-f(bottom, top) step by step, so each is one PC
// whose elements lie in the closures of the two faces — bottom: 1 face, 4 edges, 4 vertices;
// table top likewise — or free space. Counting by element pairs and type (all elements
// convex, so every type is admissible): f-f 1; f-e 1·4; f-v 1·4; e-f 4·1; v-f 4·1; e-e-cross
// and e-e-touch 4·4 each; e-v, v-e, v-v 4·4 each; none 1: 1 + 16 + 80 + 1 = 98 CFs. Each is
// reachable: the 17 direct relaxations (test_relax.cpp derives each motion); an edge or a
// vertex on the table reaches each table edge and corner by sliding (e-v, v-e, v-v, and
// e-e-touch for a parallel pair), turning a quarter about the table's normal first makes a
// perpendicular pair parallel (e-e-touch) or a parallel pair crossing (e-e-cross), and an
// edge crossing a table edge lifts off about that edge's line (e-e-cross). So the graph has
// exactly these 98 CFs.
TEST(Gcr, CubeOnATableFromItsFaceSeed) {
  Cube_table s;
  const Gcr_graph& graph = cube_graph();
  const auto& g = graph.g;
  ASSERT_GE(boost::num_vertices(g), 18u);
  EXPECT_TRUE(g[0].seed);
  EXPECT_EQ(g[0].cf, Contact_formation({{Pc_type::f_f, s.bottom, s.top}}));
  EXPECT_EQ(g[0].dof, 3);  // two translations in the plane, one rotation about its normal
  std::set<Contact_formation> cfs;
  std::size_t free_states = 0;
  for (auto v : boost::make_iterator_range(boost::vertices(g))) {
    const Contact_state& st = g[v];
    cfs.insert(st.cf);
    EXPECT_EQ(detect(s.A, s.B, st.pose).cf, st.cf) << "state " << v;
    if (st.cf.empty()) {
      ++free_states;
      continue;
    }
    ASSERT_EQ(st.cf.size(), 1u) << to_string(st.cf);
    const auto& pc = st.cf.pcs()[0];
    EXPECT_TRUE(in_closure(s.cube, pc.a_ref(), {Element_kind::face, s.bottom})) << to_string(pc);
    EXPECT_TRUE(in_closure(s.table, pc.b_ref(), {Element_kind::face, s.top})) << to_string(pc);
  }
  EXPECT_EQ(cfs.size(), 98u);
  EXPECT_EQ(free_states, 1u) << "free space is one state (joined through a far pose)";
  // The free state lies clear of the table: the first relaxation to free space lifts the
  // cube straight up off the top (test_relax.cpp, "flat cube -> none"), and the growth
  // moves on along that direction d = +z until d·t' = M + ρ(|d|² + 1) + |d|² (gcr.cpp,
  // lift_clear; M the table's highest z, ρ the cube's largest L1 vertex norm), so every
  // vertex of the cube is above the table's highest vertex at any rotation: t'_z − ρ > M
  // (|R x| <= |x| <= ρ). The relaxation's own end, just off the top, is not that high.
  {
    Rational top = s.table.vertex(0).point.z, reach = 0;
    for (const auto& v : s.table.vertices()) top = std::max(top, v.point.z);
    for (const auto& v : s.cube.vertices()) reach = std::max<Rational>(reach, abs(v.point.x) + abs(v.point.y) + abs(v.point.z));
    for (auto v : boost::make_iterator_range(boost::vertices(g))) {
      if (!g[v].cf.empty()) continue;
      EXPECT_GT(g[v].pose.translation().z - reach, top) << "free state " << v << " at " << to_string(g[v].pose);
      for (const auto& x : s.cube.vertices()) EXPECT_GT(g[v].pose.apply(x.point).z, top) << "free state " << v;
    }
  }
  auto must = lcn_cfs(s.cube, s.table, g[0].cf);
  must.push_back(Contact_formation());
  ASSERT_EQ(must.size(), 17u);
  for (const auto& cf : must) EXPECT_TRUE(cfs.count(cf)) << to_string(cf) << " missing";
  std::map<Pc_type, std::size_t> by_type;
  for (const auto& cf : cfs)
    if (!cf.empty()) ++by_type[cf.pcs()[0].type];
  EXPECT_EQ(by_type[Pc_type::f_f], 1u);
  EXPECT_EQ(by_type[Pc_type::f_e], 4u);
  EXPECT_EQ(by_type[Pc_type::f_v], 4u);
  EXPECT_EQ(by_type[Pc_type::e_f], 4u);
  EXPECT_EQ(by_type[Pc_type::v_f], 4u);
  for (Pc_type t : {Pc_type::e_e_cross, Pc_type::e_e_touch, Pc_type::e_v, Pc_type::v_e, Pc_type::v_v})
    EXPECT_EQ(by_type[t], 16u) << to_string(t);
  // Every hypothesis is accounted for: an edge or a rejection.
  const Graph_stats& st = graph.stats;
  EXPECT_EQ(st.hypotheses, st.pruned_convexity + st.pruned_isolated + st.pruned_unreachable + st.pruned_orientation + st.found +
                               st.proved_infeasible + st.not_found + st.budget_stops);
  EXPECT_GE(st.found, boost::num_edges(g)) << "every edge is a found relaxation (two may give one edge)";
  // And every hypothesis is found: each contact state has an edge to each of its topological
  // LCN CFs and to free space. By hand: a PC of convex elements relaxes to each PC of its
  // elements' boundaries (slide to that boundary, then tilt the rest off: the table top is
  // far larger than the cube, and the elements are convex), and to free space (lift). So the
  // edges are 17 + 4·15 + 4·15 + 4·9 + 4·9 + 20·5 + 20·5 + 16·3 + 16·3 + 16·1 = 521 by the
  // states' PC types (tests/graph/analytics/test_analytics.py, OUT_DEGREE_BY_TYPE).
  EXPECT_EQ(st.not_found, 0u);
  EXPECT_EQ(st.found, st.hypotheses);
  EXPECT_EQ(boost::num_edges(g), 521u);
  for (auto v : boost::make_iterator_range(boost::vertices(g))) {
    if (g[v].cf.empty()) continue;
    EXPECT_EQ(boost::out_degree(v, g), lcn_cfs(s.cube, s.table, g[v].cf).size() + 1) << "state " << v << " " << to_string(g[v].cf);
  }
  // Identity: the cube and the table are convex, so every CF of one PC here is one region,
  // except the two with a sense. e-e-cross: two convex edges cross with one of two senses
  // (the sign of (R u_A × u_B)·g_B, g_B in the interior of B's edge normal cone, never
  // changes within a region — the contact normal stays inside that cone — and flips only
  // through parallel edges, which is e-e-touch, another CF). e-e-touch: the parallel edges
  // run the same way or opposite ways (sgn((R u_A)·u_B) ≠ 0 while they stay parallel; a
  // half turn about the contact normal flips it). So a CF has at most one state, an
  // e-e-cross or e-e-touch CF at most two, and the joins (connect, a contact point kept on
  // both elements) must find the rest.
  std::map<Contact_formation, std::size_t> states_of;
  for (auto v : boost::make_iterator_range(boost::vertices(g))) ++states_of[g[v].cf];
  for (const auto& [cf, n] : states_of) {
    if (!cf.empty() && (cf.pcs()[0].type == Pc_type::e_e_cross || cf.pcs()[0].type == Pc_type::e_e_touch))
      EXPECT_LE(n, 2u) << to_string(cf);
    else EXPECT_EQ(n, 1u) << to_string(cf) << " was reached as several states that connect() did not join";
  }
  // And the two senses are proved (regions.hpp), not merely "not joined": every state of a
  // CF with two states lists the other as distinct, and no state is left not joined.
  for (auto v : boost::make_iterator_range(boost::vertices(g))) {
    EXPECT_TRUE(g[v].not_joined.empty()) << "state " << v << " " << to_string(g[v].cf);
    EXPECT_EQ(g[v].distinct.size(), states_of[g[v].cf] - 1) << "state " << v << " " << to_string(g[v].cf);
  }
}

TEST(Gcr, EveryEdgeIsACertifiedRelaxationBetweenRepresentativePoses) {
  Cube_table s;
  const auto& g = cube_graph().g;
  std::size_t checked = 0;
  for (auto e : boost::make_iterator_range(boost::edges(g))) {
    const auto u = boost::source(e, g), v = boost::target(e, g);
    const Contact_path& p = g[e].path;
    EXPECT_EQ(p.start, g[u].pose);
    EXPECT_EQ(segment_start_poses(p).back(), g[v].pose);
    EXPECT_TRUE(g[v].cf.empty() || is_lcn_cf(s.cube, s.table, g[v].cf, g[u].cf))
        << to_string(g[v].cf) << " from " << to_string(g[u].cf);
    if (checked++ % 7 == 0) {  // every 7th edge re-certified here (all of them cost seconds)
      const Certify_result r = certify(s.A, s.B, p);
      EXPECT_TRUE(r.certified) << (r.violation ? r.violation->message : "");
    }
  }
  EXPECT_GT(checked, 100u);
}

TEST(Gcr, GrowthIsDeterministic) {
  Cube_table s;
  Gcr_graph again;
  grow_gcr(s.A, s.B, Pose(), again);
  EXPECT_EQ(to_json(again).dump(), to_json(cube_graph()).dump());  // the same bytes
}

// The box A = [0,1]³ in the concave corner of corner_block(): three f-f, DOF 0. Expanding
// only the seed: the 7 CFs that keep a subset of the three contacts (translations away from
// the dropped walls) must appear; two f-f kept with anything of the third face's elements
// cannot (the orientation and the translation are then fixed: rank 6, or the first-order
// cone is {0}) and are rejected as pruned or proved infeasible.
TEST(Gcr, BoxInACornerSeedExpansion) {
  const Polyhedron box1 = make(box(0, 0, 0, 1, 1, 1), "box"), corner = make(ct::corner_block(), "corner");
  const Contact_body A(box1), B(corner);
  Gcr_graph graph;
  Gcr_options opt;
  opt.max_expanded = 1;
  grow_gcr(A, B, Pose(), graph, opt);
  const auto& g = graph.g;
  const Contact_formation seed = g[0].cf;
  ASSERT_EQ(seed.size(), 3u);
  EXPECT_EQ(g[0].dof, 0);
  std::set<Contact_formation> cfs;
  for (auto v : boost::make_iterator_range(boost::vertices(g))) cfs.insert(g[v].cf);
  for (unsigned mask = 0; mask < 7; ++mask) {
    std::vector<Principal_contact> keep;
    for (unsigned i = 0; i < 3; ++i)
      if (mask & (1u << i)) keep.push_back(seed.pcs()[i]);
    EXPECT_TRUE(cfs.count(Contact_formation(keep))) << to_string(Contact_formation(keep));
  }
  std::size_t two_plus = 0;
  for (const auto& r : graph.rejected) {
    std::size_t kept = 0;
    for (const auto& pc : r.cf.pcs()) kept += seed.contains(pc) ? 1 : 0;
    if (kept == 2 && r.cf.size() == 3) {
      ++two_plus;
      EXPECT_TRUE(r.reason == Rejection::pruned_isolated || r.reason == Rejection::proved_infeasible ||
                  r.reason == Rejection::pruned_convexity)
          << to_string(r.cf) << ": " << to_string(r.reason) << " " << r.why;
    }
  }
  EXPECT_GT(two_plus, 0u);
  for (const auto& cf : cfs) {
    std::size_t kept = 0;
    for (const auto& pc : cf.pcs()) kept += seed.contains(pc) ? 1 : 0;
    EXPECT_FALSE(kept == 2 && cf.size() == 3) << to_string(cf) << " cannot be reached";
  }
  const Graph_stats& st = graph.stats;
  EXPECT_EQ(st.hypotheses, 5830u + 1u);  // the topological LCN CFs and free space
  // Orientation compatibility: keeping the wall x = 0 (f-f: turns about +x only) with the
  // box's vertex (0,0,1) on the wall y = 0 — that vertex's edge along +x stays parallel to
  // the wall y = 0, so the vertex inside it brings the edge in (e-f): pruned before any
  // motion search (constraints.hpp, orientation_conflict; derived in test_constraints.cpp).
  {
    const int x0 = ct::face_with(box1, Vec3(-1, 0, 0), 0);
    const Contact_formation h({{Pc_type::f_f, x0, ct::face_with(corner, Vec3(1, 0, 0), 0)},
                               {Pc_type::v_f, ct::vertex_at(box1, Vec3(0, 0, 1)), ct::face_with(corner, Vec3(0, 1, 0), 0)}});
    bool seen = false;
    for (const auto& r : graph.rejected)
      if (r.cf == h) {
        seen = true;
        EXPECT_EQ(r.reason, Rejection::pruned_orientation) << r.why;
      }
    EXPECT_TRUE(seen) << to_string(h);
    EXPECT_GT(st.pruned_orientation, 0u);
  }
  EXPECT_GT(st.pruned_convexity + st.pruned_isolated, 0u);
  // max_depth 1 expands the seed only: the same graph, byte for byte.
  Gcr_graph by_depth;
  Gcr_options d1;
  d1.max_depth = 1;
  grow_gcr(A, B, Pose(), by_depth, d1);
  EXPECT_EQ(to_json(by_depth).dump(), to_json(graph).dump());
}

// The seed's LCN contact states, derived from the geometry. Near the seed pose A = [0,1]³ is
// turned by R = R(q), q = (1, x, y, z) with x, y, z small, and translated so that it keeps
// or leaves each wall (the walls are orthogonal: one translation component each, so each
// wall's contact is kept or dropped on its own). Face F_a of A (a = x, y, z: the face in the
// plane p_a = 0) touches wall a where the linear function (R p)_a = Σ_j r_aj p_j is smallest
// over F_a, and on F_a it depends on the two entries r_aj (j ≠ a) only: both 0 — the face
// (f-f); one 0 — the edge along it, at p_j = 0 or 1 by the other's sign (e-f); neither —
// a vertex (v-f). With w = 1 the entries are, up to the factor 2/|q|², r_12 = xy − z,
// r_21 = xy + z, r_13 = xz + y, r_31 = xz − y, r_23 = yz − x, r_32 = yz + x. Every sign
// pattern of them near q = (1, 0, 0, 0) appears on the grid x, y, z ∈ {0, ±c ε^k}
// (c ∈ {1/2, 1, 2}, k = 1, 2, 3, ε = 1/1000) together with the surfaces where one entry
// vanishes (z = ±xy, y = ±xz, x = ±yz): 51 patterns — the identity; a turn about one axis
// (6: a face flat, two edges); two or three nonzero components (20 patterns: three
// vertices); three nonzero with one entry zero (24: an edge and two vertices). With each
// wall kept or dropped, and the seed itself left out: 183 CFs (free space, 12 e-f, 6 e-f +
// e-f, 6 e-f + e-f + f-f, 12 e-f + f-f, 48 e-f + v-f, 24 e-f + v-f + v-f, 3 f-f, 3 f-f + f-f,
// 12 v-f, 36 v-f + v-f, 20 v-f + v-f + v-f).
//
// The growth must find every one of them that a single turn with every breaking contact
// separating at first order reaches: all those with a flat face or an edge only (43), the
// 12 single v-f, and the 8 three-vertex CFs of the turns about the diagonals (±1, ±1, ±1)
// (family C of relax: the LP picks the axis); every CF with an edge kept flush while the
// rest tilts (48 e-f + v-f, 24 e-f + v-f + v-f), which needs a turn about a moving axis —
// the rotations with r_12 = 0 form a surface through the identity that holds no turn about
// a fixed axis but is swept by the compound turns (1, σλ a) ⊗ (1, σμ b), e.g.
// (1, σλ e_x) ⊗ (1, σμ e_y) = (1, σλ, σμ, σ²λμ), z = xy (family D; the vertex of a face
// whose edge both turns keep level with its wall leaves it at second order, by the senses
// of the two turns); the turns about the bisectors (1, ±1, 0) and the like, which put a
// vertex on each wall although they keep a face's edge level at first order on two walls —
// the vertex that must leave does so at second order (family E); and nothing outside the
// 183. The last 6 (v-f + v-f) keep the box's corner vertex, at the corner's own vertex, on
// one wall while it leaves the other two (the turn family C's LP picks, once each of the
// vertex's walls is a witness of its own — a vertex kept on one wall counted as kept on
// all). So every one of the 183 is found.
// The PC of each face F_x, F_y, F_z of A with its wall at the turn q = (1, x, y, z).
std::array<Principal_contact, 3> corner_face_pcs(const Polyhedron& box1, const Polyhedron& corner, const Rational& x,
                                                 const Rational& y, const Rational& z) {
  const int wall[3] = {face_with(corner, Vec3(1, 0, 0), 0), face_with(corner, Vec3(0, 1, 0), 0),
                       face_with(corner, Vec3(0, 0, 1), 0)};
  // The rows of M(q) (R = M / |q|², the positive factor dropped).
  const Rational M[3][3] = {{1 + x * x - y * y - z * z, 2 * (x * y - z), 2 * (x * z + y)},
                            {2 * (x * y + z), 1 - x * x + y * y - z * z, 2 * (y * z - x)},
                            {2 * (x * z - y), 2 * (y * z + x), 1 - x * x - y * y + z * z}};
  std::array<Principal_contact, 3> pc;
  for (int a = 0; a < 3; ++a) {
    std::vector<Vec3> lowest;  // the corners of F_a where (R p)_a is smallest
    std::optional<Rational> m;
    for (int i = 0; i < 8; ++i) {
      const Vec3 p((i & 1) ? 1 : 0, (i & 2) ? 1 : 0, (i & 4) ? 1 : 0);
      if (sgn(p[a]) != 0) continue;
      const Rational v = M[a][0] * p.x + M[a][1] * p.y + M[a][2] * p.z;
      if (!m || v < *m) {
        m = v;
        lowest.clear();
      }
      if (v == *m) lowest.push_back(p);
    }
    Vec3 n;
    n[a] = -1;
    if (lowest.size() == 4) pc[static_cast<std::size_t>(a)] = {Pc_type::f_f, face_with(box1, n, 0), wall[a]};
    else if (lowest.size() == 2) pc[static_cast<std::size_t>(a)] = {Pc_type::e_f, ct::edge_between(box1, lowest[0], lowest[1]), wall[a]};
    else pc[static_cast<std::size_t>(a)] = {Pc_type::v_f, ct::vertex_at(box1, lowest[0]), wall[a]};
  }
  return pc;
}

std::set<Contact_formation> corner_seed_lcn(const Polyhedron& box1, const Polyhedron& corner) {
  const Rational eps(1, 1000);
  std::vector<Rational> vals{Rational(0)};
  for (int k = 1; k <= 3; ++k)
    for (const Rational& c : {Rational(1, 2), Rational(1), Rational(2)}) {
      Rational e = c;
      for (int i = 0; i < k; ++i) e *= eps;
      vals.push_back(e);
      vals.push_back(-e);
    }
  std::vector<std::array<Rational, 3>> qs;
  for (const auto& u : vals)
    for (const auto& v : vals) {
      for (const auto& w : vals) qs.push_back({u, v, w});
      qs.push_back({u, v, u * v});    // r_12 = 0
      qs.push_back({u, v, -u * v});   // r_21 = 0
      qs.push_back({u, u * v, v});    // r_31 = 0 (y = xz)
      qs.push_back({u, -u * v, v});   // r_13 = 0
      qs.push_back({u * v, u, v});    // r_23 = 0 (x = yz)
      qs.push_back({-u * v, u, v});   // r_32 = 0
    }
  std::set<Contact_formation> out;
  for (const auto& [x, y, z] : qs) {
    const auto pc = corner_face_pcs(box1, corner, x, y, z);
    for (unsigned keep = 0; keep < 8; ++keep) {
      std::vector<Principal_contact> pcs;
      for (std::size_t a = 0; a < 3; ++a)
        if (keep & (1u << a)) pcs.push_back(pc[a]);
      out.insert(Contact_formation(pcs));
    }
  }
  return out;
}

TEST(Gcr, BoxInACornerSeedLcnStatesByHand) {
  const Polyhedron box1 = make(box(0, 0, 0, 1, 1, 1), "box"), corner = make(ct::corner_block(), "corner");
  const Contact_body A(box1), B(corner);
  std::set<Contact_formation> derived = corner_seed_lcn(box1, corner);
  Gcr_graph graph;
  Gcr_options opt;
  opt.max_expanded = 1;
  grow_gcr(A, B, Pose(), graph, opt);
  const auto& g = graph.g;
  ASSERT_EQ(derived.erase(g[0].cf), 1u);  // the identity's pattern: the seed
  ASSERT_EQ(derived.size(), 183u);
  auto kinds = [](const Contact_formation& cf) {
    std::multiset<Pc_type> k;
    for (const auto& pc : cf.pcs()) k.insert(pc.type);
    return k;
  };
  std::map<std::multiset<Pc_type>, int> by_kind;
  for (const auto& cf : derived) ++by_kind[kinds(cf)];
  using T = Pc_type;
  const std::map<std::multiset<Pc_type>, int> expected{
      {{}, 1}, {{T::e_f}, 12}, {{T::e_f, T::e_f}, 6}, {{T::e_f, T::e_f, T::f_f}, 6}, {{T::e_f, T::f_f}, 12},
      {{T::e_f, T::v_f}, 48}, {{T::e_f, T::v_f, T::v_f}, 24}, {{T::f_f}, 3}, {{T::f_f, T::f_f}, 3},
      {{T::v_f}, 12}, {{T::v_f, T::v_f}, 36}, {{T::v_f, T::v_f, T::v_f}, 20}};
  EXPECT_EQ(by_kind, expected);
  std::set<Contact_formation> found;
  for (auto v : boost::make_iterator_range(boost::vertices(g)))
    if (v != 0) found.insert(g[v].cf);
  for (const auto& cf : found) EXPECT_TRUE(derived.count(cf)) << to_string(cf) << " is not next to the seed";
  // Every CF with a flat face or edges only, every single vertex, and every edge flush with
  // its wall beside vertices on the others.
  std::size_t flush = 0;
  for (const auto& cf : derived) {
    const auto k = kinds(cf);
    if (k.count(T::v_f) == 0 || k.size() == 1) {
      EXPECT_TRUE(found.count(cf)) << to_string(cf);
    }
    if (k.count(T::e_f) == 1 && k.count(T::v_f) == k.size() - 1 && k.size() > 1) {
      ++flush;
      EXPECT_TRUE(found.count(cf)) << to_string(cf) << " (a compound turn)";
    }
  }
  EXPECT_EQ(flush, 72u);
  // The turns about the eight diagonals, q = (1, ε s) with s ∈ {±1}³: all six entries are
  // nonzero at first order (r_12 ≈ −2ε s_z, r_13 ≈ 2ε s_y, ...), each wall gets one vertex.
  std::set<Contact_formation> diagonals;
  for (int i = 0; i < 8; ++i) {
    const Rational e(1, 1000);
    const auto pc = corner_face_pcs(box1, corner, (i & 1) ? e : -e, (i & 2) ? e : -e, (i & 4) ? e : -e);
    diagonals.insert(Contact_formation(std::vector<Principal_contact>(pc.begin(), pc.end())));
  }
  EXPECT_EQ(diagonals.size(), 8u);
  for (const auto& cf : diagonals) {
    EXPECT_EQ(kinds(cf), (std::multiset<Pc_type>{T::v_f, T::v_f, T::v_f})) << to_string(cf);
    EXPECT_TRUE(found.count(cf)) << to_string(cf) << " (a turn about a diagonal)";
  }
  EXPECT_EQ(found.size(), boost::num_vertices(g) - 1);  // one state per CF
  // The turns about the 12 bisectors (±1, ±1, 0), (±1, 0, ±1), (0, ±1, ±1) (family E), a
  // vertex on each wall: with the 8 diagonals, all 20 three-vertex CFs.
  std::size_t three_vertices = 0;
  for (const auto& cf : derived)
    if (kinds(cf) == std::multiset<Pc_type>{T::v_f, T::v_f, T::v_f}) {
      ++three_vertices;
      EXPECT_TRUE(found.count(cf)) << to_string(cf) << " (a turn about a bisector)";
    }
  EXPECT_EQ(three_vertices, 20u);
  // And the 36 v-f + v-f, the 6 of them that keep the box's corner vertex (0,0,0), at the
  // corner's own vertex, on one wall while it leaves the other two included: every one of
  // the 183 (43 + 12 + 72 + 20 + 36).
  EXPECT_EQ(found.size(), 183u);
  EXPECT_EQ(found, derived);
  // The neighbour only a turn about a moving axis reaches (q = (1, −yz, y, z), y, z > 0: the
  // floor gets the edge at x = 1, wall x the vertex (0,1,0); contact/test_relax.cpp): its
  // edge is one compound turn, about the edge's direction y inside, the floor's normal outside.
  const int floor = face_with(corner, Vec3(0, 0, 1), 0), wall_x = face_with(corner, Vec3(1, 0, 0), 0);
  const Contact_formation moving({{T::e_f, ct::edge_between(box1, Vec3(1, 0, 0), Vec3(1, 1, 0)), floor},
                                  {T::v_f, ct::vertex_at(box1, Vec3(0, 1, 0)), wall_x}});
  ASSERT_TRUE(derived.count(moving));
  bool reached = false;
  for (auto e : boost::make_iterator_range(boost::edges(g))) {
    if (g[boost::target(e, g)].cf != moving) continue;
    reached = true;
    const Path_segment& seg = g[e].path.segments.front();
    EXPECT_FALSE(seg.inner_axis.is_zero());
    EXPECT_FALSE(seg.axis.is_zero());
  }
  EXPECT_TRUE(reached);
  EXPECT_LE(graph.stats.out_of_reach, graph.stats.not_found);
}

// A turn about the bisector (1, 1, 0) of the walls x and y: q = (1, ε, ε, 0) gives each wall
// one vertex (corner_face_pcs), but at first order the turn keeps the edge (0,0,0)–(0,1,0)
// level with wall x and (0,0,1)–(1,0,1) level with wall y ((ω × p)_x = ω_y p_z and
// (ω × p)_y = −ω_x p_z for ω ∥ (1, 1, 0)): which vertex of each stays is a second-order
// matter. relax finds it (family E), with a turn about a fixed axis parallel to (1, 1, 0);
// without the second-order check it does not.
TEST(Gcr, ATurnAboutABisectorWhoseTiesBreakAtSecondOrder) {
  const Polyhedron box1 = make(box(0, 0, 0, 1, 1, 1), "box"), corner = make(ct::corner_block(), "corner");
  const Contact_body A(box1), B(corner);
  const Relax_start start(A, B, Pose());
  const Rational e(1, 1000);
  const auto pc = corner_face_pcs(box1, corner, e, e, 0);
  const Contact_formation target(std::vector<Principal_contact>(pc.begin(), pc.end()));
  for (const auto& p : pc) ASSERT_EQ(p.type, Pc_type::v_f) << to_string(target);
  const Relax_result r = relax(start, target);
  ASSERT_EQ(r.status, Relax_status::found) << to_string(target) << ": " << r.reason;
  ASSERT_EQ(r.path.segments.size(), 1u);
  const Vec3& k = r.path.segments[0].axis;
  EXPECT_TRUE(r.path.segments[0].inner_axis.is_zero());
  EXPECT_TRUE(k.x == k.y && sgn(k.x) != 0 && sgn(k.z) == 0) << to_string(k);
  EXPECT_TRUE(certify(A, B, r.path).certified);
  EXPECT_EQ(detect(A, B, r.reached).cf, target);
  Relax_options first_order;
  first_order.second_order_turns = false;
  EXPECT_EQ(relax(start, target, first_order).status, Relax_status::not_found);
}

// The unreachable filter. The cube at t = (0, 1/2, 0) touches the corner's floor z = 0 and
// wall x = 0 (f-f twice, DOF 1: it slides along y; the rotation is fixed, rank 3). Its
// region keeps x ∈ [0, 1] for the cube, so the bottom face never reaches the floor's far
// edge x = 2 (from (2,0,0) to (2,2,0)): every hypothesis with f-e(bottom, that edge) is
// pruned_unreachable — with the wall contact kept or dropped (the transition starts in the
// region) — and never tried by a motion search; the near edge y = 2 is reachable (slide to
// y ∈ [1, 2]), alone or with the wall, and is not pruned so (with other PCs it may be).
TEST(Gcr, FixedRotationStatesPruneUnreachableElements) {
  const Polyhedron box1 = make(box(0, 0, 0, 1, 1, 1), "box"), corner = make(ct::corner_block(), "corner");
  const Contact_body A(box1), B(corner);
  Gcr_graph graph;
  Gcr_options opt;
  opt.max_depth = 1;
  grow_gcr(A, B, Pose(Quaternion(), Vec3(0, Rational(1, 2), 0)), graph, opt);
  ASSERT_EQ(graph.g[0].cf.size(), 2u);
  EXPECT_EQ(graph.g[0].dof, 1);
  const int bottom = ct::face_with(box1, Vec3(0, 0, -1), 0);
  const Principal_contact far_edge{Pc_type::f_e, bottom, ct::edge_between(corner, Vec3(2, 0, 0), Vec3(2, 2, 0))};
  const Principal_contact near_edge{Pc_type::f_e, bottom, ct::edge_between(corner, Vec3(0, 2, 0), Vec3(2, 2, 0))};
  std::size_t far = 0;
  for (const auto& r : graph.rejected) {
    if (r.cf.contains(far_edge)) {
      ++far;
      EXPECT_TRUE(r.reason == Rejection::pruned_unreachable || r.reason == Rejection::pruned_convexity)
          << to_string(r.cf) << ": " << to_string(r.reason);
    }
    bool near_only = r.cf.contains(near_edge);  // the near edge with the seed's PCs at most
    for (const auto& pc : r.cf.pcs()) near_only = near_only && (pc == near_edge || graph.g[0].cf.contains(pc));
    if (near_only) {
      EXPECT_NE(r.reason, Rejection::pruned_unreachable) << to_string(r.cf);
    }
  }
  EXPECT_GE(far, 2u);  // f-e alone and with the wall's f-f
  bool reached_near = false;  // slid to the floor's near end and tipped over its edge
  for (auto v : boost::make_iterator_range(boost::vertices(graph.g))) reached_near = reached_near || graph.g[v].cf.contains(near_edge);
  EXPECT_TRUE(reached_near);
  EXPECT_GT(graph.stats.pruned_unreachable, 0u);
  EXPECT_GT(graph.stats.element_lps, 0u);
}

// The kept-contact filter of turning regions proves only what the search cannot find. The
// cube turned about z by q = (2, 0, 0, 1) (cos θ = 3/5, sin θ = 4/5: its corners (0,0),
// (1,0), (0,1), (1,1) go to (0,0), (3/5,4/5), (−4/5,3/5), (−1/5,7/5)) and moved by
// t = (4/5, 1/2, 0) stands on the corner's floor z = 0 with its vertical edge through
// (0,1,·) on the wall x = 0 (at y = 11/10) and its lowest y at 1/2: f-f + e-f, DOF 2, its
// rotation turning about z. The hypotheses whose new PCs lie at heights that the floor's
// f-f or the wall's e-f keep apart (the walls' top edges at height 2 against the cube's
// [0, 1]; the cube's points more than their distance from the kept edge from the wall) are
// pruned; grown without the filter, the same graph results (states, poses, edges, paths)
// and each of those hypotheses is rejected by the search or a later filter.
TEST(Gcr, KeptContactHeightsPruneOnlyWhatTheSearchCannotFind) {
  const Polyhedron box1 = make(box(0, 0, 0, 1, 1, 1), "box"), corner = make(ct::corner_block(), "corner");
  const Contact_body A(box1), B(corner);
  const Pose seed(Quaternion(2, 0, 0, 1), Vec3(Rational(4, 5), Rational(1, 2), 0));
  Gcr_options opt;
  opt.max_depth = 1;
  Gcr_graph with, without;
  grow_gcr(A, B, seed, with, opt);
  opt.height_filter = false;
  grow_gcr(A, B, seed, without, opt);
  ASSERT_EQ(with.g[0].cf.size(), 2u);
  EXPECT_EQ(with.g[0].dof, 2);
  EXPECT_GT(with.stats.pruned_by_height, 0u);
  EXPECT_EQ(without.stats.pruned_by_height, 0u);
  // Each of those hypotheses went to the orientation filter or the search instead.
  EXPECT_EQ(with.stats.motion_searches + with.stats.pruned_orientation + with.stats.pruned_by_height,
            without.stats.motion_searches + without.stats.pruned_orientation);
  EXPECT_EQ(to_json(with)["nodes"], to_json(without)["nodes"]);
  EXPECT_EQ(to_json(with)["edges"], to_json(without)["edges"]);
  std::map<std::string, Rejection> off;
  for (const auto& r : without.rejected) off[to_string(r.cf)] = r.reason;
  std::size_t by_height = 0;
  for (const auto& r : with.rejected) {
    if (r.reason != Rejection::pruned_unreachable || r.why.find("the state's rotation") == 0) continue;
    ++by_height;
    ASSERT_TRUE(off.count(to_string(r.cf))) << to_string(r.cf);
    EXPECT_NE(off[to_string(r.cf)], Rejection::pruned_unreachable) << to_string(r.cf);  // no other filter took it
  }
  EXPECT_EQ(by_height, with.stats.pruned_by_height);
}

// The cube on its vertex (1,0,0) (a v-f state of the f-f graph) grows a GCR graph whose
// states all relax v-f; merging it into the f-f graph joins every shared state, so the merge
// has the CFs of the f-f graph — the same as growing the v-f seed into the f-f graph.
TEST(Gcr, MergingAndSequentialGrowthAgree) {
  Cube_table s;
  const Gcr_graph& big = cube_graph();
  State_id vf = 0;
  for (auto v : boost::make_iterator_range(boost::vertices(big.g)))
    if (big.g[v].cf.size() == 1 && big.g[v].cf.pcs()[0].type == Pc_type::v_f) {
      vf = v;
      break;
    }
  ASSERT_NE(vf, 0u);
  Gcr_graph small;
  grow_gcr(s.A, s.B, big.g[vf].pose, small);
  std::set<Contact_formation> small_cfs, big_cfs;
  for (auto v : boost::make_iterator_range(boost::vertices(small.g))) small_cfs.insert(small.g[v].cf);
  for (auto v : boost::make_iterator_range(boost::vertices(big.g))) big_cfs.insert(big.g[v].cf);
  for (const auto& cf : small_cfs) EXPECT_TRUE(big_cfs.count(cf)) << to_string(cf);
  Gcr_graph merged = big;
  const auto map = merge_graphs(s.A, s.B, merged, small);
  EXPECT_EQ(map[0], vf) << "the v-f seed joins the v-f state it was taken from";
  std::set<Contact_formation> merged_cfs;
  for (auto v : boost::make_iterator_range(boost::vertices(merged.g))) merged_cfs.insert(merged.g[v].cf);
  EXPECT_EQ(merged_cfs, big_cfs);
  // Every edge of the merge still runs between representative poses and certifies.
  std::size_t k = 0;
  for (auto e : boost::make_iterator_range(boost::edges(merged.g))) {
    EXPECT_EQ(segment_start_poses(merged.g[e].path).back(), merged.g[boost::target(e, merged.g)].pose);
    if (k++ % 25 == 0) {
      EXPECT_TRUE(certify(s.A, s.B, merged.g[e].path).certified);
    }
  }
  Gcr_graph sequential = big;
  grow_gcr(s.A, s.B, big.g[vf].pose, sequential);
  std::set<Contact_formation> seq_cfs;
  for (auto v : boost::make_iterator_range(boost::vertices(sequential.g))) seq_cfs.insert(sequential.g[v].cf);
  EXPECT_EQ(seq_cfs, merged_cfs);
  EXPECT_EQ(boost::num_vertices(sequential.g), boost::num_vertices(big.g)) << "the seed joins an expanded state";
}

TEST(Gcr, PlannedGlobalMotionCertifies) {
  Cube_table s;
  const Gcr_graph& graph = cube_graph();
  State_id free_state = 0, vv = 0;
  for (auto v : boost::make_iterator_range(boost::vertices(graph.g))) {
    if (graph.g[v].cf.empty()) free_state = v;
    if (!graph.g[v].cf.empty() && graph.g[v].cf.pcs()[0].type == Pc_type::v_v) vv = v;
  }
  // Lifting off: f-f down to free space; and from a v-v state back up to the flat seed
  // (edges traversed against their direction are making-contact motions).
  for (auto [from, to] : {std::pair<State_id, State_id>{0, free_state}, {vv, 0}}) {
    const Plan p = plan(s.A, s.B, graph, from, to);
    ASSERT_TRUE(p.found) << p.reason;
    EXPECT_TRUE(p.certified) << p.reason;
    EXPECT_EQ(p.states.front(), from);
    EXPECT_EQ(p.states.back(), to);
    EXPECT_EQ(p.path.start, graph.g[from].pose);
    EXPECT_EQ(segment_start_poses(p.path).back(), graph.g[to].pose);
  }
  EXPECT_THROW(plan(s.A, s.B, graph, 0, 100000), Input_error);
}

TEST(Gcr, ExportsAndBadInput) {
  Cube_table s;
  const Gcr_graph& graph = cube_graph();
  // JSON round trip.
  const nlohmann::json j = to_json(graph);
  EXPECT_EQ(j["format"], "cstate-graph/1");
  const Gcr_graph back = gcr_graph_from_json(j, "graph", &s.cube, &s.table);
  EXPECT_EQ(to_json(back).dump(), j.dump());
  // GraphML and DOT carry every state.
  const std::string gml = to_graphml(graph), dot = to_dot(graph);
  EXPECT_NE(gml.find("<graphml"), std::string::npos);
  EXPECT_NE(gml.find("attr.name=\"dof\""), std::string::npos);
  EXPECT_NE(dot.find("n" + std::to_string(boost::num_vertices(graph.g) - 1) + " ["), std::string::npos);
  // Bad input.
  EXPECT_THROW(
      {
        Gcr_graph g;
        grow_gcr(s.A, s.B, Pose(Quaternion(), Vec3(0, 0, 3)), g);
      },
      Input_error);
  auto other = j;
  other["format"] = "cstate-path/1";
  try {
    gcr_graph_from_json(other, "graph");
    FAIL();
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("cstate-graph/1"), std::string::npos) << e.what();
  }
  auto bad_id = j;
  bad_id["edges"][0]["to"] = 99999;
  try {
    gcr_graph_from_json(bad_id, "graph");
    FAIL();
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("no state 99999"), std::string::npos) << e.what();
  }
  // A graph of other models is refused when merged or grown.
  const Contact_body other_b(make(box(-6, -6, -1, 6, 6, 0), "table2"));
  Gcr_graph copy = back;
  EXPECT_THROW(grow_gcr(s.A, other_b, Pose(), copy), Input_error);
  EXPECT_THROW(merge_graphs(s.A, other_b, copy, back), Input_error);
}

// A seed of five f-f PCs (the plate of datasets/ seated over its post: the plate's bottom on
// the post's shoulder, the four walls of its hole on the post's four sides). Each f-f of
// these faces has at least 16 LCN PCs (the edges and vertices of either face), so the
// keep/drop/relax choices number at least 18⁵ ≈ 1.9 million, past lcn_cfs's limit of a
// million: the state is left unexpanded and counted, the growth ends normally (no error).
TEST(Gcr, ASeedWithTooManyHypothesesStaysUnexpanded) {
  const std::string dir = std::string(CSTATE_SOURCE_DIR) + "/datasets/models/";
  const Contact_body A(read_polyhedron(dir + "plate_with_hole.off")), B(read_polyhedron(dir + "post.off"));
  Gcr_graph graph;
  grow_gcr(A, B, parse_pose("q=1,0,0,0 t=-3/2,-3/2,0"), graph);
  ASSERT_EQ(boost::num_vertices(graph.g), 1u);
  EXPECT_EQ(graph.g[0].cf.size(), 5u);
  EXPECT_FALSE(graph.g[0].expanded);
  EXPECT_EQ(graph.stats.states_over_hypothesis_limit, 1u);
  EXPECT_NE(summary(graph).find("too many LCN CFs"), std::string::npos);
}

}  // namespace
}  // namespace cstate::test
