// surface_relation.cpp — the exact relation of two closed polyhedra from their boundary
// triangles, without convex pieces. Derivation: proofs/relation-surface.md.
//
// Primitives: every point of a body's boundary lies in exactly one open triangle, open
// triangle edge or input vertex of its triangulation; each primitive lies in the relative
// interior of one element (face, edge, vertex) of the Polyhedron, whose local cone (the body
// near the point, seen from it) depends on the element only: a face's half-space, an edge's
// wedge (convex: intersection, concave: union of the two face half-spaces), a vertex's cone
// over its triangle fan.
//
// Theorem (proofs/relation-surface.md). For closed bodies A, B (connected boundaries):
//  * if no boundary triangles meet, A and B are separated unless a vertex of one lies inside
//    the other (then penetrating) — decided by exact ray parity along a symbolically
//    perturbed ray;
//  * otherwise they are penetrating iff for some element pair (a, b) whose relative
//    interiors meet, of type (face, any), (any, face) or (edge, edge), the interiors of the
//    local cones meet; touching if not. (Vertex-vertex, vertex-edge and edge-vertex pairs
//    never need to be tested.)
// A proper crossing (an open triangle edge with endpoints strictly on both sides of an open
// triangle of the other body, through its interior) proves penetration at once.
//
// Exactness: the points of both bodies are integers over one common denominator per query
// (A's input points X / DA moved by R = M / den and t = T / Dt to V / (den DA Dt), then both
// sides over DB · den DA Dt); every decision is the sign of a polynomial in those integers,
// computed in 128-bit integers when every coordinate involved has at most 40 bits (the
// orientation determinant, the projected in-plane tests), else in GMP, with an interval
// filter (CGAL::Interval_nt) before the orientation determinant, the one predicate of the
// hot path. Broad phase: the kernel's Box_tree over each body's triangle boxes, A's boxes
// moved by interval arithmetic (enclosures). Once a contact is known, primitive pairs that
// cannot add a new element pair are not evaluated.
#include "cstate/kernel/internal/surface_relation.hpp"

#include "cstate/kernel/error.hpp"
#include "cstate/kernel/internal/box_tree.hpp"
#include "cstate/kernel/internal/int128.hpp"
#include "cstate/kernel/internal/integer_scaling.hpp"

#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/gmpxx.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <unordered_set>
#include <utility>
#include <vector>

