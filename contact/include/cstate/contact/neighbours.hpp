// cstate/contact/neighbours.hpp — the topological LCN / MCN relations of Xiao & Ji §2.2.
// Pure topology: element boundary relations and element convexity, no geometry.
//
//  * The PC vocabulary (is_admissible): every non-degenerate PC, and the degenerate PCs that
//    the concave rule of detect() can leave: e-e-touch and v-v between convex elements,
//    e-v / v-e of a convex edge and a convex or saddle vertex (contact/README.md). detect()
//    returns only admissible PCs.
//  * A stricter necessary condition (convexity_allows): whether the tangent cones of the two
//    elements leave room for the PC at all (an e-f needs a convex edge, a v-f a vertex that is
//    not concave, an e-e-cross two convex edges, ...). A pruning filter for hypotheses, not
//    part of the relations.
//  * LCN PC of an admissible PC: an admissible PC with one contacting element replaced by
//    one of its boundary elements (a face by one of its edges or vertices, an edge by one of
//    its two vertices). An edge–edge result can be e-e-cross or e-e-touch; both are listed
//    (geometry decides).
//  * MCN PC: the converse — one element replaced by an element it bounds. lcn_pcs and
//    mcn_pcs are exact inverses; an inadmissible PC has neither.
//  * LCN CF of CF_i: a nonempty CF_j ≠ CF_i with no more PCs, every PC of which is a PC of
//    CF_i or an LCN PC of a unique PC of CF_i, no two of its PCs relaxing the same PC of
//    CF_i. (PCs of CF_i may be dropped.)
//  * MCN CF: CF_i is an MCN CF of CF_j iff CF_j is an LCN CF of CF_i. The MCN CFs of the
//    empty CF (free space) are the single admissible PCs: the first contacts.
#pragma once

#include "cstate/contact/principal_contact.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace cstate {

/// Why pc cannot be a principal contact (element convexity, contact/README.md), or nullopt
/// when it is admissible. Throws Input_error when an element does not exist.
std::optional<std::string> inadmissibility_reason(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc);
/// !inadmissibility_reason(a, b, pc).
bool is_admissible(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc);
/// Throws Input_error with the reason for the first inadmissible PC of cf.
void check_admissible(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf);

/// Why pc cannot hold at any non-penetrating configuration by the convexity of its elements
/// (a necessary condition; includes inadmissibility), or nullopt.
std::optional<std::string> convexity_conflict(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc);
/// !convexity_conflict(a, b, pc).
bool convexity_allows(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc);

/// The LCN PCs of pc, canonical order, no duplicates (none when pc is inadmissible).
std::vector<Principal_contact> lcn_pcs(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc);

/// The MCN PCs of pc, canonical order, no duplicates (none when pc is inadmissible).
std::vector<Principal_contact> mcn_pcs(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc);

/// true iff `lcn` is an LCN CF of `cf` (the definition above); false when either holds an
/// inadmissible PC.
bool is_lcn_cf(const Polyhedron& a, const Polyhedron& b, const Contact_formation& lcn, const Contact_formation& cf);

/// is_lcn_cf against one fixed CF: its PCs' admissibility and LCN PCs are computed once, and
/// each call tests one candidate (the same answers, the same errors for bad element ids).
/// For checking many candidates against one state's CF (relax checks each hypothesis). The
/// polyhedra must outlive it.
class Lcn_test {
 public:
  Lcn_test(const Polyhedron& a, const Polyhedron& b, Contact_formation cf);
  /// is_lcn_cf(a, b, lcn, cf).
  bool operator()(const Contact_formation& lcn) const;

 private:
  const Polyhedron* a_;
  const Polyhedron* b_;
  Contact_formation cf_;
  bool admissible_ = true;                              // every PC of cf
  std::vector<std::vector<Principal_contact>> relaxed_;  // lcn_pcs of each PC of cf
};

struct Lcn_options {
  /// Refuse (Precondition_error) when the keep/drop/relax choices exceed this many.
  std::size_t limit = 1000000;
};

/// Every LCN CF of cf, in canonical (sorted) order. Throws Precondition_error when cf holds
/// an inadmissible PC, or when there would be more than options.limit choices (the count is
/// a product over PCs; see contact/README.md).
std::vector<Contact_formation> lcn_cfs(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf,
                                       const Lcn_options& options = {});

/// Candidate element pairs for MCN hypotheses (e.g. elements found near each other).
struct Element_pair {
  Element_ref a, b;
};

struct Mcn_options {
  /// At most this many PCs added to the CF (ignored from the empty CF: one).
  std::size_t max_added = 1;
  /// Refuse (Precondition_error) when the upgrade/add choices exceed this many.
  std::size_t limit = 1000000;
};

/// The MCN CFs of cf that use only the given candidate pairs for the PCs they add or
/// upgrade: each PC of cf is kept or replaced by an MCN PC whose elements form a candidate
/// pair, and up to `max_added` PCs made of candidate pairs (of any admissible type) are
/// added; at least one change. Canonical order; each result r satisfies is_lcn_cf(cf, r).
/// From the empty CF: every admissible single PC of the candidate pairs.
/// Throws Precondition_error when cf holds an inadmissible PC or past options.limit.
std::vector<Contact_formation> mcn_cfs(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf,
                                       const std::vector<Element_pair>& candidates, const Mcn_options& options = {});

}  // namespace cstate
