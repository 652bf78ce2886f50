// cstate/contact/internal/rules.hpp — the element-pair incidence test of every kind pair
// (`touch`) and the principal and concave rules (`formation`), written once over a scalar
// type T (geometry.hpp) and world accessors, so that detection at a pose (detect.cpp) and
// along a path (certify.cpp, T = polynomials in the path parameter) run the same code.
// Internal to contact/.
#pragma once

#include "cstate/contact/detect.hpp"
#include "cstate/contact/internal/world.hpp"
#include "cstate/kernel/error.hpp"

#include <algorithm>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

namespace cstate::internal {

struct Elem {
  Element_kind kind;
  int index;
};

inline std::vector<Elem> element_list(const Polyhedron& p) {
  std::vector<Elem> out;
  for (std::size_t i = 0; i < p.vertices().size(); ++i) out.push_back({Element_kind::vertex, static_cast<int>(i)});
  for (std::size_t i = 0; i < p.edges().size(); ++i) out.push_back({Element_kind::edge, static_cast<int>(i)});
  for (std::size_t i = 0; i < p.faces().size(); ++i) out.push_back({Element_kind::face, static_cast<int>(i)});
  return out;
}

// A world that can give a face's plane alone (n, d), without its projected loops: then the
// plane tests of a pair run first and the loops are built only for elements in the plane
// (the same signs, asked in the same order; a pair off the plane never needs the loops).
template <class W>
concept has_face_plane = requires(const W& w) {
  w.face_plane(0).n;
  w.face_plane(0).d;
};
// false when the world has face planes and some point is certainly off face f's plane.
template <class T, class W, class... P>
bool may_lie_in_plane(const W& w, int f, const P&... p) {
  if constexpr (has_face_plane<W>) {
    const auto& g = w.face_plane(f);
    return all_zero(T(dot(g.n, p) - g.d)...);
  } else {
    return true;
  }
}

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
          if (equal(wa.vertex(ea.index), wb.vertex(eb.index))) return Pc_type::v_v;
          return std::nullopt;
        case K::edge: {
          auto [b0, b1] = b_edge(eb.index);
          if (vertex_edge(wa.vertex(ea.index), b0, b1)) return Pc_type::v_e;
          return std::nullopt;
        }
        case K::face:
          if (!may_lie_in_plane<T>(wb, eb.index, wa.vertex(ea.index))) return std::nullopt;
          if (vertex_face(wa.vertex(ea.index), wb.face(eb.index))) return Pc_type::v_f;
          return std::nullopt;
      }
      break;
    case K::edge: {
      auto [a0, a1] = a_edge(ea.index);
      switch (eb.kind) {
        case K::vertex:
          if (vertex_edge(wb.vertex(eb.index), a0, a1)) return Pc_type::e_v;
          return std::nullopt;
        case K::edge: {
          auto [b0, b1] = b_edge(eb.index);
          const int r = edge_edge(a0, a1, b0, b1);
          if (r == 1) return Pc_type::e_e_cross;
          if (r == 2) return Pc_type::e_e_touch;
          return std::nullopt;
        }
        case K::face:
          if (!may_lie_in_plane<T>(wb, eb.index, a0, a1)) return std::nullopt;
          if (edge_face(a0, a1, wb.face(eb.index))) return Pc_type::e_f;
          return std::nullopt;
      }
      break;
    }
    case K::face:
      switch (eb.kind) {
        case K::vertex:
          if (!may_lie_in_plane<T>(wa, ea.index, wb.vertex(eb.index))) return std::nullopt;
          if (vertex_face(wb.vertex(eb.index), wa.face(ea.index))) return Pc_type::f_v;
          return std::nullopt;
        case K::edge: {
          auto [b0, b1] = b_edge(eb.index);
          if (!may_lie_in_plane<T>(wa, ea.index, b0, b1)) return std::nullopt;
          if (edge_face(b0, b1, wa.face(ea.index))) return Pc_type::f_e;
          return std::nullopt;
        }
        case K::face:
          if constexpr (has_face_plane<WA> && has_face_plane<WB>) {  // the normals first
            const auto& na = wa.face_plane(ea.index).n;
            const auto& nb = wb.face_plane(eb.index).n;
            if (!is_zero(cross(na, nb)) || sign_of(T(dot(na, nb))) >= 0) return std::nullopt;
          }
          if (face_face<T>(pa, ea.index, wa, eb.index, wb)) return Pc_type::f_f;
          return std::nullopt;
      }
      break;
  }
  return std::nullopt;
}

