// cstate/contact/contact_plane.hpp — the contact plane of a non-degenerate PC (paper §2.1:
// "each non-degenerate PC is associated with a contact plane, defined by a contacting face
// or the two contacting edges in an e-e-cross PC").
#pragma once

#include "cstate/contact/principal_contact.hpp"
#include "cstate/kernel/pose.hpp"

#include <optional>

namespace cstate {

/// A plane normal · x = offset in the world (B) frame; normal a nonzero integer multiple.
struct Plane {
  Vec3 normal;
  Rational offset;
};

/// The contact plane of pc at the pose, exact, with its normal pointing from B into the
/// free side toward A where that is defined by a face:
///   f-f, e-f, v-f: B's face plane (outward normal of B's face);
///   f-e, f-v: A's face plane at the pose with normal −R n_A (A's outward normal reversed,
///             so that it also points from B toward A);
///   e-e-cross: the plane through B's edge spanned by both edge directions, normal
///             (R u_A) × u_B oriented arbitrarily (sign of the cross product);
///   e-v, v-e, v-v, e-e-touch (degenerate): none.
/// Throws Input_error for unknown elements and Precondition_error for an e-e-cross whose
/// edges are parallel at the pose.
std::optional<Plane> contact_plane(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc,
                                   const Pose& pose);

}  // namespace cstate