namespace cstate::internal {

namespace {

using IV3 = std::array<Integer, 3>;
using Iv = CGAL::Interval_nt<false>;  // needs rounding towards +inf: surface_relation() sets it once
using IvV3 = std::array<Iv, 3>;

std::size_t ix(int i) { return static_cast<std::size_t>(i); }

// Case counters (surface_case_counts()).
struct Counters {
  std::atomic<std::uint64_t> proper_crossings{0}, face_face{0}, face_edge{0}, edge_edge{0}, ray_below{0},
      flat_triangle{0}, flat_ray{0}, projection{0}, containment{0};
};
Counters& counters() {
  static Counters c;
  return c;
}
void bump(std::atomic<std::uint64_t>& c) { c.fetch_add(1, std::memory_order_relaxed); }

IV3 sub(const IV3& a, const IV3& b) { return {Integer(a[0] - b[0]), Integer(a[1] - b[1]), Integer(a[2] - b[2])}; }
IV3 neg(const IV3& a) { return {Integer(-a[0]), Integer(-a[1]), Integer(-a[2])}; }
IV3 cross(const IV3& a, const IV3& b) {
  return {Integer(a[1] * b[2] - a[2] * b[1]), Integer(a[2] * b[0] - a[0] * b[2]), Integer(a[0] * b[1] - a[1] * b[0])};
}
Integer dot(const IV3& a, const IV3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
bool is_zero(const IV3& a) { return sgn(a[0]) == 0 && sgn(a[1]) == 0 && sgn(a[2]) == 0; }
int sdot(const IV3& a, const IV3& b) { return sgn(dot(a, b)); }
// det(u, v, w) = u · (v × w).
int sdet(const IV3& u, const IV3& v, const IV3& w) { return sgn(dot(u, cross(v, w))); }

Iv to_iv(const Integer& z) { return Iv(CGAL::to_interval(z)); }

// A point over the query's common denominator, exactly, as an enclosing interval, and in
// 64 bits when every coordinate has at most kSmallBits bits.
constexpr std::size_t kSmallBits = 40;
struct Pt {
  IV3 z;
  IvV3 i;
  bool small = false;
  std::array<std::int64_t, 3> s{};
};
void set_pt(Pt& p, IV3 z) {
  p.z = std::move(z);
  p.small = true;
  for (std::size_t k = 0; k < 3; ++k) {
    p.i[k] = to_iv(p.z[k]);
    p.small = p.small && mpz_sizeinbase(p.z[k].get_mpz_t(), 2) <= kSmallBits;
    if (p.small) p.s[k] = p.z[k].get_si();
  }
}
bool same(const Pt& a, const Pt& b) { return a.z == b.z; }

// Orientation of s against the plane through p, q, r: sign of det(q − p, r − p, s − p).
// Interval filter, exact fallback.
int orient3(const Pt& p, const Pt& q, const Pt& r, const Pt& s) {
  {
    const IvV3 u{q.i[0] - p.i[0], q.i[1] - p.i[1], q.i[2] - p.i[2]};
    const IvV3 v{r.i[0] - p.i[0], r.i[1] - p.i[1], r.i[2] - p.i[2]};
    const IvV3 w{s.i[0] - p.i[0], s.i[1] - p.i[1], s.i[2] - p.i[2]};
    const Iv d = u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
    if (d.inf() > 0) return 1;
    if (d.sup() < 0) return -1;
  }
  if (p.small && q.small && r.small && s.small) {
    // Exact in 128 bits: differences < 2^41, each of the six products < 2^123, their sum < 2^126.
    using L = int128_t;
    const L u0 = L(q.s[0]) - p.s[0], u1 = L(q.s[1]) - p.s[1], u2 = L(q.s[2]) - p.s[2];
    const L v0 = L(r.s[0]) - p.s[0], v1 = L(r.s[1]) - p.s[1], v2 = L(r.s[2]) - p.s[2];
    const L w0 = L(s.s[0]) - p.s[0], w1 = L(s.s[1]) - p.s[1], w2 = L(s.s[2]) - p.s[2];
    const L d = u0 * (v1 * w2 - v2 * w1) + u1 * (v2 * w0 - v0 * w2) + u2 * (v0 * w1 - v1 * w0);
    return d > 0 ? 1 : d < 0 ? -1 : 0;
  }
  // GMP, without allocation per call.
  thread_local IV3 u, v, w;
  thread_local Integer t1, d;
  for (std::size_t k = 0; k < 3; ++k) {
    mpz_sub(u[k].get_mpz_t(), q.z[k].get_mpz_t(), p.z[k].get_mpz_t());
    mpz_sub(v[k].get_mpz_t(), r.z[k].get_mpz_t(), p.z[k].get_mpz_t());
    mpz_sub(w[k].get_mpz_t(), s.z[k].get_mpz_t(), p.z[k].get_mpz_t());
  }
  mpz_set_ui(d.get_mpz_t(), 0);
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t a = (k + 1) % 3, b = (k + 2) % 3;
    mpz_mul(t1.get_mpz_t(), v[a].get_mpz_t(), w[b].get_mpz_t());
    mpz_submul(t1.get_mpz_t(), v[b].get_mpz_t(), w[a].get_mpz_t());
    mpz_addmul(d.get_mpz_t(), u[k].get_mpz_t(), t1.get_mpz_t());
  }
  return sgn(d);
}

// Orientation of (a, b, c) in a plane with normal n that holds all three points: sign of
// n · ((b − a) × (c − a)). As (b − a) × (c − a) = λ n for coplanar points, this is
// sign(n_k) · sign(((b − a) × (c − a))_k) for any k with n_k ≠ 0: a 2-D orientation in the
// coordinates other than k (in 128 bits for small points).
int orient_in(const IV3& n, const Pt& a, const Pt& b, const Pt& c) {
  std::size_t k = 0;
  while (k < 3 && sgn(n[k]) == 0) ++k;
  if (k == 3) throw Internal_error("surface relation: zero plane normal");
  const std::size_t x = (k + 1) % 3, y = (k + 2) % 3;
  int s;
  if (a.small && b.small && c.small) {
    using L = int128_t;
    const L d = (L(b.s[x]) - a.s[x]) * (L(c.s[y]) - a.s[y]) - (L(b.s[y]) - a.s[y]) * (L(c.s[x]) - a.s[x]);
    s = d > 0 ? 1 : d < 0 ? -1 : 0;
  } else {
    s = sgn(Integer((b.z[x] - a.z[x]) * (c.z[y] - a.z[y]) - (b.z[y] - a.z[y]) * (c.z[x] - a.z[x])));
  }
  return s * sgn(n[k]);
}

}  // namespace

// ---- per-body data ----------------------------------------------------------------------

struct Surface {
  Integer den;                           // lcm of the input points' denominators
  std::vector<IV3> pts;                  // input points · den
  std::vector<std::array<int, 3>> tris;  // input triangles, CCW seen from outside
  std::vector<int> tri_face;             // the element face of each triangle
  Box_tree tree;                         // over the triangle boxes (outward rounded)
  std::vector<Element_ref> point_elem;   // the element whose relative interior holds each input point
  std::vector<std::pair<std::uint64_t, int>> seg_edge;  // triangle edge (i < j) on an element edge, sorted
  std::vector<int> vt_begin, vt;         // triangles around each input point (CSR)
  std::vector<int> point_vertex;         // vertex id of an input point, or −1