// f(r) for r itself and then for each of its cofaces; true as soon as one call is.
template <class F>
bool any_self_or_coface(const Polyhedron& p, const Element_ref& r, F&& f) {
  return f(r) || p.any_coface(r, f);
}

// Principal rule: drop a pair when another pair of the set consists of the same or
// bounding elements on each side (at least one strictly bounding).
inline std::vector<Principal_contact> principal(const Polyhedron& pa, const Polyhedron& pb,
                                         const std::vector<Principal_contact>& pairs) {
  using Key = std::pair<Element_ref, Element_ref>;
  std::vector<Key> present;
  present.reserve(pairs.size());
  for (const auto& pc : pairs) present.emplace_back(pc.a_ref(), pc.b_ref());
  std::sort(present.begin(), present.end());
  std::vector<Principal_contact> out;
  for (const auto& pc : pairs) {
    const Element_ref ra = pc.a_ref(), rb = pc.b_ref();
    const bool dominated = any_self_or_coface(pa, ra, [&](const Element_ref& a) {
      return any_self_or_coface(pb, rb, [&](const Element_ref& b) {
        return !(a == ra && b == rb) && std::binary_search(present.begin(), present.end(), Key(a, b));
      });
    });
    if (!dominated) out.push_back(pc);
  }
  return out;
}

// Whether element r of a body (world accessor w) lies in the plane of face g.
template <class T, class W>
bool lies_in_plane(const Polyhedron& p, const W& w, const Element_ref& r, const Face_geom<T>& g) {
  auto on = [&](int v) { return sign_of(T(dot(g.n, w.vertex(v)) - g.d)) == 0; };
  if (r.kind == Element_kind::vertex) return on(r.index);
  return on(p.edge(r.index).vertices[0]) && on(p.edge(r.index).vertices[1]);
}

// Concave rule (paper, footnote 2): a degenerate pair (v-v, v-e, e-v, e-e-touch) with a
// non-convex element becomes the non-degenerate PCs of the other element with each face
// incident to the non-convex one whose plane contains the other element. Both non-convex:
// both expansions. Nothing qualifies: the pair is kept as it is.
template <class T, class WA, class WB>
std::vector<Principal_contact> concave_rule(const Polyhedron& pa, const WA& world_a, const Polyhedron& pb,
                                            const WB& world_b, const std::vector<Principal_contact>& pcs) {
  // world_a() / world_b() give the worlds; called only when a pair needs them.
  std::vector<Principal_contact> out;
  for (const auto& pc : pcs) {
    if (!is_degenerate(pc.type)) {
      out.push_back(pc);
      continue;
    }
    const Element_ref ra = pc.a_ref(), rb = pc.b_ref();
    const bool ca = pa.is_convex(ra), cb = pb.is_convex(rb);
    if (ca && cb) {
      out.push_back(pc);
      continue;
    }
    std::vector<Principal_contact> repl;
    if (!cb)
      for (int f : pb.incident_faces(rb))
        if (lies_in_plane<T>(pa, world_a(), ra, world_b().face(f))) repl.push_back({pc_type_of(ra.kind, Element_kind::face), ra.index, f});
    if (!ca)
      for (int f : pa.incident_faces(ra))
        if (lies_in_plane<T>(pb, world_b(), rb, world_a().face(f))) repl.push_back({pc_type_of(Element_kind::face, rb.kind), f, rb.index});
    if (repl.empty()) repl.push_back(pc);
    out.insert(out.end(), repl.begin(), repl.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Touching pairs → principal rule → concave rule → principal rule: the PCs (empty when no
// pair touches).
template <class T, class WA, class WB>
std::vector<Principal_contact> principal_contacts(const Polyhedron& pa, const WA& world_a, const Polyhedron& pb,
                                                  const WB& world_b, const std::vector<Principal_contact>& pairs) {
  return principal(pa, pb, concave_rule<T>(pa, world_a, pb, world_b, principal(pa, pb, pairs)));
}

// The CF of touching bodies at a pose.
template <class T, class WA, class WB>
Detect_result formation(const Polyhedron& pa, const WA& world_a, const Polyhedron& pb, const WB& world_b,
                        const std::vector<Principal_contact>& pairs, const Pose& pose) {
  auto pcs = principal_contacts<T>(pa, world_a, pb, world_b, pairs);
  if (pcs.empty() && !std::is_same_v<T, double>)  // the double build may be wrong: no check
    throw Internal_error("detect: the bodies touch but no element pair touches (please report this pose: " +
                           to_string(pose) + ")");
  return Detect_result{Detect_status::contact, Contact_formation(std::move(pcs))};
}

}  // namespace cstate::internal
