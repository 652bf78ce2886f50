// cstate/contact/internal/detect_internal.hpp — detection internals for the contact
// library, its tests and benchmarks: the prepared data of a Contact_body, the touching pairs
// before the rules, a brute-force reference and the double build. Not a public API.
#pragma once

#include "cstate/contact/detect.hpp"
#include "cstate/contact/internal/world.hpp"
#include "cstate/kernel/internal/box_tree.hpp"

#include <vector>

namespace cstate::internal {

/// The one door to a Contact_body's prepared data (detect.cpp defines Impl).
struct Contact_body_access {
  static const Contact_body::Impl& impl(const Contact_body& b) { return *b.impl_; }
  /// The body's coordinates as integers over one denominator (world.hpp).
  static const Body_integers& integers(const Contact_body& b);
  /// The box tree over the body's elements in its own frame (items in element_list order:
  /// vertices, edges, faces).
  static const Box_tree& element_tree(const Contact_body& b);
  /// Per face, whether it is convex (one loop, never turning clockwise about its outward
  /// normal; exact).
  static const std::vector<char>& convex_faces(const Contact_body& b);
};

/// Every touching element pair (before the principal and concave rules), for tests and
/// analysis; `pose_of_a` must be non-penetrating.
std::vector<Principal_contact> touching_pairs(const Contact_body& a, const Contact_body& b, const Pose& pose_of_a,
                                              Detect_stats* stats = nullptr);
/// The same touching pairs by brute force: every element pair, exact integers only, no box
/// tree and no interval filter (a reference for tests of the filtered path; it shares the
/// incidence predicates, so it is no independent check of them).
std::vector<Principal_contact> touching_pairs_exhaustive(const Contact_body& a, const Contact_body& b,
                                                         const Pose& pose_of_a);
/// is_valid() through the current Detect_memo for (a, b) when there is one (the same memory
/// scope as detect's: a pose and a PC decided before are answered from it), else `compute`.
bool memoized_valid(const Contact_body& a, const Contact_body& b, const Principal_contact& pc, const Pose& pose_of_a,
                    bool (*compute)(const Contact_body&, const Contact_body&, const Principal_contact&, const Pose&));
/// The same algorithm with double arithmetic and no exact fallback (benchmarks only; NOT exact).
Detect_result detect_double(const Contact_body& a, const Contact_body& b, const Pose& pose_of_a);

}  // namespace cstate::internal