  static std::uint64_t key(int i, int j) {
    if (i > j) std::swap(i, j);
    return (static_cast<std::uint64_t>(i) << 32) | static_cast<std::uint32_t>(j);
  }
  // The element holding the open triangle edge (i, j) of triangle t.
  Element_ref segment_element(int t, int i, int j) const {
    const std::uint64_t k = key(i, j);
    auto it = std::lower_bound(seg_edge.begin(), seg_edge.end(), std::make_pair(k, -1));
    if (it != seg_edge.end() && it->first == k) return {Element_kind::edge, it->second};
    return {Element_kind::face, tri_face[ix(t)]};
  }
};

std::shared_ptr<const Surface> make_surface(const Polyhedron& p) {
  auto s = std::make_shared<Surface>();
  const auto& pts = p.input_points();
  s->den = lcm_of_denominators(pts);
  s->pts.reserve(pts.size());
  for (const Vec3& x : pts) s->pts.push_back(scaled_to_integer(x, s->den));
  s->tris = p.triangles();
  s->tri_face.resize(s->tris.size());
  for (std::size_t t = 0; t < s->tris.size(); ++t)
    s->tri_face[t] = p.input_face_to_face()[ix(p.triangle_input_face()[t])];
  // Triangle boxes from the exact coordinates' enclosing intervals.
  std::vector<std::array<std::pair<double, double>, 3>> piv(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (int k = 0; k < 3; ++k) piv[i][ix(k)] = CGAL::to_interval(pts[i][k]);
  std::vector<Box3> boxes(s->tris.size());
  for (std::size_t t = 0; t < s->tris.size(); ++t) {
    Box3& b = boxes[t];
    for (std::size_t k = 0; k < 3; ++k) {
      b.lo[k] = piv[ix(s->tris[t][0])][k].first;
      b.hi[k] = piv[ix(s->tris[t][0])][k].second;
      for (int c = 1; c < 3; ++c) {
        b.lo[k] = std::min(b.lo[k], piv[ix(s->tris[t][ix(c)])][k].first);
        b.hi[k] = std::max(b.hi[k], piv[ix(s->tris[t][ix(c)])][k].second);
      }
    }
  }
  s->tree = Box_tree(std::move(boxes), 4);
  // Elements of the primitives.
  s->point_vertex.assign(pts.size(), -1);
  s->point_elem.assign(pts.size(), Element_ref{Element_kind::face, -1});
  for (std::size_t v = 0; v < p.vertices().size(); ++v) {
    const int in = p.vertices()[v].input_index;
    s->point_vertex[ix(in)] = static_cast<int>(v);
    s->point_elem[ix(in)] = {Element_kind::vertex, static_cast<int>(v)};
  }
  for (std::size_t e = 0; e < p.edges().size(); ++e) {
    const auto& chain = p.edges()[e].input_chain;
    for (std::size_t k = 0; k + 1 < chain.size(); ++k)
      s->seg_edge.emplace_back(Surface::key(chain[k], chain[k + 1]), static_cast<int>(e));
    for (std::size_t k = 1; k + 1 < chain.size(); ++k) s->point_elem[ix(chain[k])] = {Element_kind::edge, static_cast<int>(e)};
  }
  std::sort(s->seg_edge.begin(), s->seg_edge.end());
  std::vector<int> count(pts.size() + 1, 0);
  for (const auto& t : s->tris)
    for (int c : t) ++count[ix(c) + 1];
  for (std::size_t i = 0; i < pts.size(); ++i) count[i + 1] += count[i];
  s->vt_begin = count;
  s->vt.resize(s->tris.size() * 3);
  for (std::size_t t = 0; t < s->tris.size(); ++t)
    for (int c : s->tris[t]) s->vt[ix(count[ix(c)]++)] = static_cast<int>(t);
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (s->point_elem[i].index < 0) s->point_elem[i] = {Element_kind::face, s->tri_face[ix(s->vt[ix(s->vt_begin[i])])]};
  return s;
}

namespace {

// ---- the query frame --------------------------------------------------------------------

// The pose over integers: A's point X / DA goes to (Dt M X + den DA T) / (den DA Dt). Both
// bodies' points are then scaled to the common denominator DB · den DA Dt.
struct Frame {
  std::array<IV3, 3> m;
  Integer den;
  std::array<Iv, 9> r;  // R = M / den as intervals (box moves)
  IvV3 t;
  Integer a_mul;        // Dt · DB: multiplies (M X)
  IV3 a_add;            // den DA T DB
  Integer b_mul;        // den DA Dt: multiplies Y
  IV3 rotate(const IV3& v) const { return {dot(m[0], v), dot(m[1], v), dot(m[2], v)}; }
};

Frame make_frame(const Pose& pose, const Surface& a, const Surface& b) {
  Frame f;
  const Rotation_matrix& R = pose.matrix();
  f.den = R.den;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) f.m[i][j] = R.m[i][j];
  const Vec3& t = pose.translation();
  const Integer dt = lcm_of_denominators(t);
  const IV3 T = scaled_to_integer(t, dt);
  f.a_mul = dt * b.den;
  for (std::size_t i = 0; i < 3; ++i) f.a_add[i] = f.den * a.den * T[i] * b.den;
  f.b_mul = f.den * a.den * dt;
  const Iv d = to_iv(f.den);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) f.r[3 * i + j] = to_iv(f.m[i][j]) / d;
    f.t[i] = Iv(CGAL::to_interval(t[static_cast<int>(i)]));
  }
  return f;
}

// The moved box of a box of A (an enclosure of the moved box's points).
Box3 move_box(const Frame& f, const Box3& b) {
  Box3 out;
  IvV3 c, h;
  for (std::size_t k = 0; k < 3; ++k) {
    const Iv lo(b.lo[k]), hi(b.hi[k]);
    c[k] = (lo + hi) / 2;
    h[k] = (hi - lo) / 2;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    Iv ci = f.t[i], hi = Iv(0);
    for (std::size_t j = 0; j < 3; ++j) {
      ci += f.r[3 * i + j] * c[j];
      hi += CGAL::abs(f.r[3 * i + j]) * h[j];
    }
    out.lo[i] = (ci - hi).inf();
    out.hi[i] = (ci + hi).sup();
  }
  return out;
}

// Lazily computed per-query values, reset by an epoch stamp (no O(n) clearing per query).
template <class T>
struct Lazy {
  std::vector<T> value;
  std::vector<std::uint32_t> stamp;
  std::uint32_t epoch = 0;
  void reset(std::size_t n) {
    if (value.size() < n) {
      value.resize(n);
      stamp.resize(n, 0);
    }
    if (++epoch == 0) {  // wrapped: clear once
      std::fill(stamp.begin(), stamp.end(), 0);
      epoch = 1;
    }
  }
  template <class F>
  const T& get(int i, F&& make) {
    if (stamp[ix(i)] != epoch) {
      make(value[ix(i)]);
      stamp[ix(i)] = epoch;
    }
    return value[ix(i)];
  }
};

struct Scratch {
  Lazy<Pt> pa, pb;
  Lazy<Box3> node_a, tri_a;
  std::vector<std::pair<int, int>> stack;
  std::unordered_set<std::uint64_t> seen;
};

// One body in the query: its points in the common frame and its elements' cone data.
struct Side {
  const Polyhedron& poly;
  const Surface& s;
  const Frame& f;
  bool moved;  // A
  Lazy<Pt>& cache;

