// Exact contact detection (see detect.hpp and contact/README.md for the rules).
//
// Pipeline: relation() (exact non-penetration) → element boxes of A at the pose (interval
// arithmetic) against a box tree over B's elements → per candidate pair the incidence test
// of its element kinds (internal/world.hpp), evaluated with intervals and, when a sign is
// uncertain, exactly → principal rule → concave rule → principal rule.
#include "cstate/contact/detect.hpp"

#include "cstate/contact/internal/world.hpp"
#include "cstate/kernel/error.hpp"

#include <CGAL/FPU.h>
#include <CGAL/gmpxx.h>

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>
#include <optional>
#include <set>
#include <utility>

namespace cstate {
namespace internal {

std::vector<Vec3> face_interior_points(const Polyhedron& p) {
  std::vector<Vec3> out(p.faces().size());
  std::vector<char> done(p.faces().size(), 0);
  const auto& tri = p.triangles();
  const auto& tf = p.triangle_input_face();
  const auto& pts = p.input_points();
  for (std::size_t t = 0; t < tri.size(); ++t) {
    const int f = p.input_face_to_face()[static_cast<std::size_t>(tf[t])];
    if (done[static_cast<std::size_t>(f)]) continue;
    done[static_cast<std::size_t>(f)] = 1;
    const auto& T = tri[t];
    out[static_cast<std::size_t>(f)] =
        (pts[static_cast<std::size_t>(T[0])] + pts[static_cast<std::size_t>(T[1])] + pts[static_cast<std::size_t>(T[2])]) /
        Rational(3);
  }
  return out;
}

int projection_axis(double nx, double ny, double nz) {
  const double ax = std::abs(nx), ay = std::abs(ny), az = std::abs(nz);
  if (ax >= ay && ax >= az) return 0;
  return ay >= az ? 1 : 2;
}

const P3<Rational>& Exact_world::vertex(int i) const {
  auto& slot = v_[static_cast<std::size_t>(i)];
  if (!slot) {
    const Vec3 w = pose_->apply(p_->vertex(i).point);
    slot = P3<Rational>{w.x, w.y, w.z};
  }
  return *slot;
}

const Face_geom<Rational>& Exact_world::face(int i) const {
  auto& slot = f_[static_cast<std::size_t>(i)];
  if (!slot) {
    const auto& m = pose_->matrix().m;
    const Vec3& n = p_->face(i).normal;
    P3<Rational> wn;  // M n: a positive multiple of R n
    Rational c[3];
    for (int r = 0; r < 3; ++r) c[r] = m[static_cast<std::size_t>(r)][0] * n.x + m[static_cast<std::size_t>(r)][1] * n.y +
                                       m[static_cast<std::size_t>(r)][2] * n.z;
    wn = {c[0], c[1], c[2]};
    const Vec3 wi = pose_->apply((*interiors_)[static_cast<std::size_t>(i)]);
    slot = make_face_geom<Rational>(*p_, i, *this, wn, P3<Rational>{wi.x, wi.y, wi.z});
  }
  return *slot;
}

template <class T>
World<T> moved_world(const Polyhedron& p, const std::vector<Vec3>& interiors, const Pose& pose) {
  const auto& m = pose.matrix().m;
  T M[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      M[r][c] = from_rational<T>(Rational(m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]));
  const T den = from_rational<T>(Rational(pose.matrix().den));
  const P3<T> t = from_vec<T>(pose.translation());
  auto rot = [&](const P3<T>& x) {
    return P3<T>{M[0][0] * x.x + M[0][1] * x.y + M[0][2] * x.z, M[1][0] * x.x + M[1][1] * x.y + M[1][2] * x.z,
                 M[2][0] * x.x + M[2][1] * x.y + M[2][2] * x.z};
  };
  auto place = [&](const Vec3& x) {
    P3<T> r = rot(from_vec<T>(x));
    return P3<T>{r.x / den + t.x, r.y / den + t.y, r.z / den + t.z};
  };
  std::vector<P3<T>> v, n, in;
  for (const auto& vx : p.vertices()) v.push_back(place(vx.point));
  for (std::size_t f = 0; f < p.faces().size(); ++f) {
    n.push_back(rot(from_vec<T>(p.faces()[f].normal)));
    in.push_back(place(interiors[f]));
  }
  return World<T>(p, std::move(v), n, in);
}

template <class T>
World<T> fixed_world(const Polyhedron& p, const std::vector<Vec3>& interiors) {
  std::vector<P3<T>> v, n, in;
  for (const auto& vx : p.vertices()) v.push_back(from_vec<T>(vx.point));
  for (std::size_t f = 0; f < p.faces().size(); ++f) {
    n.push_back(from_vec<T>(p.faces()[f].normal));
    in.push_back(from_vec<T>(interiors[f]));
  }
  return World<T>(p, std::move(v), n, in);
}

template World<Interval> moved_world<Interval>(const Polyhedron&, const std::vector<Vec3>&, const Pose&);
template World<double> moved_world<double>(const Polyhedron&, const std::vector<Vec3>&, const Pose&);
template World<Interval> fixed_world<Interval>(const Polyhedron&, const std::vector<Vec3>&);
template World<double> fixed_world<double>(const Polyhedron&, const std::vector<Vec3>&);
template World<Rational> fixed_world<Rational>(const Polyhedron&, const std::vector<Vec3>&);

}  // namespace internal

namespace {

using internal::Interval;
using internal::P3;
using internal::World;

std::size_t ix(int i) { return static_cast<std::size_t>(i); }

struct Box {
  double lo[3], hi[3];
};

bool overlap(const Box& a, const Box& b) {
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  return true;
}

double lo_of(const Interval& x) { return x.inf(); }
double hi_of(const Interval& x) { return x.sup(); }
double lo_of(double x) { return x; }
double hi_of(double x) { return x; }

// Boxes of every element (vertices, then edges, then faces) of a world geometry.
template <class T>
std::vector<Box> element_boxes(const Polyhedron& p, const World<T>& w) {
  std::vector<Box> out;
  auto of_vertex = [&](int v) {
    Box b;
    const P3<T>& q = w.vertex(v);
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = lo_of(q[k]);
      b.hi[k] = hi_of(q[k]);
    }
    return b;
  };
  auto join = [](Box a, const Box& b) {
    for (int k = 0; k < 3; ++k) {
      a.lo[k] = std::min(a.lo[k], b.lo[k]);
      a.hi[k] = std::max(a.hi[k], b.hi[k]);
    }
    return a;
  };
  std::vector<Box> vb;
  for (std::size_t v = 0; v < p.vertices().size(); ++v) vb.push_back(of_vertex(static_cast<int>(v)));
  out = vb;
  for (const auto& e : p.edges()) out.push_back(join(vb[ix(e.vertices[0])], vb[ix(e.vertices[1])]));
  for (const auto& f : p.faces()) {
    Box b = vb[ix(f.loops[0][0])];
    for (int v : f.loops[0]) b = join(b, vb[ix(v)]);
    out.push_back(b);
  }
  return out;
}

struct Elem {
  Element_kind kind;
  int index;
};

std::vector<Elem> element_list(const Polyhedron& p) {
  std::vector<Elem> out;
  for (std::size_t i = 0; i < p.vertices().size(); ++i) out.push_back({Element_kind::vertex, static_cast<int>(i)});
  for (std::size_t i = 0; i < p.edges().size(); ++i) out.push_back({Element_kind::edge, static_cast<int>(i)});
  for (std::size_t i = 0; i < p.faces().size(); ++i) out.push_back({Element_kind::face, static_cast<int>(i)});
  return out;
}

// A static box tree (median split on the longest axis, leaves of up to 4 items).
class Box_tree {
 public:
  Box_tree() = default;
  explicit Box_tree(std::vector<Box> boxes) : boxes_(std::move(boxes)), items_(boxes_.size()) {
    std::iota(items_.begin(), items_.end(), 0);
    if (!items_.empty()) build(0, static_cast<int>(items_.size()));
  }
  template <class F>
  void query(const Box& q, F&& f) const {
    if (nodes_.empty()) return;
    int stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top) {
      const Node& n = nodes_[ix(stack[--top])];
      if (!overlap(n.box, q)) continue;
      if (n.left < 0) {
        for (int k = n.begin; k < n.end; ++k)
          if (overlap(boxes_[ix(items_[ix(k)])], q)) f(items_[ix(k)]);
      } else {
        stack[top++] = n.left;
        stack[top++] = n.right;
      }
    }
  }

