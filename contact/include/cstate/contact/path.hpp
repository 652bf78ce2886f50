// cstate/contact/path.hpp — motion paths of A (DESIGN.md §8; JSON form "cstate-path/1" in
// contact/README.md, "Paths", and io/json.hpp).
//
// A path is a start pose with its claimed CF and a list of segments. Segment k starts at
// pose (q_k, t_k): the start pose, or where segment k − 1 ended. For σ in [0, S], S > 0:
//   q(σ) = (1, σ·a) ⊗ (1, σ·b) ⊗ q_base     (Hamilton products; a = 0 or b = 0: that factor
//                                          is 1; both zero keep the rotation),
//   t(σ) = N(σ) / (D(σ) E(σ)),   D(σ) = (1 + σ²|a|²)(1 + σ²|b|²),   N_i(σ) = Σ_j c_ij σ^j,
//   E(σ) = Σ_j e_j σ^j (1 when no coefficient is given; positive on all of [0, S]),
// with q_base = q_k and N(0) = t_k for a forward segment, traversed from σ = 0 to S; and
// q_base = (1, −S·b) ⊗ (1, −S·a) ⊗ q_k and N(S) / D(S) = t_k for a reversed one, traversed
// from σ = S down to 0. With b = 0 the segment turns about the fixed axis a; with both, the
// turn about b (a world direction at the segment's start) is followed by the turn about a,
// both with σ: a turn about a moving axis (the compound turns of relax.hpp, which keep an
// edge flush with a face while the body tilts both ways). A translation denominator E lets
// the translation be solved from a CF's equalities whose coefficients turn with the body (a
// crossing of edges: the coupled motions of connect(), relax.hpp). `cf` is claimed for every σ in the open interval (0, S), `end_cf` at the
// end of the traversal (σ = S forward, σ = 0 reversed). Flipping `reversed` on the same
// data traverses the same curve backwards, so reversing a path is exact (reversed()).
//
// Every pose on a segment is exact: rational σ gives a rational quaternion and translation.
#pragma once

#include "cstate/contact/principal_contact.hpp"
#include "cstate/kernel/pose.hpp"

#include <array>
#include <optional>
#include <vector>

namespace cstate {

struct Path_segment {
  Vec3 axis;                               ///< a; the zero vector keeps the rotation
  Vec3 inner_axis;                         ///< b, turned about first; zero: none (a fixed-axis turn)
  Rational length = 1;                     ///< S > 0
  std::array<std::vector<Rational>, 3> t;  ///< N_i(σ) = Σ_j t[i][j] σ^j (each nonempty)
  std::vector<Rational> t_den;             ///< E(σ) = Σ_j t_den[j] σ^j, > 0 on [0, S]; empty: 1
  Contact_formation cf;                    ///< claimed on (0, S)
  std::optional<Contact_formation> end_cf; ///< at the end of the traversal; none: `cf`
  bool reversed = false;

  /// The CF claimed at the end of the traversal.
  const Contact_formation& final_cf() const { return end_cf ? *end_cf : cf; }
};

struct Contact_path {
  Pose start;
  Contact_formation start_cf;  ///< claimed at the start pose
  std::vector<Path_segment> segments;
};

/// The curve of a segment as traversed from a given pose: q(σ) = (1, σa) ⊗ (1, σb) ⊗ base
/// and t(σ).
struct Segment_curve {
  Quaternion base;
  Vec3 axis;
  Vec3 inner_axis;
  std::array<std::vector<Rational>, 3> t;
  std::vector<Rational> t_den;  ///< E(σ); empty: 1
  Rational length;
  bool reversed = false;

