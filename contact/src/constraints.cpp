// The equalities of a PC (DESIGN.md §7), their Jacobian rows, the exact DOF of a CF and the
// rotation axes that keep a CF's orientation equalities. Exact rational arithmetic only.
//
// World-frame geometry of A's elements at the pose (R, t): a point x of A is at R x + t
// (Pose::apply), a direction u is R u (Pose::apply_to_vector). B's elements are at their
// file coordinates. Twists (ω, v) are about the world origin: a point x of A moves with
// ω × x + v, a direction u of A turns with ω × u.
//
// Derivations of the Jacobian rows (rate of an equality = j_ω·ω + j_v·v):
//  * v-f (A's vertex at world p, B's face n·x = d): g = n·p − d; ġ = n·(ω × p + v)
//    = ω·(p × n) + n·v, row (p × n, n).
//  * f-v (A's face, world normal m = R n_A, moving offset e; B's vertex q): g = m·q − e.
//    ṁ = ω × m; for a point x0 of the moving plane e = m·x0 and
//    ė = (ω × m)·x0 + m·(ω × x0 + v) = m·v (the first two terms cancel), so
//    ġ = (ω × m)·q − m·v = ω·(m × q) − m·v, row (m × q, −m).
//  * e-e-cross (A's edge: world point a, world direction u; B's edge: point b, direction
//    w; n = u × w ≠ 0): g = (u × w)·(a − b) with d = a − b;
//    ġ = ((ω × u) × w)·d + n·(ω × a + v) = ω·(u × (w × d)) + ω·(a × n) + n·v,
//    row (u × (w × d) + a × n, n). This is the exact gradient at every pose. At a valid
//    pose (the lines meet at c = a + s u = b + r w, d = r w − s u) one gets
//    u × (w × d) = s (u × n), so the row is (c × n, n): a v-f row at the crossing point
//    against the contact plane.
//  * e-f: the v-f rows at the edge's two world endpoints (their difference is
//    ((p1 − p0) × n, 0), the rate of the orientation equality n·(R u) = 0).
//  * f-e: the f-v rows at B's edge endpoints (difference (m × u_B, 0), the rate of
//    (R n_A)·u_B = 0).
//  * f-f: v-f rows at three non-collinear vertices of A's face against n_B (rank 3).
//  * v-e (A's vertex at p on B's line b + r w): n_i·(p − b) = 0 for n_1, n_2 spanning w^⊥,
//    v-f-like rows (p × n_i, n_i).
//  * e-v (B's vertex q on A's moving line through a with direction u): m_i·(q − a) = 0
//    for m_1, m_2 spanning u^⊥ and turning with A; as for f-v (plane through a with
//    normal m_i) the rows are (m_i × q, −m_i).
//  * v-v: the three coordinate v-f-like rows (p × e_k, e_k).
//  * e-e-touch: the v-e rows at both world endpoints of A's edge against B's line
//    (4 rows; at a valid pose they have rank 4: their differences are ((p1 − p0) × n_i, 0)
//    with p1 − p0 ∥ w, and w × n_1, w × n_2 are independent).
#include "cstate/contact/constraints.hpp"

#include "cstate/kernel/error.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <utility>