 private:
  struct Node {
    Box box;
    int left = -1, right = -1, begin = 0, end = 0;
  };
  int build(int begin, int end) {
    Node n;
    n.begin = begin;
    n.end = end;
    n.box = boxes_[ix(items_[ix(begin)])];
    for (int k = begin; k < end; ++k)
      for (int a = 0; a < 3; ++a) {
        n.box.lo[a] = std::min(n.box.lo[a], boxes_[ix(items_[ix(k)])].lo[a]);
        n.box.hi[a] = std::max(n.box.hi[a], boxes_[ix(items_[ix(k)])].hi[a]);
      }
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back(n);
    if (end - begin > 4) {
      int axis = 0;
      double ext = -1;
      for (int a = 0; a < 3; ++a)
        if (n.box.hi[a] - n.box.lo[a] > ext) {
          ext = n.box.hi[a] - n.box.lo[a];
          axis = a;
        }
      const int mid = (begin + end) / 2;
      std::nth_element(items_.begin() + begin, items_.begin() + mid, items_.begin() + end, [&](int x, int y) {
        return boxes_[ix(x)].lo[axis] + boxes_[ix(x)].hi[axis] < boxes_[ix(y)].lo[axis] + boxes_[ix(y)].hi[axis];
      });
      const int l = build(begin, mid);
      const int r = build(mid, end);
      nodes_[ix(id)].left = l;
      nodes_[ix(id)].right = r;
    }
    return id;
  }
  std::vector<Box> boxes_;
  std::vector<int> items_;
  std::vector<Node> nodes_;
};