  const Pt& point(int i) {
    return cache.get(i, [&](Pt& p) {
      const IV3& x = s.pts[ix(i)];
      if (moved) {
        const IV3 mx = f.rotate(x);
        set_pt(p, {Integer(f.a_mul * mx[0] + f.a_add[0]), Integer(f.a_mul * mx[1] + f.a_add[1]),
                   Integer(f.a_mul * mx[2] + f.a_add[2])});
      } else {
        set_pt(p, {Integer(f.b_mul * x[0]), Integer(f.b_mul * x[1]), Integer(f.b_mul * x[2])});
      }
    });
  }
  // A direction of this body's frame in the common frame (a positive multiple).
  IV3 dir(const IV3& v) const { return moved ? f.rotate(v) : v; }
  IV3 face_normal(int face) const {
    const Vec3& n = poly.face(face).normal;  // coprime integers
    return dir(IV3{n.x.get_num(), n.y.get_num(), n.z.get_num()});
  }
  // The rays of a vertex's triangle fan, in cyclic order CCW about the outward normals
  // (consecutive rays span one triangle of the fan).
  std::vector<IV3> fan(int vertex) const {
    const int c = poly.vertex(vertex).input_index;
    std::vector<std::pair<int, int>> link;  // (a, b) of each triangle (c, a, b)
    for (int k = s.vt_begin[ix(c)]; k < s.vt_begin[ix(c) + 1]; ++k) {
      const auto& t = s.tris[ix(s.vt[ix(k)])];
      const int r = t[0] == c ? 0 : t[1] == c ? 1 : 2;
      link.emplace_back(t[ix((r + 1) % 3)], t[ix((r + 2) % 3)]);
    }
    std::vector<IV3> rays;
    int cur = link[0].first;
    for (std::size_t n = 0; n < link.size(); ++n) {
      rays.push_back(dir(sub(s.pts[ix(cur)], s.pts[ix(c)])));
      auto it = std::find_if(link.begin(), link.end(), [&](const auto& l) { return l.first == cur; });
      if (it == link.end()) throw Internal_error("surface relation: open vertex fan");
      cur = it->second;
    }
    if (cur != link[0].first) throw Internal_error("surface relation: vertex fan is not one cycle");
    return rays;
  }
};

// ---- local cones ------------------------------------------------------------------------

// x ∈ cone(p, q) for x in the plane of p and q (p, q independent).
bool in_sector(const IV3& x, const IV3& p, const IV3& q) {
  const IV3 pq = cross(p, q);
  return sdot(cross(p, x), pq) >= 0 && sdot(cross(x, q), pq) >= 0;
}
// The 2-D cones cone(p1, p2) and cone(q1, q2) share a nonzero vector.
bool sectors_share(const IV3& p1, const IV3& p2, const IV3& q1, const IV3& q2) {
  const IV3 P = cross(p1, p2), Q = cross(q1, q2);
  const IV3 s = cross(P, Q);
  if (!is_zero(s)) {
    const IV3 ms = neg(s);
    return (in_sector(s, p1, p2) && in_sector(s, q1, q2)) || (in_sector(ms, p1, p2) && in_sector(ms, q1, q2));
  }
  return in_sector(p1, q1, q2) || in_sector(p2, q1, q2) || in_sector(q1, p1, p2) || in_sector(q2, p1, p2);
}
// A cone given by the polar generators: a face {n·x ≤ 0} (one normal), a convex edge
// {n1·x ≤ 0} ∩ {n2·x ≤ 0}, a concave edge {n1·x ≤ 0} ∪ {n2·x ≤ 0}, or a vertex (fan).
struct Cone {
  Element_kind kind;
  bool convex = true;
  IV3 n1, n2;
  std::vector<IV3> rays;
};

// Half-spaces {n·x ≤ 0} and {m·x ≤ 0}: interiors meet unless m is a negative multiple of n.
bool overlap_hh(const IV3& n, const IV3& m) { return !(is_zero(cross(n, m)) && sgn(dot(n, m)) < 0); }
// Half-space {n·x ≤ 0} and a convex wedge with polar cone(m1, m2): interiors are disjoint
// iff −n ∈ cone(m1, m2).
bool overlap_hw(const IV3& n, const IV3& m1, const IV3& m2) {
  const IV3 mn = neg(n);
  return !(sgn(dot(mn, cross(m1, m2))) == 0 && in_sector(mn, m1, m2));
}
// Half-space {n·x ≤ 0} against the cone of a vertex with fan rays e (proofs/relation-surface.md).
bool overlap_hk(const IV3& n, const std::vector<IV3>& e) {
  const std::size_t k = e.size();
  std::vector<int> s(k);
  for (std::size_t i = 0; i < k; ++i) {
    s[i] = sdot(n, e[i]);
    if (s[i] < 0) {  // a boundary ray strictly inside the open half-space
      bump(counters().ray_below);
      return true;
    }
  }
  for (std::size_t i = 0; i < k; ++i)  // a fan triangle in the plane: its outward normal decides
    if (s[i] == 0 && s[(i + 1) % k] == 0) {
      bump(counters().flat_triangle);
      return sdot(cross(e[i], e[(i + 1) % k]), n) > 0;
    }
  for (std::size_t j = 0; j < k; ++j)  // an isolated ray in the plane: the local turn decides
    if (s[j] == 0) {
      const int d = sdet(e[j], e[(j + k - 1) % k], e[(j + 1) % k]);
      if (d == 0) throw Internal_error("surface relation: degenerate vertex fan");
      bump(counters().flat_ray);
      return d < 0;
    }
  // Every ray strictly above: the orientation of the central projection of the link onto
  // n·x = 1 decides (positive: the cone contains the lower half-space).
  Rational area = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = (i + 1) % k;
    area += Rational(dot(n, cross(e[i], e[j]))) / Rational(dot(n, e[i]) * dot(n, e[j]));
  }
  if (sgn(area) == 0) throw Internal_error("surface relation: degenerate vertex link");
  bump(counters().projection);
  return sgn(area) > 0;
}