  /// The pose at parameter σ (any rational; the segment is σ in [0, length]).
  Pose at(const Rational& sigma) const;
  /// Whether the rotation changes along the curve (a or b nonzero).
  bool turns() const { return !axis.is_zero() || !inner_axis.is_zero(); }
  /// σ where the traversal starts / ends (0 and S, or S and 0 when reversed).
  Rational start_parameter() const { return reversed ? length : Rational(0); }
  Rational end_parameter() const { return reversed ? Rational(0) : length; }
};

/// The curve of `seg` traversed from `from`. Throws Input_error when S ≤ 0, a numerator
/// is empty, or the translation denominator E is not positive on all of [0, S] (decided
/// exactly).
Segment_curve curve_from(const Pose& from, const Path_segment& seg);

/// Whether Σ_j e[j] σ^j is positive at every σ in [0, S] (exact; a segment's translation
/// denominator must be).
bool positive_on(const std::vector<Rational>& e, const Rational& S);

/// The pose where the curve of `seg`, traversed from `from`, starts: `from` itself when the
/// segment is continuous; compare with `from` to find a discontinuity.
Pose traversal_start(const Pose& from, const Path_segment& seg);
/// The pose where it ends.
Pose traversal_end(const Pose& from, const Path_segment& seg);

/// The poses where each segment starts: poses[k] is segment k's (q_k, t_k); poses[n] is the
/// end of the path. Segment k's start is the end of segment k − 1's curve.
std::vector<Pose> segment_start_poses(const Contact_path& path);

/// The same motion backwards: starts where `path` ends, with the CF claimed there, each
/// segment in reverse order and with its flag flipped; segment k's new end CF is the CF
/// claimed where the original segment k started. Exact.
Contact_path reversed(const Contact_path& path);

/// The path of the whole scene moved by the rigid motion g (B moved by g as well): every
/// pose p becomes g ∘ p; segment axes become R_g a, R_g b and numerators R_g N(σ) + D(σ) E(σ) t_g.
/// Element ids and CFs are unchanged. Exact.
Contact_path moved(const Contact_path& path, const Pose& g);

// ---- segment builders (all exact) ------------------------------------------------------

/// Rotation about the line through p with direction a, from pose `from`, for σ in [0, S]:
/// N(σ) = M(σ)(t_k − p) + (1 + σ²|a|²) p, M the numerator matrix of R(1, σa), so
/// tan(θ/2) = σ|a|. Throws Input_error if a is zero or S ≤ 0.
Path_segment rotation_segment(const Pose& from, const Vec3& p, const Vec3& a, const Rational& S,
                              Contact_formation cf, std::optional<Contact_formation> end_cf = std::nullopt);
/// Translation t(σ) = t_k + σ d for σ in [0, S] (rotation kept).
Path_segment translation_segment(const Pose& from, const Vec3& d, const Rational& S, Contact_formation cf,
                                 std::optional<Contact_formation> end_cf = std::nullopt);
/// A rotation about the line through p with direction a combined with a translation σ·d
/// (a screw when d ∥ a): N(σ) = M(σ)(t_k − p) + (1 + σ²|a|²)(p + σ d).
Path_segment screw_segment(const Pose& from, const Vec3& p, const Vec3& a, const Vec3& d, const Rational& S,
                           Contact_formation cf, std::optional<Contact_formation> end_cf = std::nullopt);
/// A rotation (1, σa) ⊗ q_k with a moving anchor: the material point of A that is at world
/// point c at the start, displaced within A by w (expressed in the start's world frame:
/// R_k X(σ) = c − t_k + σ w), is at world point c + σ d. So
/// N(σ) = (1 + σ²|a|²)(c + σ d) − M(σ)(c − t_k + σ w), cubic in σ; a may be zero (then a
/// translation). screw_segment is the case w = 0. CF-compliant motions keep a contact point
/// of a PC on both elements this way (relax.hpp, connect). Throws Input_error if S ≤ 0.
Path_segment anchored_segment(const Pose& from, const Vec3& c, const Vec3& a, const Vec3& w, const Vec3& d,
                              const Rational& S, Contact_formation cf,
                              std::optional<Contact_formation> end_cf = std::nullopt);

}  // namespace cstate