// The incidence test of one element pair, written once over T.
template <class T, class WA, class WB>
std::optional<Pc_type> touch(const Polyhedron& pa, const WA& wa, Elem ea, const Polyhedron& pb, const WB& wb, Elem eb) {
  using K = Element_kind;
  auto a_edge = [&](int e) { return std::pair<const P3<T>&, const P3<T>&>(wa.vertex(pa.edge(e).vertices[0]), wa.vertex(pa.edge(e).vertices[1])); };
  auto b_edge = [&](int e) { return std::pair<const P3<T>&, const P3<T>&>(wb.vertex(pb.edge(e).vertices[0]), wb.vertex(pb.edge(e).vertices[1])); };
  switch (ea.kind) {
    case K::vertex:
      switch (eb.kind) {
        case K::vertex:
          if (internal::equal(wa.vertex(ea.index), wb.vertex(eb.index))) return Pc_type::v_v;
          return std::nullopt;
        case K::edge: {
          auto [b0, b1] = b_edge(eb.index);
          if (internal::vertex_edge(wa.vertex(ea.index), b0, b1)) return Pc_type::v_e;
          return std::nullopt;
        }
        case K::face:
          if (internal::vertex_face(wa.vertex(ea.index), wb.face(eb.index))) return Pc_type::v_f;
          return std::nullopt;
      }
      break;
    case K::edge: {
      auto [a0, a1] = a_edge(ea.index);
      switch (eb.kind) {
        case K::vertex:
          if (internal::vertex_edge(wb.vertex(eb.index), a0, a1)) return Pc_type::e_v;
          return std::nullopt;
        case K::edge: {
          auto [b0, b1] = b_edge(eb.index);
          const int r = internal::edge_edge(a0, a1, b0, b1);
          if (r == 1) return Pc_type::e_e_cross;
          if (r == 2) return Pc_type::e_e_touch;
          return std::nullopt;
        }
        case K::face:
          if (internal::edge_face(a0, a1, wb.face(eb.index))) return Pc_type::e_f;
          return std::nullopt;
      }
      break;
    }
    case K::face:
      switch (eb.kind) {
        case K::vertex:
          if (internal::vertex_face(wb.vertex(eb.index), wa.face(ea.index))) return Pc_type::f_v;
          return std::nullopt;
        case K::edge: {
          auto [b0, b1] = b_edge(eb.index);
          if (internal::edge_face(b0, b1, wa.face(ea.index))) return Pc_type::f_e;
          return std::nullopt;
        }
        case K::face:
          if (internal::face_face<T>(pa, ea.index, wa, eb.index, wb)) return Pc_type::f_f;
          return std::nullopt;
      }
      break;
  }
  return std::nullopt;
}