namespace cstate {
namespace {

using Row = std::array<Vec3, 2>;

const Vec3 axis[3] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};

/// Two exact vectors spanning w^⊥ (w ≠ 0): n1 = w × e_k with e_k the coordinate axis of
/// the smallest |w_k| (never parallel to w), n2 = w × n1. Both are rational and nonzero.
std::array<Vec3, 2> perpendicular_basis(const Vec3& w) {
  if (w.is_zero()) throw Precondition_error("perpendicular_basis: zero direction");
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (abs(w[i]) < abs(w[k])) k = i;
  Vec3 n1 = cross(w, axis[k]);
  Vec3 n2 = cross(w, n1);
  return {n1, n2};
}

/// Three non-collinear vertices (A's frame) of a face, from its outer loop. A valid face
/// has nonzero area, so they exist.
std::array<Vec3, 3> three_noncollinear(const Polyhedron& p, int face) {
  const auto& loop = p.face(face).loops.at(0);
  const Vec3& p0 = p.vertex(loop.at(0)).point;
  for (std::size_t i = 1; i < loop.size(); ++i) {
    const Vec3& p1 = p.vertex(loop[i]).point;
    if (p1 == p0) continue;
    for (std::size_t j = i + 1; j < loop.size(); ++j) {
      const Vec3& p2 = p.vertex(loop[j]).point;
      if (!cross(p1 - p0, p2 - p0).is_zero()) return {p0, p1, p2};
    }
  }
  throw Precondition_error("face f" + std::to_string(face) + " of model '" + p.name() +
                           "' has no three non-collinear vertices");
}

Row vf_row(const Vec3& p, const Vec3& n) { return {cross(p, n), n}; }
Row fv_row(const Vec3& m, const Vec3& q) { return {cross(m, q), -m}; }

void check_elements(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc) {
  a.check(pc.a_ref());
  b.check(pc.b_ref());
}

/// A's edge as a world point and a world direction.
std::pair<Vec3, Vec3> world_edge(const Polyhedron& a, int e, const Pose& pose) {
  return {pose.apply(a.edge_source(e)), pose.apply_to_vector(a.edge_direction(e))};
}

void add_axis(std::vector<Vec3>& set, const Vec3& v) {
  if (v.is_zero()) return;
  Vec3 d = line_direction(v);
  for (const auto& s : set)
    if (parallel(s, d)) return;
  set.push_back(d);
}

}  // namespace

Pc_equalities equalities(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc, const Pose& pose) {
  check_elements(a, b, pc);
  // R x of a point of A is pose.apply_to_vector(x): the pose's t is not used.
  Pc_equalities out;
  auto& ori = out.orientation;
  auto& tr = out.translational;
  switch (pc.type) {
    case Pc_type::v_f: {  // nB·t = dB − nB·(R vA)
      const Face& f = b.face(pc.b);
      tr.push_back({f.normal, f.offset - dot(f.normal, pose.apply_to_vector(a.vertex(pc.a).point))});
      break;
    }
    case Pc_type::f_v: {  // (R nA)·t = (R nA)·vB − dA
      const Face& f = a.face(pc.a);
      Vec3 m = pose.apply_to_vector(f.normal);
      tr.push_back({m, dot(m, b.vertex(pc.b).point) - f.offset});
      break;
    }
    case Pc_type::e_e_cross: {  // (R uA × uB)·t = (R uA × uB)·(pB − R pA)
      Vec3 n = cross(pose.apply_to_vector(a.edge_direction(pc.a)), b.edge_direction(pc.b));
      if (n.is_zero())
        throw Precondition_error("e-e-cross(" + to_string(pc.a_ref()) + "," + to_string(pc.b_ref()) +
                                 "): the edges are parallel at this rotation");
      tr.push_back({n, dot(n, b.edge_source(pc.b) - pose.apply_to_vector(a.edge_source(pc.a)))});
      break;
    }
    case Pc_type::e_f: {  // nB·(R uA) = 0;  nB·t = dB − nB·(R pA)
      const Face& f = b.face(pc.b);
      ori.push_back({a.edge_direction(pc.a), f.normal});
      tr.push_back({f.normal, f.offset - dot(f.normal, pose.apply_to_vector(a.edge_source(pc.a)))});
      break;
    }
    case Pc_type::f_e: {  // (R nA)·uB = 0;  (R nA)·t = (R nA)·pB − dA
      const Face& f = a.face(pc.a);
      ori.push_back({f.normal, b.edge_direction(pc.b)});
      Vec3 m = pose.apply_to_vector(f.normal);
      tr.push_back({m, dot(m, b.edge_source(pc.b)) - f.offset});
      break;
    }
    case Pc_type::f_f: {  // (R nA)·y_i = 0 for y_1, y_2 spanning nB^⊥;  nB·t = dB − nB·(R pA)
      const Face& fa = a.face(pc.a);
      const Face& fb = b.face(pc.b);
      for (const auto& y : perpendicular_basis(fb.normal)) ori.push_back({fa.normal, y});
      const Vec3& pa = a.vertex(fa.loops.at(0).at(0)).point;
      tr.push_back({fb.normal, fb.offset - dot(fb.normal, pose.apply_to_vector(pa))});
      break;
    }
    case Pc_type::v_e: {  // n_i·t = n_i·(pB − R vA), n_i ⊥ uB
      Vec3 rv = pose.apply_to_vector(a.vertex(pc.a).point);
      for (const auto& n : perpendicular_basis(b.edge_direction(pc.b)))
        tr.push_back({n, dot(n, b.edge_source(pc.b) - rv)});
      break;
    }
    case Pc_type::e_v: {  // n_i·t = n_i·(vB − R pA), n_i ⊥ R uA
      Vec3 rp = pose.apply_to_vector(a.edge_source(pc.a));
      for (const auto& n : perpendicular_basis(pose.apply_to_vector(a.edge_direction(pc.a))))
        tr.push_back({n, dot(n, b.vertex(pc.b).point - rp)});
      break;
    }
    case Pc_type::v_v: {  // e_k·t = e_k·(vB − R vA)
      Vec3 d = b.vertex(pc.b).point - pose.apply_to_vector(a.vertex(pc.a).point);
      for (int k = 0; k < 3; ++k) tr.push_back({axis[k], d[k]});
      break;
    }
    case Pc_type::e_e_touch: {  // (R uA)·y_i = 0, y_i ⊥ uB;  n_i·t = n_i·(pB − R pA), n_i ⊥ uB
      const auto basis = perpendicular_basis(b.edge_direction(pc.b));
      for (const auto& y : basis) ori.push_back({a.edge_direction(pc.a), y});
      Vec3 d = b.edge_source(pc.b) - pose.apply_to_vector(a.edge_source(pc.a));
      for (const auto& n : basis) tr.push_back({n, dot(n, d)});
      break;
    }
  }
  return out;
}

