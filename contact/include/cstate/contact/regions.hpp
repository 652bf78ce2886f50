// cstate/contact/regions.hpp — exact invariants of CF-connected regions (Xiao & Ji §3.3: a CF
// can be several contact states; the geometric causes of that disconnectedness).
//
// A region invariant is a value that stays constant along every CF-compliant path, so two
// poses of one CF with different values are proved to lie in different CF-connected
// regions (different contact states). It proves nothing when the values agree.
#pragma once

#include "cstate/contact/principal_contact.hpp"
#include "cstate/kernel/pose.hpp"

#include <optional>
#include <string>
#include <vector>

namespace cstate {

/// The crossing sense of an e-e-cross PC whose B edge is convex: sgn((R u_A × u_B) · g_B),
/// with g_B = (|n₂|² − n₁·n₂) n₁ + (|n₁|² − n₁·n₂) n₂ for the outward normals n₁, n₂ of the two
/// faces at B's edge (g_B·n₁ = g_B·n₂ = det Gram(n₁, n₂) > 0, so g_B·n > 0 on B's whole normal
/// cone). Why it is invariant: at a proper crossing the contact normal (from B towards A) is
/// ⊥ both edges, so ±(R u_A × u_B), and lies in the open normal cone of B's edge (on its
/// boundary A's edge would lie in a face of B: an e-f contact, another CF); it varies
/// continuously and never vanishes along the region, so the sign that makes ±(R u_A × u_B)
/// that normal never changes. The two senses meet only through parallel edges (e-e-touch
/// or no contact: another CF). 0 when B's edge is concave or the PC is not e-e-cross.
int crossing_sense(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc, const Pose& pose);

/// The sense of an e-e-touch PC: sgn((R u_A) · u_B), ±1 (the edges run the same way or
/// opposite ways). Why it is invariant: the PC's orientation equality R u_A ∥ u_B holds on
/// the whole region, so (R u_A) · u_B = ±|u_A||u_B| never vanishes and, being continuous,
/// keeps its sign; rotations about u_B keep it, and the opposite sense is a half turn away
/// (another component of the equality's orientations). 0 when the PC is not e-e-touch.
int parallel_sense(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc, const Pose& pose);

/// The senses of the CF's PCs (in PC order), one entry per PC: crossing_sense for e-e-cross,
/// parallel_sense for e-e-touch, 0 otherwise.
std::vector<int> region_signature(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf,
                                  const Pose& pose);

/// Why two poses of `cf` (detect() gives cf at both; not checked) lie in different
/// CF-connected regions, when an invariant proves it; nullopt otherwise.
std::optional<std::string> proved_different_regions(const Polyhedron& a, const Polyhedron& b,
                                                    const Contact_formation& cf, const Pose& p, const Pose& q);

}  // namespace cstate