// Elements that have `r` in their boundary (cofaces), for the principal rule.
std::vector<Element_ref> cofaces(const Polyhedron& p, const Element_ref& r) {
  std::vector<Element_ref> out;
  if (r.kind == Element_kind::vertex) {
    for (int e : p.vertex(r.index).edges) out.push_back({Element_kind::edge, e});
    for (int f : p.vertex(r.index).faces) out.push_back({Element_kind::face, f});
  } else if (r.kind == Element_kind::edge) {
    out.push_back({Element_kind::face, p.edge(r.index).face_left});
    out.push_back({Element_kind::face, p.edge(r.index).face_right});
  }
  return out;
}

// Principal rule: drop a pair when another pair of the set consists of the same or
// bounding elements on each side (at least one strictly bounding).
std::vector<Principal_contact> principal(const Polyhedron& pa, const Polyhedron& pb,
                                         const std::vector<Principal_contact>& pairs) {
  std::set<std::pair<Element_ref, Element_ref>> present;
  for (const auto& pc : pairs) present.insert({pc.a_ref(), pc.b_ref()});
  std::vector<Principal_contact> out;
  for (const auto& pc : pairs) {
    std::vector<Element_ref> as = cofaces(pa, pc.a_ref()), bs = cofaces(pb, pc.b_ref());
    as.push_back(pc.a_ref());
    bs.push_back(pc.b_ref());
    bool dominated = false;
    for (const auto& a : as) {
      for (const auto& b : bs)
        if (!(a == pc.a_ref() && b == pc.b_ref()) && present.count({a, b})) {
          dominated = true;
          break;
        }
      if (dominated) break;
    }
    if (!dominated) out.push_back(pc);
  }
  return out;
}

bool convex_element(const Polyhedron& p, const Element_ref& r) {
  if (r.kind == Element_kind::vertex) return p.vertex(r.index).kind == Vertex_kind::convex;
  if (r.kind == Element_kind::edge) return p.edge(r.index).convex;
  return true;
}

std::vector<int> incident_faces(const Polyhedron& p, const Element_ref& r) {
  if (r.kind == Element_kind::vertex) return p.vertex(r.index).faces;
  return {p.edge(r.index).face_left, p.edge(r.index).face_right};
}

// Whether element r of a body (world accessor w) lies in the plane of face g.
template <class T, class W>
bool lies_in_plane(const Polyhedron& p, const W& w, const Element_ref& r, const internal::Face_geom<T>& g) {
  auto on = [&](int v) { return internal::sign_of(internal::dot(g.n, w.vertex(v)) - g.d) == 0; };
  if (r.kind == Element_kind::vertex) return on(r.index);
  return on(p.edge(r.index).vertices[0]) && on(p.edge(r.index).vertices[1]);
}

