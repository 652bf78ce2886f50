// cstate/contact/sampling.hpp — exact CF-compliant configurations and seeded sampling
// (issue 7, item 3; DESIGN.md §3, §7; Xiao & Ji §3.2, refs [12, 13]).
//
// Three layers, each exact:
//  * cf_translations: at a rational rotation R(q), the translations t for which every
//    translational equality of a CF holds — an affine subspace of Q³ (dimension 0..3),
//    by Gaussian elimination over Q;
//  * orientation_family: for one PC, a rational rotation meeting its orientation equalities
//    and the rotation axes that keep them, or the proof that none is rational;
//  * sample_cf / sample_cf_near: seeded random poses whose CF is exactly the given one
//    (every returned pose is verified by detect()).
// Doubles only propose (random angles, proposal rotations, which rounded to rationals);
// every decision is exact. Deterministic for a seed: the same inputs and options give the
// same samples, bit for bit (std::mt19937_64 is specified by the standard; no
// std::*_distribution is used).
//
// Conventions as in constraints.hpp: a pose (q, t) maps A's point x to R x + t; B is fixed.
#pragma once

#include "cstate/contact/constraints.hpp"
#include "cstate/contact/detect.hpp"
#include "cstate/contact/principal_contact.hpp"
#include "cstate/kernel/pose.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace cstate {

// --- translations of a CF at a rotation -------------------------------------------------

/// The affine set { point + Σ λ_i directions[i] : λ ∈ Q^k } ⊂ Q³.
struct Translation_set {
  Vec3 point;                    ///< one rational solution (the free coordinates set to 0)
  std::vector<Vec3> directions;  ///< a basis of the direction space, coprime integer vectors
  int dimension() const { return static_cast<int>(directions.size()); }
  /// true iff t lies in the set (exact).
  bool contains(const Vec3& t) const;
};

enum class Translations_status {
  ok,                 ///< `set` holds the translations
  orientation_fails,  ///< an orientation equality (or f-f's opposite-normal / e-e-cross's
                      ///< non-parallel sign condition) fails at R(q): no translation helps
  inconsistent        ///< the translational equalities have no common solution at R(q)
};
const char* to_string(Translations_status s);

struct Cf_translations {
  Translations_status status = Translations_status::ok;
  Translation_set set;  ///< status == ok
  std::string reason;   ///< otherwise: the PC and what fails
};

/// The exact set of translations t at which every equality of every PC of cf holds at the
/// rotation R(q) (constraints.hpp, equalities()). Inputs: the two polyhedra, the CF, a
/// rotation. Output: the affine set, or why there is none. The set says nothing of the
/// strict conditions (relative interiors, no other contact, no penetration): a translation
/// in it makes the CF's equalities hold, detect() decides the rest. Cost: O(#PCs) rational
/// equalities and a 3-column elimination. Throws Input_error for unknown elements.
Cf_translations cf_translations(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf,
                                const Quaternion& q);

/// One PC's share of cf_translations: its translational equalities at R(q), or why it has
/// none (status orientation_fails, with the reason). cf_translations is these, PC by PC
/// (stopping at the first that fails), stacked and solved by solve_translations; a caller
/// asking for many CFs made of the same PCs at one rotation (the hypotheses of one state)
/// keeps them.
struct Pc_translation_rows {
  Translations_status status = Translations_status::ok;
  std::string reason;
  std::vector<Translational_equality> rows;
};
Pc_translation_rows pc_translation_rows(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc,
                                        const Quaternion& q);
/// cf_translations from its PCs' rows, in cf's order (`rows[i]` for cf.pcs()[i]).
Cf_translations solve_translations(const Contact_formation& cf, const std::vector<const Pc_translation_rows*>& rows);

// --- rotations meeting one PC's orientation equalities ---------------------------------

enum class Rotation_status {
  found,                    ///< `bases` meet the PC's orientation equalities
  needs_algebraic_numbers,  ///< proved: no rational rotation meets them
  undecided                 ///< the exact decision was not attempted (numbers too large)
};
const char* to_string(Rotation_status s);