bool cones_overlap(const Cone& a, const Cone& b);
bool overlap_with_halfspace(const IV3& n, const Cone& c) {
  switch (c.kind) {
    case Element_kind::face: return overlap_hh(n, c.n1);
    case Element_kind::edge:
      if (c.convex) return overlap_hw(n, c.n1, c.n2);
      return overlap_hh(n, c.n1) || overlap_hh(n, c.n2);
    case Element_kind::vertex: return overlap_hk(n, c.rays);
  }
  return true;
}
// Interiors of two cones with a common apex meet. Only the pair types of the theorem:
// a face with anything, or two edges.
bool cones_overlap(const Cone& a, const Cone& b) {
  auto count = [](const Cone& x, const Cone& y) {
    if (x.kind == Element_kind::face && y.kind == Element_kind::face) bump(counters().face_face);
    else if (x.kind == Element_kind::edge && y.kind == Element_kind::edge) bump(counters().edge_edge);
    else if (x.kind != Element_kind::vertex && y.kind != Element_kind::vertex) bump(counters().face_edge);
  };
  count(a, b);
  if (a.kind == Element_kind::face) return overlap_with_halfspace(a.n1, b);
  if (b.kind == Element_kind::face) return overlap_with_halfspace(b.n1, a);
  if (a.kind == Element_kind::edge && b.kind == Element_kind::edge) {
    if (!a.convex) return overlap_with_halfspace(a.n1, b) || overlap_with_halfspace(a.n2, b);
    if (!b.convex) return overlap_with_halfspace(b.n1, a) || overlap_with_halfspace(b.n2, a);
    // Convex wedges: interiors disjoint iff cone(n1, n2) ∩ −cone(m1, m2) ≠ {0}.
    return !sectors_share(a.n1, a.n2, neg(b.n1), neg(b.n2));
  }
  throw Internal_error("surface relation: cone test of a pair type the theorem does not need");
}

Cone cone_of(const Side& side, const Element_ref& r) {
  Cone c;
  c.kind = r.kind;
  switch (r.kind) {
    case Element_kind::face: c.n1 = side.face_normal(r.index); break;
    case Element_kind::edge: {
      const Edge& e = side.poly.edge(r.index);
      c.convex = e.convex;
      c.n1 = side.face_normal(e.face_left);
      c.n2 = side.face_normal(e.face_right);
      break;
    }
    case Element_kind::vertex: c.rays = side.fan(r.index); break;
  }
  return c;
}

// ---- primitive pairs of two triangles -----------------------------------------------------

// p on the open segment (a, b).
bool point_in_open_segment(const Pt& p, const Pt& a, const Pt& b) {
  const IV3 u = sub(b.z, a.z), w = sub(p.z, a.z);
  if (!is_zero(cross(u, w))) return false;
  return sgn(dot(w, u)) > 0 && sgn(dot(sub(p.z, b.z), neg(u))) > 0;
}
// p (already known to lie in the plane) in the open triangle (a, b, c) with normal n.
bool point_in_open_triangle(const IV3& n, const Pt& p, const Pt& a, const Pt& b, const Pt& c) {
  return orient_in(n, a, b, p) > 0 && orient_in(n, b, c, p) > 0 && orient_in(n, c, a, p) > 0;
}
// Open segments (a, b), (c, d) meet.
bool open_segments_meet(const Pt& a, const Pt& b, const Pt& c, const Pt& d) {
  if (orient3(a, b, c, d) != 0) return false;
  const IV3 u = sub(b.z, a.z), v = sub(d.z, c.z);
  const IV3 n = cross(u, v);
  if (!is_zero(n)) {  // coplanar, not parallel: a proper crossing of the open segments
    const int s1 = orient_in(n, a, b, c), s2 = orient_in(n, a, b, d);
    const int s3 = orient_in(n, c, d, a), s4 = orient_in(n, c, d, b);
    return s1 * s2 < 0 && s3 * s4 < 0;
  }
  if (!is_zero(cross(u, sub(c.z, a.z)))) return false;  // parallel, different lines
  const Integer tb = dot(u, u), tc = dot(u, sub(c.z, a.z)), td = dot(u, sub(d.z, a.z));
  const Integer lo = std::max(Integer(0), std::min(tc, td)), hi = std::min(tb, std::max(tc, td));
  return lo < hi;
}
// Weak separating-axis test in a plane with normal n between two convex point sets, one of
// them 2-dimensional; axes: the in-plane normals of the given edges. true iff the relative
// interiors meet. Decided in the projection that drops a coordinate k with n_k ≠ 0 (an
// affine bijection of the plane, which keeps relative interiors and their intersection),
// in 128 bits when every point is small.
bool coplanar_interiors_meet(const IV3& n, const std::vector<const Pt*>& x, const std::vector<const Pt*>& y,
                             const std::vector<std::pair<const Pt*, const Pt*>>& edges) {
  std::size_t k = 0;
  while (k < 3 && sgn(n[k]) == 0) ++k;
  if (k == 3) throw Internal_error("surface relation: zero plane normal");
  const std::size_t cx = (k + 1) % 3, cy = (k + 2) % 3;
  bool small = true;
  for (const Pt* p : x) small = small && p->small;
  for (const Pt* p : y) small = small && p->small;
  for (const auto& e : edges) small = small && e.first->small && e.second->small;
  auto separated_on = [&](auto conv, const auto& ux, const auto& uy) {
    // axis (−uy, ux): the in-plane normal of an edge with direction (ux, uy)
    using T = std::decay_t<decltype(conv(*x[0], cx))>;
    auto range = [&](const std::vector<const Pt*>& ps, T& lo, T& hi) {
      for (std::size_t i = 0; i < ps.size(); ++i) {
        T d = ux * conv(*ps[i], cy) - uy * conv(*ps[i], cx);
        if (i == 0 || d < lo) lo = d;
        if (i == 0 || d > hi) hi = d;
      }
    };
    T xl{}, xh{}, yl{}, yh{};  // both point sets are nonempty: set by range()
    range(x, xl, xh);
    range(y, yl, yh);
    return xh <= yl || yh <= xl;
  };
  for (const auto& [u, v] : edges) {
    if (small) {
      using L = int128_t;
      auto conv = [](const Pt& p, std::size_t c) { return L(p.s[c]); };
      const L ux = L(v->s[cx]) - u->s[cx], uy = L(v->s[cy]) - u->s[cy];
      if (ux == 0 && uy == 0) continue;
      if (separated_on(conv, ux, uy)) return false;
    } else {
      auto conv = [](const Pt& p, std::size_t c) -> Integer { return p.z[c]; };
      const Integer ux = v->z[cx] - u->z[cx], uy = v->z[cy] - u->z[cy];
      if (sgn(ux) == 0 && sgn(uy) == 0) continue;
      if (separated_on(conv, ux, uy)) return false;
    }
  }
  return true;
}

