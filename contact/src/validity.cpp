// Exact validity of a PC (closed contact condition) and of a CF (detect() equality).
#include "cstate/contact/validity.hpp"

#include "cstate/contact/internal/detect_internal.hpp"
#include "cstate/contact/internal/world.hpp"
#include "cstate/kernel/error.hpp"

namespace cstate {
namespace {

using internal::P3;
using internal::Where;

// Closed variants of the incidence tests (the closure of each PC's contact set).
using Z = Integer;

template <class WA, class WB>
bool closed_incidence(const Polyhedron& pa, const WA& wa, const Polyhedron& pb, const WB& wb,
                      const Principal_contact& pc) {
  using internal::sign_of;
  auto on_plane = [](const internal::Face_geom<Z>& g, const P3<Z>& p) {
    return sign_of(Z(internal::dot(g.n, p) - g.d)) == 0;
  };
  auto in_closed_face = [&](const internal::Face_geom<Z>& g, const P3<Z>& p) {
    return on_plane(g, p) && internal::locate(g.loops, internal::project(p, g.drop)) != Where::outside;
  };
  auto closed_edge_in_closed_face = [&](const P3<Z>& a, const P3<Z>& b,
                                        const internal::Face_geom<Z>& g) {
    return on_plane(g, a) && on_plane(g, b) &&
           internal::closed_segment_meets_closed_region(g.loops, internal::project(a, g.drop),
                                                        internal::project(b, g.drop));
  };
  auto point_on_closed_segment = [](const P3<Z>& p, const P3<Z>& a, const P3<Z>& b) {
    const P3<Z> d = b - a, w = p - a;
    if (!internal::is_zero(internal::cross(w, d))) return false;
    const Z s = internal::dot(w, d);
    return sgn(s) >= 0 && s <= internal::dot(d, d);
  };
  auto av = [&](int v) -> const P3<Z>& { return wa.vertex(v); };
  auto bv = [&](int v) -> const P3<Z>& { return wb.vertex(v); };
  auto ae = [&](int e, int k) -> const P3<Z>& { return wa.vertex(pa.edge(e).vertices[static_cast<std::size_t>(k)]); };
  auto be = [&](int e, int k) -> const P3<Z>& { return wb.vertex(pb.edge(e).vertices[static_cast<std::size_t>(k)]); };
  switch (pc.type) {
    case Pc_type::v_f: return in_closed_face(wb.face(pc.b), av(pc.a));
    case Pc_type::f_v: return in_closed_face(wa.face(pc.a), bv(pc.b));
    case Pc_type::e_f: return closed_edge_in_closed_face(ae(pc.a, 0), ae(pc.a, 1), wb.face(pc.b));
    case Pc_type::f_e: return closed_edge_in_closed_face(be(pc.b, 0), be(pc.b, 1), wa.face(pc.a));
    case Pc_type::v_v: return internal::equal(av(pc.a), bv(pc.b));
    case Pc_type::v_e: return point_on_closed_segment(av(pc.a), be(pc.b, 0), be(pc.b, 1));
    case Pc_type::e_v: return point_on_closed_segment(bv(pc.b), ae(pc.a, 0), ae(pc.a, 1));
    case Pc_type::e_e_cross:
    case Pc_type::e_e_touch: {
      const P3<Z> a0 = ae(pc.a, 0), a1 = ae(pc.a, 1), b0 = be(pc.b, 0), b1 = be(pc.b, 1);
      const P3<Z> da = a1 - a0, db = b1 - b0, w = b0 - a0, n = internal::cross(da, db);
      if (sgn(Z(internal::dot(n, w))) != 0) return false;  // not coplanar
      if (pc.type == Pc_type::e_e_cross) {
        if (internal::is_zero(n)) return false;  // parallel edges do not cross
        const Z nn = internal::dot(n, n), s = internal::dot(internal::cross(w, db), n),
                r = internal::dot(internal::cross(w, da), n);
        return sgn(s) >= 0 && s <= nn && sgn(r) >= 0 && r <= nn;
      }
      if (!internal::is_zero(n) || !internal::is_zero(internal::cross(w, da))) return false;  // not collinear
      const Z L = internal::dot(da, da), t0 = internal::dot(w, da), t1 = internal::dot(b1 - a0, da);
      const Z lo = std::min(t0, t1), hi = std::max(t0, t1);
      return std::max(lo, Z(0)) <= std::min(hi, L);
    }
    case Pc_type::f_f: {
      const auto& A = wa.face(pc.a);
      const auto& B = wb.face(pc.b);
      if (!internal::is_zero(internal::cross(A.n, B.n)) || sgn(Z(internal::dot(A.n, B.n))) >= 0) return false;
      if (!on_plane(B, A.interior)) return false;
      const auto la = internal::loops_projected<Z>(pa, pc.a, wa, B.drop);
      for (const auto& loop : la)
        for (std::size_t i = 0; i < loop.size(); ++i)
          if (internal::closed_segment_meets_closed_region(B.loops, loop[i], loop[(i + 1) % loop.size()])) return true;
      if (internal::locate(B.loops, internal::project(A.interior, B.drop)) != Where::outside) return true;
      return internal::locate(la, internal::project(B.interior, B.drop)) != Where::outside;
    }
  }
  return false;
}

bool valid_now(const Contact_body& a, const Contact_body& b, const Principal_contact& pc, const Pose& pose_of_a) {
  const auto& ia = internal::Contact_body_access::integers(a);
  const auto& ib = internal::Contact_body_access::integers(b);
  const internal::Query_frame frame = internal::query_frame(ia, ib, pose_of_a);
  internal::Exact_world wa(a.polyhedron(), ia, frame.a);
  internal::Exact_world wb(b.polyhedron(), ib, frame.b);
  return closed_incidence(a.polyhedron(), wa, b.polyhedron(), wb, pc);
}

}  // namespace

bool is_valid(const Contact_body& a, const Contact_body& b, const Principal_contact& pc, const Pose& pose_of_a) {
  a.polyhedron().check(pc.a_ref());
  b.polyhedron().check(pc.b_ref());
  return internal::memoized_valid(a, b, pc, pose_of_a, valid_now);
}

bool satisfies(const Contact_body& a, const Contact_body& b, const Contact_formation& cf, const Pose& pose_of_a) {
  for (const auto& pc : cf.pcs()) {
    a.polyhedron().check(pc.a_ref());
    b.polyhedron().check(pc.b_ref());
  }
  const Detect_result r = detect(a, b, pose_of_a);
  return r.status == Detect_status::contact && r.cf == cf;
}

}  // namespace cstate