/// The rotations R meeting the orientation equalities of one PC (DESIGN.md §7), as
///   R = R(1, s1·world_axis) · R(base) · R(1, s2·body_axis)   for rational s1, s2
/// (a zero axis contributes nothing; R(1, s·0) is the identity). The rational rotations of
/// this form are dense in the PC's orientation set:
///  * f-f:       R n_A = −(|n_A|/|n_B|) n_B; world_axis n_B. Rational iff |n_A|·|n_B| ∈ Q.
///  * e-e-touch: R u_A = ±(|u_A|/|u_B|) u_B (two bases, one per sense); world_axis u_B.
///               Rational iff |u_A|·|u_B| ∈ Q.
///  * e-f:       R u_A ⊥ n_B; world_axis n_B, body_axis u_A. Rational iff the circle
///               {w ⊥ n_B, |w| = |u_A|} has a rational point (decided exactly: Legendre's
///               equation x² + N y² = M z², by Holzer's bound).
///  * f-e:       (R n_A)·u_B = 0; world_axis u_B, body_axis n_A; as e-f with (n_A, u_B).
///  * the other types have no orientation equality: `any` is true, bases = {identity}.
struct Orientation_family {
  Rotation_status status = Rotation_status::found;
  bool any = false;              ///< every rotation meets them (no orientation equality)
  std::vector<Quaternion> bases;  ///< status == found: one per connected component
  Vec3 world_axis;               ///< left factor's axis (B's frame), or zero
  Vec3 body_axis;                ///< right factor's axis (A's frame), or zero
  std::string reason;            ///< status != found: why
};

/// Inputs: the polyhedra and one PC. Exact; cost dominated, for e-f / f-e, by trial
/// division of the Legendre coefficients (≤ 10^12, else `undecided`) and a search bounded
/// by Holzer's theorem (≤ 4·10^6 steps, else `undecided`).
Orientation_family orientation_family(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc);

// --- sampling --------------------------------------------------------------------------

struct Sample_options {
  std::uint64_t seed = 1;
  std::size_t count = 16;          ///< samples wanted
  std::size_t max_attempts = 2000;  ///< proposals in all (each costs one detect() at most)
  /// Proposed rotations are rounded to rational quaternions with components of about this
  /// size (larger: finer spread, larger numbers).
  int rotation_resolution = 64;
  /// Random interior points use barycentric coordinates k/point_resolution.
  int point_resolution = 256;
  // sample_cf_near only:
  double initial_step = 0.5;  ///< rotation angle (radians) and translation (× A's size) of a step
  double max_step = 1.0;
  double min_step = 1.0 / 1024;  ///< below this the step size is reset to initial_step
  /// The walk is a tree: a step starts from a node of depth < max_depth (the start has
  /// depth 0), which bounds the bit growth of composed rotations.
  std::size_t max_depth = 12;
  /// Only rotations about lines that keep every equality of the CF at every parameter of
  /// the step (see Sample_step). When false, a step may also rotate about a line that
  /// keeps them only at its end (more spread, e.g. the rocking of a box in a V-groove;
  /// such steps are marked).
  bool keep_equalities_along = true;
};

enum class Sample_status {
  found,                    ///< `count` samples
  needs_algebraic_numbers,  ///< proved: the CF's orientation equalities need irrational rotations
  proved_infeasible,        ///< proved: no pose has this CF (an inadmissible PC, or the
                            ///< element convexity forbids it: neighbours.hpp, convexity_conflict)
  isolated,                 ///< sample_cf_near: no exact-keeping motion from the start (no
                            ///< keeping axis, no translation freedom); samples = {start}
  not_found_within_budget   ///< fewer than `count` within max_attempts (the samples found are kept)
};
const char* to_string(Sample_status s);