struct Tri {
  const Pt* p[3];
  int o[3];  // side of each vertex against the other triangle's plane
  // Normal (p1 − p0) × (p2 − p0), computed on first use.
  const IV3& n() const {
    if (!has_n) {
      n_ = cross(sub(p[1]->z, p[0]->z), sub(p[2]->z, p[0]->z));
      has_n = true;
    }
    return n_;
  }
  mutable IV3 n_;
  mutable bool has_n = false;
};

// The enclosing box of the points with indices `which` (bits 0..2) of a triangle.
Box3 prim_box(const Tri& t, int which) {
  Box3 b;
  bool first = true;
  for (int v = 0; v < 3; ++v) {
    if (!(which & (1 << v))) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      const double lo = t.p[v]->i[k].inf(), hi = t.p[v]->i[k].sup();
      b.lo[k] = first ? lo : std::min(b.lo[k], lo);
      b.hi[k] = first ? hi : std::max(b.hi[k], hi);
    }
    first = false;
  }
  return b;
}

// Open segment (a, b) (sides oa, ob against the plane of tri) meets the open triangle.
bool open_segment_meets_open_triangle(const Pt& a, const Pt& b, int oa, int ob, const Tri& t) {
  if (oa * ob < 0) {
    const int s0 = orient3(a, b, *t.p[0], *t.p[1]), s1 = orient3(a, b, *t.p[1], *t.p[2]), s2 = orient3(a, b, *t.p[2], *t.p[0]);
    return s0 != 0 && s0 == s1 && s1 == s2;
  }
  if (oa != 0 || ob != 0) return false;
  const std::vector<const Pt*> seg{&a, &b}, tri{t.p[0], t.p[1], t.p[2]};
  return coplanar_interiors_meet(t.n(), seg, tri, {{&a, &b}, {t.p[0], t.p[1]}, {t.p[1], t.p[2]}, {t.p[2], t.p[0]}});
}

// The interval P ∩ L along L = plane(P) ∩ plane(Q) for a triangle strictly straddling the
// other's plane: parameters ℓ · x of its two crossing points (exact rationals).
std::pair<Rational, Rational> crossing_interval(const Tri& t, const Tri& other, const IV3& l) {
  std::vector<Rational> ps;
  const IV3& q0 = other.p[0]->z;
  for (int i = 0; i < 3; ++i) {
    const Pt& a = *t.p[i];
    const Pt& b = *t.p[(i + 1) % 3];
    if (t.o[i] == 0) ps.emplace_back(dot(l, a.z));
    if (t.o[i] * t.o[(i + 1) % 3] < 0) {
      const Integer da = dot(other.n(), sub(a.z, q0)), db = dot(other.n(), sub(b.z, q0));
      // x = (da b − db a) / (da − db)
      ps.push_back(Rational(da * dot(l, b.z) - db * dot(l, a.z)) / Rational(da - db));
    }
  }
  if (ps.size() != 2) throw Internal_error("surface relation: a straddling triangle does not cross the plane twice");
  if (ps[1] < ps[0]) std::swap(ps[0], ps[1]);
  return {ps[0], ps[1]};
}

bool open_triangles_meet(const Tri& P, const Tri& Q) {
  const bool coplanar = P.o[0] == 0 && P.o[1] == 0 && P.o[2] == 0;
  if (coplanar) {
    const std::vector<const Pt*> x{P.p[0], P.p[1], P.p[2]}, y{Q.p[0], Q.p[1], Q.p[2]};
    std::vector<std::pair<const Pt*, const Pt*>> edges;
    for (int i = 0; i < 3; ++i) {
      edges.emplace_back(P.p[i], P.p[(i + 1) % 3]);
      edges.emplace_back(Q.p[i], Q.p[(i + 1) % 3]);
    }
    return coplanar_interiors_meet(P.n(), x, y, edges);
  }
  auto straddles = [](const Tri& t) {
    bool pos = false, negv = false;
    for (int s : t.o) {
      pos = pos || s > 0;
      negv = negv || s < 0;
    }
    return pos && negv;
  };
  if (!straddles(P) || !straddles(Q)) return false;
  const IV3 l = cross(P.n(), Q.n());
  const auto ip = crossing_interval(P, Q, l);
  const auto iq = crossing_interval(Q, P, l);
  return std::max(ip.first, iq.first) < std::min(ip.second, iq.second);
}

// Whether the element pair type is one the theorem needs.
bool needed(const Element_ref& a, const Element_ref& b) {
  return a.kind == Element_kind::face || b.kind == Element_kind::face ||
         (a.kind == Element_kind::edge && b.kind == Element_kind::edge);
}

struct Query {
  Side A, B;
  Scratch& sc;
  bool contact = false;