// Equalities only. The sign conditions (f-f: (R nA)·nB < 0, i.e. opposite normals; e-e-cross:
// R uA × uB ≠ 0) and the incidence conditions (the closed elements meet) are checked by
// is_valid() in validity.cpp. One exception, for safety of callers: an e-e-cross whose edges
// are parallel at R has no well-defined equality (it degenerates to 0 = 0) and is reported
// as not holding rather than throwing.
bool equalities_hold(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc, const Pose& pose) {
  check_elements(a, b, pc);
  if (pc.type == Pc_type::e_e_cross &&
      parallel(pose.apply_to_vector(a.edge_direction(pc.a)), b.edge_direction(pc.b)))
    return false;
  const Pc_equalities eq = equalities(a, b, pc, pose);
  for (const auto& o : eq.orientation)
    if (sgn(dot(pose.apply_to_vector(o.a_vector), o.b_vector)) != 0) return false;
  for (const auto& t : eq.translational)
    if (dot(t.coefficient, pose.translation()) != t.rhs) return false;
  return true;
}

std::vector<std::array<Vec3, 2>> jacobian_rows(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc,
                                               const Pose& pose) {
  check_elements(a, b, pc);
  std::vector<Row> rows;
  switch (pc.type) {
    case Pc_type::v_f:
      rows.push_back(vf_row(pose.apply(a.vertex(pc.a).point), b.face(pc.b).normal));
      break;
    case Pc_type::f_v:
      rows.push_back(fv_row(pose.apply_to_vector(a.face(pc.a).normal), b.vertex(pc.b).point));
      break;
    case Pc_type::e_e_cross: {
      auto [pa, u] = world_edge(a, pc.a, pose);
      const Vec3 w = b.edge_direction(pc.b);
      const Vec3 n = cross(u, w);
      if (n.is_zero())
        throw Precondition_error("e-e-cross(" + to_string(pc.a_ref()) + "," + to_string(pc.b_ref()) +
                                 "): the edges are parallel at this rotation");
      const Vec3 d = pa - b.edge_source(pc.b);
      rows.push_back({cross(u, cross(w, d)) + cross(pa, n), n});
      break;
    }
    case Pc_type::e_f: {
      const Vec3& n = b.face(pc.b).normal;
      rows.push_back(vf_row(pose.apply(a.edge_source(pc.a)), n));
      rows.push_back(vf_row(pose.apply(a.edge_target(pc.a)), n));
      break;
    }
    case Pc_type::f_e: {
      const Vec3 m = pose.apply_to_vector(a.face(pc.a).normal);
      rows.push_back(fv_row(m, b.edge_source(pc.b)));
      rows.push_back(fv_row(m, b.edge_target(pc.b)));
      break;
    }
    case Pc_type::f_f: {
      const Vec3& n = b.face(pc.b).normal;
      for (const auto& p : three_noncollinear(a, pc.a)) rows.push_back(vf_row(pose.apply(p), n));
      break;
    }
    case Pc_type::v_e: {
      const Vec3 p = pose.apply(a.vertex(pc.a).point);
      for (const auto& n : perpendicular_basis(b.edge_direction(pc.b))) rows.push_back(vf_row(p, n));
      break;
    }
    case Pc_type::e_v: {
      const Vec3& q = b.vertex(pc.b).point;
      for (const auto& m : perpendicular_basis(pose.apply_to_vector(a.edge_direction(pc.a))))
        rows.push_back(fv_row(m, q));
      break;
    }
    case Pc_type::v_v: {
      const Vec3 p = pose.apply(a.vertex(pc.a).point);
      for (const auto& e : axis) rows.push_back(vf_row(p, e));
      break;
    }
    case Pc_type::e_e_touch: {
      const auto basis = perpendicular_basis(b.edge_direction(pc.b));
      for (const Vec3& x : {a.edge_source(pc.a), a.edge_target(pc.a)}) {
        const Vec3 p = pose.apply(x);
        for (const auto& n : basis) rows.push_back(vf_row(p, n));
      }
      break;
    }
  }
  return rows;
}

