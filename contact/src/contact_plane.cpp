// The contact plane of a PC at a pose (contact_plane.hpp). Exact.
#include "cstate/contact/contact_plane.hpp"

#include "cstate/kernel/error.hpp"

namespace cstate {

std::optional<Plane> contact_plane(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc,
                                   const Pose& pose) {
  a.check(pc.a_ref());
  b.check(pc.b_ref());
  auto b_face = [&](int f) { return Plane{b.face(f).normal, b.face(f).offset}; };
  auto a_face_reversed = [&](int f) {
    // A's face plane at the pose: n = R n_A, through the moved vertices; reversed to point
    // from B toward A.
    const Face& F = a.face(f);
    const Vec3 n = primitive_direction(pose.apply_to_vector(F.normal));
    const Vec3 p = pose.apply(a.vertex(F.loops[0][0]).point);
    return Plane{-n, -dot(n, p)};
  };
  switch (pc.type) {
    case Pc_type::f_f:
    case Pc_type::e_f:
    case Pc_type::v_f: return b_face(pc.b);
    case Pc_type::f_e:
    case Pc_type::f_v: return a_face_reversed(pc.a);
    case Pc_type::e_e_cross: {
      const Vec3 n = primitive_direction(cross(pose.apply_to_vector(a.edge_direction(pc.a)), b.edge_direction(pc.b)));
      if (n.is_zero()) throw Precondition_error("contact_plane: the edges of " + to_string(pc) + " are parallel at the pose");
      return Plane{n, dot(n, b.edge_source(pc.b))};
    }
    case Pc_type::e_v:
    case Pc_type::v_e:
    case Pc_type::v_v:
    case Pc_type::e_e_touch: return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace cstate