  // Records that relint a ∩ relint b ≠ ∅; true when it proves penetration.
  static std::uint64_t key(const Element_ref& a, const Element_ref& b) {
    return (static_cast<std::uint64_t>(static_cast<unsigned>(a.kind)) << 62) |
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a.index)) << 32) |
           (static_cast<std::uint64_t>(static_cast<unsigned>(b.kind)) << 30) |
           static_cast<std::uint64_t>(static_cast<std::uint32_t>(b.index));
  }
  bool record(const Element_ref& a, const Element_ref& b) {
    contact = true;
    if (!needed(a, b)) return false;
    if (!sc.seen.insert(key(a, b)).second) return false;
    return cones_overlap(cone_of(A, a), cone_of(B, b));
  }
  // Whether finding that a primitive pair of elements (a, b) meets can change the answer:
  // while no contact is known, any pair can; after that only a needed element pair not
  // tested yet (so the many triangle pairs of one large face contact cost a lookup each).
  bool useful(const Element_ref& a, const Element_ref& b) const {
    return !contact || (needed(a, b) && sc.seen.count(key(a, b)) == 0);
  }

  // Triangle ta of A (moved) against tb of B: records what meets; true iff it proves
  // penetration.
  bool pair(int ta, int tb) {
    const auto& ia = A.s.tris[ix(ta)];
    const auto& ib = B.s.tris[ix(tb)];
    Tri P{{&A.point(ia[0]), &A.point(ia[1]), &A.point(ia[2])}, {0, 0, 0}, {}, false};
    Tri Q{{&B.point(ib[0]), &B.point(ib[1]), &B.point(ib[2])}, {0, 0, 0}, {}, false};
    for (int i = 0; i < 3; ++i) P.o[i] = orient3(*Q.p[0], *Q.p[1], *Q.p[2], *P.p[i]);
    if (P.o[0] == P.o[1] && P.o[1] == P.o[2] && P.o[0] != 0) return false;
    for (int i = 0; i < 3; ++i) Q.o[i] = orient3(*P.p[0], *P.p[1], *P.p[2], *Q.p[i]);
    if (Q.o[0] == Q.o[1] && Q.o[1] == Q.o[2] && Q.o[0] != 0) return false;
    // Proper crossing: an open edge strictly through the other open triangle.
    auto pierces = [](const Tri& e, const Tri& t) {
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        if (e.o[i] * e.o[j] >= 0) continue;
        const int s0 = orient3(*e.p[i], *e.p[j], *t.p[0], *t.p[1]);
        const int s1 = orient3(*e.p[i], *e.p[j], *t.p[1], *t.p[2]);
        const int s2 = orient3(*e.p[i], *e.p[j], *t.p[2], *t.p[0]);
        if (s0 != 0 && s0 == s1 && s1 == s2) return true;
      }
      return false;
    };
    if (pierces(P, Q) || pierces(Q, P)) {
      bump(counters().proper_crossings);
      return true;
    }
    // Every primitive pair: 3 vertices, 3 open edges and the open triangle of each.
    Element_ref ea[7], eb[7];
    for (int i = 0; i < 3; ++i) {
      ea[i] = A.s.point_elem[ix(ia[ix(i)])];
      eb[i] = B.s.point_elem[ix(ib[ix(i)])];
      ea[3 + i] = A.s.segment_element(ta, ia[ix(i)], ia[ix((i + 1) % 3)]);
      eb[3 + i] = B.s.segment_element(tb, ib[ix(i)], ib[ix((i + 1) % 3)]);
    }
    ea[6] = {Element_kind::face, A.s.tri_face[ix(ta)]};
    eb[6] = {Element_kind::face, B.s.tri_face[ix(tb)]};
    if (contact) {  // nothing new can come from this pair: skip its exact tests
      bool any = false;
      for (int a = 0; a < 7 && !any; ++a)
        for (int b = 0; b < 7 && !any; ++b) any = useful(ea[a], eb[b]);
      if (!any) return false;
    }
    // The enclosing boxes of the primitives (vertex i: {i}; edge i: {i, i+1}; triangle: all):
    // primitives whose boxes are disjoint do not meet.
    Box3 ba[7], bb[7];
    for (int i = 0; i < 3; ++i) {
      ba[i] = prim_box(P, 1 << i);
      bb[i] = prim_box(Q, 1 << i);
      ba[3 + i] = prim_box(P, (1 << i) | (1 << ((i + 1) % 3)));
      bb[3 + i] = prim_box(Q, (1 << i) | (1 << ((i + 1) % 3)));
    }
    ba[6] = prim_box(P, 7);
    bb[6] = prim_box(Q, 7);
    bool pen = false;
    // Tests primitive a of P against primitive b of Q when that can matter.
    auto test = [&](int a, int b, auto&& meets) {
      if (!pen && useful(ea[a], eb[b]) && overlap(ba[a], bb[b]) && meets()) pen = record(ea[a], eb[b]);
    };
    for (int i = 0; i < 3 && !pen; ++i) {
      const Pt& p = *P.p[i];
      const int i1 = (i + 1) % 3;
      for (int j = 0; j < 3 && !pen; ++j) {
        const Pt& q = *Q.p[j];
        const int j1 = (j + 1) % 3;
        // vertex – vertex, vertex – open edge, open edge – vertex (a vertex lies in the other
        // triangle's plane; an open edge meets the other plane in an interior point only if
        // it crosses it strictly or lies in it)
        test(i, j, [&] { return P.o[i] == 0 && Q.o[j] == 0 && same(p, q); });
        test(i, 3 + j, [&] { return P.o[i] == 0 && point_in_open_segment(p, q, *Q.p[j1]); });
        test(3 + i, j, [&] { return Q.o[j] == 0 && point_in_open_segment(q, p, *P.p[i1]); });
        auto meets_plane = [](int s0, int s1) { return s0 * s1 < 0 || (s0 == 0 && s1 == 0); };
        test(3 + i, 3 + j, [&] {
          return meets_plane(P.o[i], P.o[i1]) && meets_plane(Q.o[j], Q.o[j1]) && open_segments_meet(p, *P.p[i1], q, *Q.p[j1]);
        });
      }
      // vertex – open triangle, open edge – open triangle
      test(i, 6, [&] { return P.o[i] == 0 && point_in_open_triangle(Q.n(), p, *Q.p[0], *Q.p[1], *Q.p[2]); });
      test(3 + i, 6, [&] { return open_segment_meets_open_triangle(p, *P.p[i1], P.o[i], P.o[i1], Q); });
    }
    for (int j = 0; j < 3 && !pen; ++j) {
      const Pt& q = *Q.p[j];
      const int j1 = (j + 1) % 3;
      test(6, j, [&] { return Q.o[j] == 0 && point_in_open_triangle(P.n(), q, *P.p[0], *P.p[1], *P.p[2]); });
      test(6, 3 + j, [&] { return open_segment_meets_open_triangle(q, *Q.p[j1], Q.o[j], Q.o[j1], P); });
    }
    test(6, 6, [&] { return open_triangles_meet(P, Q); });
    return pen;
  }
};

