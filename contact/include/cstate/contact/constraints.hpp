// cstate/contact/constraints.hpp — the equalities of a PC (DESIGN.md §7), the exact DOF
// of a CF and the rotation axes that keep a CF's orientation equalities.
//
// Conventions: the pose (q, t) maps A's file coordinates x to R x + t; vectors named *_a
// are in A's frame, *_b in B's (world) frame. Twists are (ω, v) in the world frame about
// the world origin: a point x of A moves with velocity ω × x + v.
#pragma once

#include "cstate/contact/principal_contact.hpp"
#include "cstate/kernel/pose.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace cstate {

/// An orientation equality (R · a_vector) · b_vector = 0 (R only).
struct Orientation_equality {
  Vec3 a_vector;  ///< in A's frame
  Vec3 b_vector;  ///< in B's frame
};

/// A translational equality coefficient · t = rhs, affine in t for the R it was built at.
struct Translational_equality {
  Vec3 coefficient;
  Rational rhs;
};

/// The equalities of one PC. For the types of DESIGN.md §7:
///   v-f, f-v, e-e-cross: 0 orientation, 1 translational;  e-f, f-e: 1 + 1;
///   f-f: 2 + 1 (plus the sign condition R n_A · n_B < 0);  v-e, e-v: 0 + 2;
///   v-v: 0 + 3;  e-e-touch: 2 + 2.
/// The orientation equalities do not depend on the pose; the translational ones are
/// built for the pose's R (the pose's t is not used).
struct Pc_equalities {
  std::vector<Orientation_equality> orientation;
  std::vector<Translational_equality> translational;
};

/// The equalities of pc between a and b, at the rotation of `pose`. e-e-cross uses the
/// edges' directions at R: it needs R u_A × u_B ≠ 0 (throws Precondition_error otherwise).
Pc_equalities equalities(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc, const Pose& pose);

/// true iff every equality of pc holds exactly at the pose (orientation and translation).
bool equalities_hold(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc, const Pose& pose);

/// Rows of the constraint Jacobian of pc at the pose with respect to the twist (ω, v):
/// each row (j_ω, j_v) gives the rate j_ω·ω + j_v·v of one equality. Exact.
std::vector<std::array<Vec3, 2>> jacobian_rows(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc,
                                               const Pose& pose);

/// Exact rank of a set of 6-vectors (rows (ω-part, v-part)).
int exact_rank(const std::vector<std::array<Vec3, 2>>& rows);

/// DOF of the CF at the pose: 6 − rank of the stacked Jacobian rows. Exact.
int dof(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf, const Pose& pose);

/// The rotation axes (directions in the world frame) about which a rotation keeps every
/// orientation equality of the CF exactly (DESIGN.md §7: f-f: ∥ n_B; e-e-touch: ∥ u_B;
/// f-e: ∥ R n_A or ∥ u_B; e-f: ∥ n_B or ∥ R u_A): the directions common to all PCs that
/// have orientation equalities, as coprime integer vectors, one per parallel class.
struct Keeping_axes {
  bool any = false;             ///< no PC has an orientation equality: every axis keeps them
  std::vector<Vec3> directions;  ///< otherwise the admissible directions (may be empty)
};
Keeping_axes keeping_axes(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf, const Pose& pose);

/// Orientation compatibility, an exact necessary condition for a CF h to hold next to a
/// region at `rotation` (contact/README.md, "Orientation filter"): why some PC of h can
/// never be principal there, or nothing. The rotations h allows lie in a set F through
/// `rotation`: the one rotation, when `region_rotation_fixed` (every pose of the region and
/// of its closure has this rotation) and h's orientation equalities have rank 3 there (an
/// isolated solution: h's poses next to the region keep it), or when two f-f of h with
/// independent normals hold there (then globally); otherwise the circle of turns about B's
/// normal of an f-f of h that holds at `rotation`. When along all of F
///   v-f(v, g): an edge of A at v stays parallel to g's plane — v inside g brings the edge
///             into g (e-f), which dominates;
///   f-v(f, w): an edge of B at w stays parallel to f's plane (f-e);
///   e-f(e, g): a face of A at e stays parallel to g, normals opposite (f-f);
///   f-e(f, b): a face of B at b stays parallel to f, normals opposite (f-f);
///   e-v(e, w), v-e(v, b): an edge at the vertex stays along the other edge (e-e-touch);
///   e-e-cross(e, b): one edge stays parallel to the plane of a face at the other (f-e, e-f);
/// h is not realizable there. Nothing when F cannot be formed (no such f-f and no rank 3).
std::optional<std::string> orientation_conflict(const Polyhedron& a, const Polyhedron& b, const Contact_formation& h,
                                                const Quaternion& rotation, bool region_rotation_fixed);

/// The same conflicts for the motions that turn about one fixed axis from `rotation`
/// (translating as they like) — every transition a motion search proposes from a pose at
/// that rotation: why none of them holds h, neither at `rotation` itself (a translation that
/// ends in h) nor on an open interval of time (a turn), or nothing. A turn keeps h's
/// orientation equalities on an interval only about a keeping axis of h at `rotation`
/// (keeping_axes: with x·m = 0, (R_θ x)·m vanishes for all θ iff the axis is along x or m);
/// so when some PC of h keeps a larger contact at the rotation and along the circle of each
/// keeping axis, no such motion holds h. This proves nothing about other motions (a turn
/// about a moving axis may reach h): a search's answer stays "not found". Nothing when h has
/// no orientation equality (every axis keeps them) or one fails at `rotation`.
std::optional<std::string> fixed_turn_conflict(const Polyhedron& a, const Polyhedron& b, const Contact_formation& h,
                                               const Quaternion& rotation);

}  // namespace cstate