// Gaussian elimination over Q on the 6 columns (ω_x, ω_y, ω_z, v_x, v_y, v_z).
int exact_rank(const std::vector<std::array<Vec3, 2>>& rows) {
  std::vector<std::array<Rational, 6>> m;
  m.reserve(rows.size());
  for (const auto& r : rows) {
    std::array<Rational, 6> x;
    for (int k = 0; k < 3; ++k) {
      x[static_cast<std::size_t>(k)] = r[0][k];
      x[static_cast<std::size_t>(k + 3)] = r[1][k];
    }
    m.push_back(std::move(x));
  }
  int rank = 0;
  const std::size_t n = m.size();
  for (std::size_t col = 0; col < 6 && static_cast<std::size_t>(rank) < n; ++col) {
    std::size_t pivot = static_cast<std::size_t>(rank);
    while (pivot < n && sgn(m[pivot][col]) == 0) ++pivot;
    if (pivot == n) continue;
    std::swap(m[pivot], m[static_cast<std::size_t>(rank)]);
    const auto& pr = m[static_cast<std::size_t>(rank)];
    for (std::size_t i = static_cast<std::size_t>(rank) + 1; i < n; ++i) {
      if (sgn(m[i][col]) == 0) continue;
      const Rational f = m[i][col] / pr[col];
      for (std::size_t c = col; c < 6; ++c) m[i][c] -= f * pr[c];
    }
    ++rank;
  }
  return rank;
}

int dof(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf, const Pose& pose) {
  std::vector<Row> rows;
  for (const auto& pc : cf.pcs()) {
    auto r = jacobian_rows(a, b, pc, pose);
    rows.insert(rows.end(), r.begin(), r.end());
  }
  return 6 - exact_rank(rows);
}

