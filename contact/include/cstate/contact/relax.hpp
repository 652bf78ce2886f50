// cstate/contact/relax.hpp — neighbouring relaxation (the paper's infinitesimal transition,
// Xiao & Ji §3.2) and CF-compliant reconfiguration (DESIGN.md §8), with certified paths.
//
// relax(A, B, pose, CF_j): from a pose in CF_i, a path to CF_j, an LCN CF of CF_i: first
// (when needed) CF_i-compliant reconfiguration segments, then one transition segment whose
// state is CF_j on all of (0, S]. Every answer's path is certified (certify.hpp) before it
// is returned. The answer is one of
//   found             — the certified path and the pose reached;
//   proved_infeasible — an exact argument that no pose of CF_j exists next to CF_i's
//                       region (the reason names it: the convexity of the elements forbids a
//                       PC of CF_j — contact/README.md, "Convexity filter" — or the
//                       rotations CF_j allows keep a larger contact with one of its PCs —
//                       "The orientation filter" — or CF_j's equalities cannot hold together
//                       with no PC of CF_i beyond them);
//   not_found         — nothing certified within the budget (proves nothing); or, without a
//                       search (`out_of_reach`), no motion the search proposes can hold CF_j:
//                       each of its transitions turns about one fixed axis from a rotation it
//                       knows (the pose's, a reconfiguration turn's), and about every axis
//                       that keeps CF_j's orientation equalities a PC of CF_j keeps a larger
//                       contact (fixed_turn_conflict). CF_j may still be next to CF_i's
//                       region, reached by a turn about a moving axis.
//
// Method (contact/README.md, "Relaxation"): the transition is sought among motions that keep
// CF_j's equalities exactly — a rotation about an axis that keeps CF_j's orientation
// equalities (or none: a translation), with the translation solved exactly from CF_j's
// translational equalities at every σ plus a free velocity in their null space — chosen by
// an exact LP (CGAL's solver, exact numbers) that maximizes the smallest first-order
// separation rate of the contacts CF_j drops, then shortened until it certifies. When no
// such motion works at the pose, reconfiguration targets in CF_i's region where every PC
// of CF_j's element pairs touches are tried (a translation in CF_i's null space, certified),
// then the transition from there.
#pragma once

#include "cstate/contact/certify.hpp"
#include "cstate/contact/detect.hpp"
#include "cstate/contact/path.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace cstate {

enum class Relax_status { found, proved_infeasible, not_found };
const char* to_string(Relax_status s);

struct Relax_options {
  std::uint64_t seed = 1;            ///< for reconfiguration targets drawn at random
  int max_shortenings = 12;          ///< per candidate transition: shorter S until it certifies
  int reconfiguration_targets = 12;  ///< reconfiguration poses tried (exact constructions first)
  int max_candidates = 24;           ///< transition directions tried per pose
  /// Answer not_found at once (`out_of_reach`) when no turn about a fixed axis the search
  /// proposes can hold the target (fixed_turn_conflict, constraints.hpp, at every rotation a
  /// transition of the search starts from): the search would not find it either. A target
  /// with an e-f or f-e PC is then searched with compound turns only (which turn about a
  /// moving axis). Off: the whole search runs (tests compare the two).
  bool skip_out_of_reach = true;
  /// Certify a transition segment again after shortening it. Off (the default): the failed
  /// certification of the longer segment proves the shorter one (relax.cpp,
  /// shorten_until_certified), and it is accepted without another certify() call. On: the
  /// certifier runs again (tests compare the two).
  bool recertify_shortenings = false;
  /// Propose compound turns (family D, contact/README "The search"): a turn about an edge's
  /// own direction and one about the face's normal together, which keep an edge flush with a
  /// face (e-f, f-e) while the body tilts both ways — a turn about a moving axis. Off: only
  /// turns about one fixed axis (tests compare the two).
  bool compound_turns = true;
  /// Propose turns about the bisectors of two of B's faces whose ties (two vertices of a
  /// face's edge level at first order) break at second order (family E: a box in a corner
  /// turning about (1, 1, 0)), and family C's turn again on per-face witnesses (a vertex at
  /// a concave corner of B kept on one wall must leave the others). Off: tests compare.
  bool second_order_turns = true;
  /// Family A where the target's equalities turn with the body (a kept crossing of edges,
  /// a kept face of A on a vertex of B): the translation solved from them along the turn, a
  /// rational function written with a translation denominator (path.hpp; connect's coupled
  /// turns). Off: such turns are not proposed (tests compare the two).
  bool coupled_turns = true;
};

struct Relax_stats {
  std::uint64_t lps = 0;                    ///< exact LPs solved
  std::uint64_t candidates = 0;             ///< transition segments built
  std::uint64_t certifications = 0;         ///< certify() calls
  /// Shortened transition segments accepted without another certify() call: the failed
  /// certification of the longer one proves them (relax.cpp, shorten_until_certified)
  std::uint64_t shortened_by_implication = 0;
  std::uint64_t reconfigurations_tried = 0;
  Certify_stats certify;
};

struct Relax_result {
  Relax_status status = Relax_status::not_found;
  Contact_path path;               ///< found: certified, starts at the given pose
  Pose reached;                    ///< found: the end of the path
  Contact_formation reached_cf;    ///< found: CF_j
  bool reconfigured = false;       ///< found: the path has reconfiguration segments
  /// not_found without a search: no motion the search proposes can hold the target
  /// (fixed_turn_conflict at every rotation a transition could start from); nothing proved
  bool out_of_reach = false;
  std::string reason;              ///< proved_infeasible / not_found: why
  Relax_stats stats;
};

