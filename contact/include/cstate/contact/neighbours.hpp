// cstate/contact/neighbours.hpp — the topological LCN / MCN relations of Xiao & Ji §2.2.
// Pure topology: element boundary relations and element convexity, no geometry.
//
//  * LCN PC of a PC: one contacting element replaced by one of its boundary elements
//    (a face by one of its edges or vertices, an edge by one of its two vertices). An
//    edge–edge result can be e-e-cross or e-e-touch; both are listed (geometry decides).
//    Degenerate types (e-v, v-e, v-v, e-e-touch) are listed only between convex elements
//    (convex edges, convex vertices), as the paper characterizes them.
//  * MCN PC: the converse — one element replaced by an element it bounds.
//  * LCN CF of CF_i: a nonempty CF_j ≠ CF_i with no more PCs, every PC of which is a PC of
//    CF_i or an LCN PC of a unique PC of CF_i, no two of its PCs relaxing the same PC of
//    CF_i. (PCs of CF_i may be dropped.)
//  * MCN CF: CF_i is an MCN CF of CF_j iff CF_j is an LCN CF of CF_i.
#pragma once

#include "cstate/contact/principal_contact.hpp"

#include <cstddef>
#include <vector>

namespace cstate {

/// The LCN PCs of pc, canonical order, no duplicates.
std::vector<Principal_contact> lcn_pcs(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc);

/// The MCN PCs of pc, canonical order, no duplicates.
std::vector<Principal_contact> mcn_pcs(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc);

/// true iff `lcn` is an LCN CF of `cf` (the definition above).
bool is_lcn_cf(const Polyhedron& a, const Polyhedron& b, const Contact_formation& lcn, const Contact_formation& cf);

/// Every LCN CF of cf, in canonical (sorted) order. Throws Precondition_error when there
/// would be more than `limit` (the count is a product over PCs; see contact/README.md).
std::vector<Contact_formation> lcn_cfs(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf,
                                       std::size_t limit = 1000000);

/// Candidate element pairs for MCN hypotheses (e.g. elements found near each other).
struct Element_pair {
  Element_ref a, b;
};

/// The MCN CFs of cf that use only the given candidate pairs for the PCs they add or
/// upgrade: each PC of cf is kept or replaced by an MCN PC whose elements form a candidate
/// pair, and up to `max_added` PCs made of candidate pairs (of any valid type) are added;
/// at least one change. Canonical order; each result r satisfies is_lcn_cf(cf, r).
std::vector<Contact_formation> mcn_cfs(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf,
                                       const std::vector<Element_pair>& candidates, std::size_t max_added = 1,
                                       std::size_t limit = 1000000);

}  // namespace cstate