// Per PC with orientation equalities, the world directions about which a rotation keeps them
// (rotating the pose by G about the world axis k: R' = G R):
//   f-f: ∥ nB (G nB = nB keeps R nA ∥ nB; at a valid pose also ∥ R nA);
//   e-e-touch: ∥ uB;  f-e: ∥ R nA or ∥ uB;  e-f: ∥ nB or ∥ R uA.
// The CF's axes are the parallel classes common to every such PC.
Keeping_axes keeping_axes(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf, const Pose& pose) {
  Keeping_axes out;
  bool imposed = false;
  std::vector<Vec3> common;
  for (const auto& pc : cf.pcs()) {
    check_elements(a, b, pc);
    std::vector<Vec3> own;
    switch (pc.type) {
      case Pc_type::f_f:
        add_axis(own, b.face(pc.b).normal);
        break;
      case Pc_type::e_e_touch:
        add_axis(own, b.edge_direction(pc.b));
        break;
      case Pc_type::f_e:
        add_axis(own, pose.apply_to_vector(a.face(pc.a).normal));
        add_axis(own, b.edge_direction(pc.b));
        break;
      case Pc_type::e_f:
        add_axis(own, b.face(pc.b).normal);
        add_axis(own, pose.apply_to_vector(a.edge_direction(pc.a)));
        break;
      default:
        continue;  // no orientation equality: imposes nothing
    }
    if (!imposed) {
      common = std::move(own);
      imposed = true;
    } else {
      std::vector<Vec3> kept;
      for (const auto& c : common)
        if (std::any_of(own.begin(), own.end(), [&](const Vec3& o) { return parallel(c, o); })) kept.push_back(c);
      common = std::move(kept);
    }
  }
  if (!imposed) {
    out.any = true;
    return out;
  }
  std::sort(common.begin(), common.end());
  out.directions = std::move(common);
  return out;
}