/// The start of relaxations from one pose: its CF (detected exactly), DOF and touching pairs,
/// computed once and shared by every relax() from it (a graph tries every LCN CF of a state
/// from the same pose). Throws Input_error when A is not in contact at the pose. Cheap to copy.
class Relax_start {
 public:
  Relax_start(const Contact_body& a, const Contact_body& b, const Pose& pose);
  const Pose& pose() const;
  const Contact_formation& cf() const;
  int dof() const;
  struct Impl;  ///< opaque (relax.cpp)
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

/// From `pose` (whose CF, CF_i, is detected exactly) to the LCN CF `target`. Throws
/// Input_error when A is not in contact at the pose, or when `target` is not an LCN CF of
/// CF_i (the message names both); target may be "none" (separation), an LCN of every CF.
Relax_result relax(const Contact_body& a, const Contact_body& b, const Pose& pose, const Contact_formation& target,
                   const Relax_options& options = {});
/// The same from a prepared start (the bodies it was made with must outlive it).
Relax_result relax(const Relax_start& start, const Contact_formation& target, const Relax_options& options = {});

/// A CF-compliant path between two poses of one CF, certified; or not found (contact/README.md,
/// "Relaxation"). One PC: a contact point kept on both elements (compliant turns, the anchor
/// moved linearly), then, when that meets another contact and `waypoints` is on, the same
/// through a turned waypoint, or through slid waypoints (each end slid within the CF towards
/// a point inside B's element, turned there, slid back). Several PCs: the anchored path of
/// each PC, then the paper's straight line in the CF's parameterization (a rotation with the
/// translation solved from the CF's equalities plus a straight move in their freedom), then
/// coupled turns: the same rotations with the translation solved from every equality along
/// them, a rational function written with a translation denominator (path.hpp) — for CFs
/// whose equalities turn with the body (an edge crossing an edge) — and two coupled turns
/// through a waypoint turned off the single turn's arc (`max_waypoint_bits`).
/// Throws Input_error when the two poses do not have the same CF.
struct Connect_options {
  /// Detours through waypoints for one-PC CFs. A roadmap's local planner turns them off
  /// (its samples are the detours).
  bool waypoints = true;
  /// Before certifying a candidate path, detect() at each segment's midpoint: a wrong CF
  /// there proves certify() would fail (the claim covers the open segment), at the cost of
  /// one detect. Off: every candidate is certified (the tests compare both).
  bool midpoint_probe = true;
  /// Budget of the coupled turns through a turned waypoint (several PCs): a candidate whose
  /// two legs, as motions in A's frame (p⁻¹ ∘ q: the same in every frame of the scene), are
  /// written with more bits than this is not certified. The waypoint is rounded in A's
  /// frame to few bits; on the whole corner graph every leg pair has at most 4,200 bits and
  /// certifies in 5 ms or less (waypoints taken in the world frame, unrounded, reached 15,000
  /// bits and 10 s).
  std::size_t max_waypoint_bits = 1 << 16;
};
struct Connect_result {
  bool found = false;
  Contact_path path;
  std::string reason;
  Certify_stats stats;
};
Connect_result connect(const Contact_body& a, const Contact_body& b, const Pose& from, const Pose& to,
                       const Connect_options& options = {});

// ---- exact necessary conditions for a relaxation (cheap filters before a motion search) ----

/// Whether the CF's orientation equalities fix the rotation wherever the CF holds near the
/// pose: the vectors R a × b of its orientation equalities (R a)·b = 0 have rank 3 at the
/// pose, so R is an isolated solution and every pose of the pose's CF-connected region has
/// this rotation (a connected set of isolated solutions is one point).
bool orientation_fixed(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf, const Pose& pose);

/// Whether some translation t puts A (rotated by `rotation`) so that the elements of every
/// PC of `pcs` meet at once — decided exactly by an LP over the convex hulls of the elements
/// (so false proves they cannot all meet at that rotation; true proves nothing about
/// non-convex faces or penetration).
bool elements_can_meet(const Polyhedron& a, const Polyhedron& b, const std::vector<Principal_contact>& pcs,
                       const Quaternion& rotation);

/// The same with t on the line t0 + s·d: the range of s at which the elements of every PC of
/// `pcs` meet at once (exact LPs minimizing and maximizing s over the convex hulls); `lo` /
/// `hi` absent when unbounded. The ranges of several PCs, each with the same base PCs, meet
/// exactly when their intervals do: a state whose region has one translational freedom is
/// filtered by intervals instead of one LP per hypothesis.
struct Meet_range {
  bool feasible = false;
  std::optional<Rational> lo, hi;
};
Meet_range elements_meet_range(const Polyhedron& a, const Polyhedron& b, const std::vector<Principal_contact>& pcs,
                               const Quaternion& rotation, const Vec3& t0, const Vec3& d);

/// Why the elements of `pc` cannot meet at any pose where the equalities of every PC of `cf`
/// hold, from one kept PC of cf, or nothing. A kept f-f fixes the height of each point of A
/// above B's face plane ((off_a − n_a·x)/|n_a| for A's face n_a·x = off_a: R n_a is −n_b
/// scaled and the planes coincide); a kept v-f or e-f keeps each point of A no farther from
/// B's face plane than its (fixed) distance from the kept vertex or edge line, and f-v, f-e
/// the same for B's points and A's face plane. pc's elements (their vertices' convex hulls)
/// then lie at heights that cannot overlap. Exact (lengths compared squared). A transition
/// into a CF with pc starts where pc's elements meet (a closed condition), on a region of cf
/// or its closure, so the answer proves that no transition from a region of cf reaches it.
std::optional<std::string> height_conflict(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf,
                                           const Principal_contact& pc);

}  // namespace cstate