struct Sample_stats {
  std::size_t attempts = 0;
  std::size_t accepted = 0;
  std::size_t rejected_no_rotation = 0;     ///< the proposal met no orientation equality / no axis line
  std::size_t rejected_no_translation = 0;  ///< the translational equalities had no solution
  std::size_t rejected_separated = 0;       ///< detect(): separated
  std::size_t rejected_penetrating = 0;     ///< detect(): penetrating
  std::size_t rejected_other_cf = 0;        ///< detect(): contact with another CF (or a repeat)
  std::size_t step_shrinks = 0;             ///< sample_cf_near: rejections that shrank the step
};

/// One move of sample_cf_near: from the pose of node `parent` (−1: the start pose) to
///   translation_by(translation) ∘ rotation_about_axis(point, axis, parameter) ∘ parent
/// i.e. first the rotation about the world line through `point` along `axis` with
/// quaternion (1, parameter·axis) (tan(θ/2) = parameter·|axis|; none when axis is zero),
/// then the translation. When `equalities_kept_along` is true, every equality of the CF
/// holds exactly at every intermediate pose of both parts (the axis keeps the orientation
/// equalities, the line was solved so that every translational equality holds at five
/// parameters 0, s/4, s/2, 3s/4, s — which, each equality being a trigonometric polynomial
/// of degree ≤ 2 in the angle, makes it hold identically — and the translation lies in
/// the CF's translation directions). The strict conditions along the move are not
/// checked: that is the path certifier's work. In cstate-path/1 terms the rotation is a
/// segment with axis `axis`, end `parameter`, N(σ) = M(σ)(t_k − p) + (1 + σ²|a|²) p, and
/// the translation a segment with axis 0 and N(σ) = t + σ·translation, end 1.
struct Sample_step {
  long parent = -1;
  Vec3 axis;
  Vec3 point;
  Rational parameter;
  Vec3 translation;
  bool equalities_kept_along = true;
};

struct Sample_result {
  Sample_status status = Sample_status::not_found_within_budget;
  std::vector<Pose> samples;        ///< each verified: detect(a, b, pose) is contact with exactly cf
  std::vector<Sample_step> steps;   ///< sample_cf_near: steps[i] leads to samples[i]; empty otherwise
  Sample_stats stats;
  std::string reason;               ///< status != found: why (and what was tried)
};

/// Samples cf "from nothing". For a 1-PC CF: a rotation from orientation_family() spread by
/// random rational parameters (aimed, in doubles, so that A's element lies on B's side of
/// the contact: the normal cones of the two elements face each other), a random rational
/// point in the relative interior of each element (barycentric in a random triangle of a
/// face, inside an edge, the vertex), t = p_B − R p_A, then detect(). Every 1-PC CF that
/// has a pose gets samples within a budget that depends on how much of its region is free.
/// Multi-PC CFs: rotations from the first PC with orientation equalities (random spins and
/// the rational quarter and half turns), every PC's orientation equalities checked exactly,
/// t the exact projection of a point match onto cf_translations(); may end with
/// not_found_within_budget. Distinct samples only. Throws Precondition_error for the
/// empty CF, Input_error for unknown elements. One-sided: `found`, `needs_algebraic_numbers`
/// and `proved_infeasible` are proved; `not_found_within_budget` proves nothing.
Sample_result sample_cf(const Contact_body& a, const Contact_body& b, const Contact_formation& cf,
                        const Sample_options& options = {});

/// Samples cf near `from` (a pose with exactly this CF; Precondition_error otherwise) by a
/// random tree of exact moves (Sample_step): rotations about the CF's keeping axes
/// (keeping_axes(), or random integer axes when no PC has an orientation equality) through a
/// line solved exactly, then random translations in cf_translations() at the new rotation;
/// step sizes grow on acceptance and shrink on rejection (detect() decides). The samples
/// are distinct and different from `from`; all lie in the CF's region reachable from `from`
/// by the recorded moves (when equalities_kept_along holds for each, the moves keep the
/// CF's equalities exactly; whether they keep the CF is for the certifier).
Sample_result sample_cf_near(const Contact_body& a, const Contact_body& b, const Contact_formation& cf,
                             const Pose& from, const Sample_options& options = {});

}  // namespace cstate
