// tests/contact/lp_classifier.hpp — an independent classifier of the contact between two
// convex polyhedra, for the tests of detect(). It shares no predicate with contact/: it
// reads only the validated polyhedra (face planes and the face / edge / vertex incidences of
// kernel/polyhedron.hpp), the pose's exact rotation matrix, and answers with exact linear
// programs (CGAL::solve_linear_program over CGAL::Gmpzf on integer rows).
//
// Method. A placed by the pose and B are intersections of closed half-spaces, one per face:
// B's face f is n·x ≤ d (outward n); A's face f moves to n'·x ≤ d + n'·t with n' = R n (x =
// R y + t and n·y ≤ d give (R n)·(x − t) ≤ d). Each row is scaled to integers.
//  * Relation: maximize τ subject to n_i·x + τ ≤ d_i over every half-space of A and B. The
//    maximum is finite (A is bounded) and it is > 0 iff some x is strictly inside every
//    half-space (interiors meet: penetrating), = 0 iff the bodies meet but no interior point
//    is common (touching), < 0 iff they are disjoint (separated).
//  * Tightness: for a face plane (n, d) of A or B, every half-space holds on S = A ∩ B, so
//    n·x − d ≤ 0 on S, and the plane contains S iff min over S of n·x − d is 0 (it is < 0
//    otherwise). A plane that misses one known point of S (the optimum of the relation LP)
//    is not tight, without an LP.
//  * For touching convex bodies, S lies in the boundary of each, and the smallest face of A
//    containing S is the intersection of the tight faces of A: one tight face is that face;
//    two are an edge (a vertex of a 3-polytope lies on at least three faces); three or more
//    are a vertex (an edge lies on exactly two). The same for B.
//  * Edge and edge: S is a point (e-e-cross) or a segment of positive length along both
//    edges (e-e-touch); with u the direction of A's edge, S is a point iff min u·x = max u·x
//    over S.
// The contact formation of touching convex bodies is then the single PC (smallest face of A
// containing S, smallest face of B containing S), with the type from the two element kinds.
#pragma once

#include "cstate/contact/principal_contact.hpp"
#include "cstate/kernel/non_penetration.hpp"
#include "cstate/kernel/polyhedron.hpp"
#include "cstate/kernel/pose.hpp"

#include <optional>
#include <vector>

namespace cstate::test {

/// The convex bodies A (at pose_of_a) and B as exact half-spaces, ready for LPs.
class Lp_pair {
 public:
  /// Preconditions: a and b are convex (every edge convex; std::logic_error otherwise) and
  /// outlive this object (they are kept by reference; the pose is copied).
  Lp_pair(const Polyhedron& a, const Polyhedron& b, const Pose& pose_of_a);

  /// separated / touching / penetrating, from the sign of the maximal common slack.
  Relation relation() const;

  /// The single PC of the contact. Precondition: relation() == touching. Throws
  /// std::logic_error when the tight faces do not form a face of the body (an
  /// inconsistency: the test fails).
  Principal_contact principal_contact() const;

  /// Number of LPs solved so far (for the test's record).
  std::size_t lp_count() const { return lp_count_; }

  struct Row {
    std::vector<Integer> n;  // 3 coefficients
    Integer d;               // n·x ≤ d
  };

 private:
  const Polyhedron& a_;
  const Polyhedron& b_;
  Pose pose_;
  std::vector<Row> rows_;  // A's faces (in face order), then B's faces
  mutable std::size_t lp_count_ = 0;
  mutable std::optional<Relation> relation_;  // computed once, with
  mutable Vec3 x0_;                           // one point of A ∩ B when they meet
};

}  // namespace cstate::test