// ---- point in polyhedron ------------------------------------------------------------------

// Lexicographic sign of (v_x, v_y, v_z): the sign of v_x + δ v_y + δ² v_z for an
// infinitesimal δ > 0.
int lex_sign(const IV3& v) {
  for (const Integer& c : v)
    if (sgn(c) != 0) return sgn(c);
  return 0;
}

// Whether p (not on the boundary of the side's body) lies inside it: the parity of the
// crossings of the ray p + s (1, δ, δ²), s > 0, with the triangles (Simulation of
// Simplicity: the perturbed ray meets no triangle edge or vertex, see the proof).
// `candidates(f)` calls f(t) for every triangle whose box meets the ray's box.
template <class Candidates>
bool contains(Side& side, const Pt& p, Candidates&& candidates) {
  bump(counters().containment);
  bool inside = false;
  candidates([&](int t) {
    const auto& tri = side.s.tris[ix(t)];
    const Pt& a = side.point(tri[0]);
    const Pt& b = side.point(tri[1]);
    const Pt& c = side.point(tri[2]);
    const IV3 n = cross(sub(b.z, a.z), sub(c.z, a.z));
    const int sn = lex_sign(n);
    const IV3 pa = sub(a.z, p.z), pb = sub(b.z, p.z), pc = sub(c.z, p.z);
    if (lex_sign(cross(pa, pb)) != sn || lex_sign(cross(pb, pc)) != sn || lex_sign(cross(pc, pa)) != sn) return;
    const int front = sgn(dot(n, pa));
    if (front == 0) throw Internal_error("surface relation: containment test from a boundary point");
    if (front == sn) inside = !inside;
  });
  return inside;
}

}  // namespace

Surface_case_counts surface_case_counts() {
  const Counters& c = counters();
  Surface_case_counts out;
  out.proper_crossings = c.proper_crossings.load();
  out.face_face = c.face_face.load();
  out.face_edge = c.face_edge.load();
  out.edge_edge = c.edge_edge.load();
  out.face_vertex_ray_below = c.ray_below.load();
  out.face_vertex_flat_triangle = c.flat_triangle.load();
  out.face_vertex_flat_ray = c.flat_ray.load();
  out.face_vertex_projection = c.projection.load();
  out.containment_tests = c.containment.load();
  return out;
}

Relation surface_relation(const Polyhedron& a, const Surface& sa, const Polyhedron& b, const Surface& sb,
                          const Pose& pose_of_a, Relation_stats* stats) {
  Relation_stats local;
  Relation_stats& st = stats ? *stats : local;
  ++st.queries;
  ++st.surface_queries;
  thread_local Scratch sc;
  CGAL::Protect_FPU_rounding<true> guard;  // for Interval_nt<false>, for the whole query
  const Frame f = make_frame(pose_of_a, sa, sb);
  sc.pa.reset(sa.pts.size());
  sc.pb.reset(sb.pts.size());
  sc.node_a.reset(sa.tree.nodes().size());
  sc.tri_a.reset(sa.tris.size());
  sc.seen.clear();
  Query q{Side{a, sa, f, true, sc.pa}, Side{b, sb, f, false, sc.pb}, sc};

  auto node_box = [&](int n) -> const Box3& {
    return sc.node_a.get(n, [&](Box3& out) { out = move_box(f, sa.tree.node(n).box); });
  };
  auto tri_box = [&](int t) -> const Box3& {
    return sc.tri_a.get(t, [&](Box3& out) { out = move_box(f, sa.tree.box(t)); });
  };
  const bool pen = Box_tree::for_each_pair(sa.tree, sb.tree, node_box, tri_box, [&](int ta, int tb) {
    ++st.triangle_pairs_tested;
    return q.pair(ta, tb);
  }, sc.stack);
  if (pen) return Relation::penetrating;
  if (q.contact) return Relation::touching;

  // The boundaries are disjoint: penetrating iff one body contains a vertex of the other.
  // The world-frame scale of the common coordinates: a point z over DB · den DA Dt.
  const Integer scale = sb.den * f.b_mul;
  const Iv iscale = to_iv(scale);
  auto world_box_of = [&](const Pt& p) {  // enclosure of the real point p / scale
    Box3 bx;
    for (std::size_t k = 0; k < 3; ++k) {
      const Iv c = p.i[k] / iscale;
      bx.lo[k] = c.inf();
      bx.hi[k] = c.sup();
    }
    return bx;
  };
  {  // a vertex of A inside B
    const Pt& p = q.A.point(a.vertices()[0].input_index);
    Box3 rb = world_box_of(p);
    rb.hi[0] = std::numeric_limits<double>::infinity();
    if (contains(q.B, p, [&](auto&& visit) { sb.tree.query(rb, visit); })) return Relation::penetrating;
  }
  {  // a vertex of B inside A (A's triangles moved: a traversal of A's tree with moved boxes)
    const Pt& p = q.B.point(b.vertices()[0].input_index);
    Box3 rb = world_box_of(p);
    rb.hi[0] = std::numeric_limits<double>::infinity();
    auto moved_query = [&](auto&& visit) {
      std::vector<int> stack{0};
      while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        if (!overlap(node_box(n), rb)) continue;
        const auto& nd = sa.tree.node(n);
        if (nd.leaf()) {
          for (int k = nd.begin; k < nd.end; ++k)
            if (overlap(tri_box(sa.tree.item(k)), rb)) visit(sa.tree.item(k));
        } else {
          stack.push_back(nd.left);
          stack.push_back(nd.right);
        }
      }
    };
    if (contains(q.A, p, moved_query)) return Relation::penetrating;
  }
  return Relation::separated;
}

}  // namespace cstate::internal