// Concave rule (paper, footnote 2): a degenerate pair (v-v, v-e, e-v, e-e-touch) with a
// non-convex element becomes the non-degenerate PCs of the other element with each face
// incident to the non-convex one whose plane contains the other element. Both non-convex:
// both expansions. Nothing qualifies: the pair is kept as it is.
template <class T, class WA, class WB>
std::vector<Principal_contact> concave_rule(const Polyhedron& pa, const WA& wa, const Polyhedron& pb, const WB& wb,
                                            const std::vector<Principal_contact>& pcs) {
  std::vector<Principal_contact> out;
  for (const auto& pc : pcs) {
    if (!is_degenerate(pc.type)) {
      out.push_back(pc);
      continue;
    }
    const Element_ref ra = pc.a_ref(), rb = pc.b_ref();
    const bool ca = convex_element(pa, ra), cb = convex_element(pb, rb);
    if (ca && cb) {
      out.push_back(pc);
      continue;
    }
    std::vector<Principal_contact> repl;
    if (!cb)
      for (int f : incident_faces(pb, rb))
        if (lies_in_plane<T>(pa, wa, ra, wb.face(f))) repl.push_back({pc_type_of(ra.kind, Element_kind::face), ra.index, f});
    if (!ca)
      for (int f : incident_faces(pa, ra))
        if (lies_in_plane<T>(pb, wb, rb, wa.face(f))) repl.push_back({pc_type_of(Element_kind::face, rb.kind), f, rb.index});
    if (repl.empty()) repl.push_back(pc);
    out.insert(out.end(), repl.begin(), repl.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

struct Contact_body::Impl {
  Body body;
  std::vector<Vec3> interiors;
  World<Interval> world_interval;
  World<double> world_double;
  World<Rational> world_exact;
  std::vector<Elem> elems;
  Box_tree tree;

  explicit Impl(const Polyhedron& p) : body(p) {
    const Polyhedron& q = body.polyhedron();
    interiors = internal::face_interior_points(q);
    {
      CGAL::Protect_FPU_rounding<true> guard;
      world_interval = internal::fixed_world<Interval>(q, interiors);
    }
    world_double = internal::fixed_world<double>(q, interiors);
    world_exact = internal::fixed_world<Rational>(q, interiors);
    elems = element_list(q);
    tree = Box_tree(element_boxes(q, world_interval));
  }
};

Contact_body::Contact_body(const Polyhedron& p) : impl_(std::make_unique<Impl>(p)) {}
Contact_body::~Contact_body() = default;
Contact_body::Contact_body(Contact_body&&) noexcept = default;
Contact_body& Contact_body::operator=(Contact_body&&) noexcept = default;
const Polyhedron& Contact_body::polyhedron() const { return impl_->body.polyhedron(); }
const Body& Contact_body::body() const { return impl_->body; }
const std::vector<Vec3>& Contact_body::face_interiors() const { return impl_->interiors; }

const char* to_string(Detect_status s) {
  switch (s) {
    case Detect_status::separated: return "separated";
    case Detect_status::penetrating: return "penetrating";
    case Detect_status::contact: return "contact";
  }
  return "?";
}

namespace {

// Touching pairs, filtered: interval first, exact when a sign is uncertain.
std::vector<Principal_contact> touching_filtered(const Contact_body::Impl& A, const Contact_body::Impl& B,
                                                 const Pose& pose, internal::Exact_world& ea, Detect_stats* st) {
  const Polyhedron& pa = A.body.polyhedron();
  const Polyhedron& pb = B.body.polyhedron();
  World<Interval> wa;
  std::vector<Box> boxes;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    wa = internal::moved_world<Interval>(pa, A.interiors, pose);
    boxes = element_boxes(pa, wa);
  }
  std::vector<Principal_contact> out;
  std::uint64_t candidates = 0, exact = 0;
  for (std::size_t i = 0; i < A.elems.size(); ++i) {
    const Elem e = A.elems[i];
    B.tree.query(boxes[i], [&](int j) {
      const Elem f = B.elems[ix(j)];
      ++candidates;
      std::optional<Pc_type> t;
      bool decided = false;
      try {
        CGAL::Protect_FPU_rounding<true> guard;
        t = touch<Interval>(pa, wa, e, pb, B.world_interval, f);
        decided = true;
      } catch (const CGAL::Uncertain_conversion_exception&) {
      }
      if (!decided) {
        ++exact;
        t = touch<Rational>(pa, ea, e, pb, B.world_exact, f);
      }
      if (t) out.push_back({*t, e.index, f.index});
    });
  }
  if (st) {
    st->candidate_pairs += candidates;
    st->exact_tests += exact;
    st->touching_pairs += out.size();
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

Detect_result detect(const Contact_body& a, const Contact_body& b, const Pose& pose_of_a, Detect_stats* stats) {
  if (stats) ++stats->calls;
  Detect_result res;
  const Relation r = relation(a.body(), b.body(), pose_of_a);
  if (r == Relation::separated) return res;
  if (r == Relation::penetrating) {
    res.status = Detect_status::penetrating;
    return res;
  }
  const Polyhedron& pa = a.polyhedron();
  const Polyhedron& pb = b.polyhedron();
  internal::Exact_world ea(pa, a.impl().interiors, pose_of_a);
  auto pairs = touching_filtered(a.impl(), b.impl(), pose_of_a, ea, stats);
  auto p1 = principal(pa, pb, pairs);
  auto p2 = concave_rule<Rational>(pa, ea, pb, b.impl().world_exact, p1);
  auto p3 = principal(pa, pb, p2);
  if (p3.empty())
    throw std::logic_error("detect: the bodies touch but no element pair touches (please report this pose: " +
                           to_string(pose_of_a) + ")");
  res.status = Detect_status::contact;
  res.cf = Contact_formation(std::move(p3));
  return res;
}

namespace internal {

std::vector<Principal_contact> touching_pairs(const Contact_body& a, const Contact_body& b, const Pose& pose_of_a) {
  Exact_world ea(a.polyhedron(), a.impl().interiors, pose_of_a);
  return touching_filtered(a.impl(), b.impl(), pose_of_a, ea, nullptr);
}

Detect_result detect_double(const Contact_body& a, const Contact_body& b, const Pose& pose_of_a) {
  Detect_result res;
  const Relation r = relation_double(a.body(), b.body(), pose_of_a);
  if (r == Relation::separated) return res;
  if (r == Relation::penetrating) {
    res.status = Detect_status::penetrating;
    return res;
  }
  const Polyhedron& pa = a.polyhedron();
  const Polyhedron& pb = b.polyhedron();
  const World<double> wa = moved_world<double>(pa, a.impl().interiors, pose_of_a);
  const std::vector<Box> boxes = element_boxes(pa, wa);
  std::vector<Principal_contact> pairs;
  for (std::size_t i = 0; i < a.impl().elems.size(); ++i) {
    const Elem e = a.impl().elems[i];
    b.impl().tree.query(boxes[i], [&](int j) {
      const Elem f = b.impl().elems[ix(j)];
      if (auto t = touch<double>(pa, wa, e, pb, b.impl().world_double, f)) pairs.push_back({*t, e.index, f.index});
    });
  }
  std::sort(pairs.begin(), pairs.end());
  auto p3 = principal(pa, pb, concave_rule<double>(pa, wa, pb, b.impl().world_double, principal(pa, pb, pairs)));
  res.status = Detect_status::contact;
  res.cf = Contact_formation(std::move(p3));
  return res;
}

}  // namespace internal
}  // namespace cstate