namespace {

// The set F of rotations a CF is confined to: the one rotation R (`point`), or the circle of
// turns about the axis n through R.
struct Rotation_set {
  bool point;
  Vec3 n;
  std::string why;
};

// Why some PC of h cannot be principal anywhere on F (a larger contact kept along it), or
// nothing: the conflicts listed at orientation_conflict (constraints.hpp).
std::optional<std::string> dominated_along(const Polyhedron& a, const Polyhedron& b, const Contact_formation& h,
                                           const Rotation_matrix& R, const Rotation_set& F) {
  // World vector x (R applied to A's vectors) stays perpendicular to m on F; u stays
  // antiparallel to m (u = R n_A, m = n_B).
  auto stays_perpendicular = [](const Rotation_set& set, const Vec3& x, const Vec3& m) {
    if (sgn(dot(x, m)) != 0) return false;
    if (set.point) return true;
    // R_θ x = (x·n̂)n̂ + cos θ (x − (x·n̂)n̂) + sin θ (n̂ × x): its dot with m vanishes for all
    // θ iff (x·n)(n·m) = 0, x·m = (x·n)(n·m)/|n|² and (n × x)·m = 0.
    return sgn(dot(x, set.n) * dot(set.n, m)) == 0 && sgn(dot(cross(set.n, x), m)) == 0;
  };
  auto stays_parallel = [](const Rotation_set& set, const Vec3& x, const Vec3& d) {
    return cross(x, d).is_zero() && (set.point || cross(x, set.n).is_zero());
  };
  auto stays_opposite = [](const Rotation_set& set, const Vec3& u, const Vec3& m) {
    if (!cross(u, m).is_zero() || sgn(dot(u, m)) >= 0) return false;
    return set.point || cross(u, set.n).is_zero();  // on the circle, u is fixed iff it lies along the axis
  };
  using K = Element_kind;
  auto name = [](K k, int i) { return to_string(Element_ref{k, i}); };
  // The first element i of `ids` that stays so (`holds`), said as "the <kind> i at <at> <how>"
  // (the words made only then: this runs for every hypothesis).
  auto first = [&](const std::vector<int>& ids, K kind, auto at, auto holds, auto how) {
    for (int i : ids)
      if (holds(i)) return "the " + std::string(kind == K::edge ? "edge " : "face ") + name(kind, i) + " at " + at() + " " + how();
    return std::string();
  };
  // "stays parallel to <the other element><tail>", worded when asked.
  auto parallel_to = [](auto other, const char* tail) {
    return [other, tail] { return "stays parallel to " + other() + tail; };
  };
  for (const auto& pc : h.pcs()) {
    const Element_ref ra = pc.a_ref(), rb = pc.b_ref();
    const auto sa = [ra] { return to_string(ra); };
    const auto sb = [rb] { return to_string(rb); };
    std::string larger;
    switch (pc.type) {
      case Pc_type::v_f:
        larger = first(a.vertex(pc.a).edges, K::edge, sa,
                       [&](int e) { return stays_perpendicular(F, R.apply(a.edge_direction(e)), b.face(pc.b).normal); },
                       parallel_to(sb, "'s plane, so with the vertex inside the face the edge touches it too (e-f)"));
        break;
      case Pc_type::f_v:
        larger = first(b.vertex(pc.b).edges, K::edge, sb,
                       [&](int e) { return stays_perpendicular(F, R.apply(a.face(pc.a).normal), b.edge_direction(e)); },
                       parallel_to(sa, "'s plane, so with the vertex inside the face the edge touches it too (f-e)"));
        break;
      case Pc_type::e_f:
        larger = first(a.incident_faces(ra), K::face, sa,
                       [&](int f) { return stays_opposite(F, R.apply(a.face(f).normal), b.face(pc.b).normal); },
                       parallel_to(sb, ", so with the edge inside the face the two faces touch (f-f)"));
        break;
      case Pc_type::f_e:
        larger = first(b.incident_faces(rb), K::face, sb,
                       [&](int f) { return stays_opposite(F, R.apply(a.face(pc.a).normal), b.face(f).normal); },
                       parallel_to(sa, ", so with the edge inside the face the two faces touch (f-f)"));
        break;
      case Pc_type::e_v:
        larger = first(b.vertex(pc.b).edges, K::edge, sb,
                       [&](int e) { return stays_parallel(F, R.apply(a.edge_direction(pc.a)), b.edge_direction(e)); },
                       parallel_to(sa, ", so with the vertex inside that edge the two edges overlap (e-e-touch)"));
        break;
      case Pc_type::v_e:
        larger = first(a.vertex(pc.a).edges, K::edge, sa,
                       [&](int e) { return stays_parallel(F, R.apply(a.edge_direction(e)), b.edge_direction(pc.b)); },
                       parallel_to(sb, ", so with the vertex inside that edge the two edges overlap (e-e-touch)"));
        break;
      case Pc_type::e_e_cross:
        larger = first(a.incident_faces(ra), K::face, sa,
                       [&](int f) { return stays_perpendicular(F, R.apply(a.face(f).normal), b.edge_direction(pc.b)); },
                       [&] {
                         return "keeps " + sb() + " parallel to its plane,"
                                " so crossing " + sa() + " the edge enters the face (f-e)";
                       });
        if (larger.empty())
          larger = first(b.incident_faces(rb), K::face, sb,
                         [&](int f) { return stays_perpendicular(F, R.apply(a.edge_direction(pc.a)), b.face(f).normal); },
                         [&] {
                           return "keeps " + sa() + " parallel to its plane,"
                                  " so crossing " + sb() + " the edge enters the face (e-f)";
                         });
        break;
      default: break;
    }
    if (!larger.empty()) return to_string(pc) + " cannot be principal: " + F.why + ", along which " + larger;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> orientation_conflict(const Polyhedron& a, const Polyhedron& b, const Contact_formation& h,
                                                const Quaternion& rotation, bool region_rotation_fixed) {
  const Rotation_matrix R(rotation);
  const Pose at(rotation, Vec3());
  // f-f PCs of h whose orientation equalities hold at `rotation`: R n_A = −λ n_B, λ > 0.
  std::vector<const Principal_contact*> ff;
  for (const auto& pc : h.pcs()) {
    if (pc.type != Pc_type::f_f) continue;
    const Vec3 u = R.apply(a.face(pc.a).normal);
    const Vec3& n = b.face(pc.b).normal;
    if (cross(u, n).is_zero() && sgn(dot(u, n)) < 0) ff.push_back(&pc);
  }
  bool point = false;
  std::string why_point;
  for (std::size_t i = 0; i < ff.size() && !point; ++i)
    for (std::size_t j = i + 1; j < ff.size() && !point; ++j)
      if (!cross(b.face(ff[i]->b).normal, b.face(ff[j]->b).normal).is_zero()) {
        point = true;
        why_point = "the orientation equalities of " + to_string(*ff[i]) + " and " + to_string(*ff[j]) +
                    " fix the rotation";
      }
  if (!point && region_rotation_fixed) {
    std::vector<std::array<Vec3, 2>> rows;
    bool hold = true;
    for (const auto& pc : h.pcs()) {
      // e-e-cross has no orientation equality (and its translational one needs the edges
      // not parallel at `rotation`, which a hypothesis need not meet).
      if (pc.type == Pc_type::e_e_cross) continue;
      for (const auto& e : equalities(a, b, pc, at).orientation) {
        const Vec3 u = R.apply(e.a_vector);
        if (sgn(dot(u, e.b_vector)) != 0) hold = false;
        rows.push_back({cross(u, e.b_vector), Vec3()});
      }
    }
    if (hold && exact_rank(rows) == 3) {
      point = true;
      why_point = "the region's rotation is fixed and the orientation equalities of '" + to_string(h) +
                  "' have rank 3 there (an isolated solution)";
    }
  }
  // The sets F to test: the point, else each f-f's circle (about its B normal n).
  std::vector<Rotation_set> sets;
  if (point) sets.push_back({true, Vec3(), why_point});
  else
    for (const auto* pc : ff)
      sets.push_back({false, b.face(pc->b).normal,
                      "the orientation equalities of " + to_string(*pc) + " keep every rotation on one circle (turns about " +
                          to_string(Element_ref{Element_kind::face, pc->b}) + "'s normal)"});
  for (const Rotation_set& F : sets)
    if (auto why = dominated_along(a, b, h, R, F)) return why;
  return std::nullopt;
}

std::optional<std::string> fixed_turn_conflict(const Polyhedron& a, const Polyhedron& b, const Contact_formation& h,
                                               const Quaternion& rotation) {
  // Cheapest first: no PC with an orientation equality (every axis keeps h), then no
  // conflict at the rotation itself (each motion passes it) — both answer nothing.
  const auto has_equality = [](const Principal_contact& pc) {
    return pc.type == Pc_type::f_f || pc.type == Pc_type::e_f || pc.type == Pc_type::f_e || pc.type == Pc_type::e_e_touch;
  };
  if (std::none_of(h.pcs().begin(), h.pcs().end(), has_equality)) return std::nullopt;
  const Rotation_matrix R(rotation);
  const auto at_rotation = dominated_along(a, b, h, R, {true, Vec3(), "a translation keeps the rotation"});
  if (!at_rotation) return std::nullopt;
  const Pose at(rotation, Vec3());
  for (const auto& pc : h.pcs()) {
    if (!has_equality(pc)) continue;
    for (const auto& e : equalities(a, b, pc, at).orientation)
      if (sgn(dot(R.apply(e.a_vector), e.b_vector)) != 0) return std::nullopt;
  }
  const Keeping_axes K = keeping_axes(a, b, h, at);
  if (K.any) return std::nullopt;
  // The translations keep the rotation; the turns keep h's equalities about a keeping axis
  // only. Every set must conflict.
  std::string why = *at_rotation;
  for (const Vec3& k : K.directions) {
    const Rotation_set circle{false, k, "a turn keeping its orientation equalities turns about the direction (" + to_string(k) + ")"};
    const auto d = dominated_along(a, b, h, R, circle);
    if (!d) return std::nullopt;
    why += "; " + *d;
  }
  return why;
}

}  // namespace cstate
