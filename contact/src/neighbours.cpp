// The topological LCN / MCN relations of Xiao & Ji §2.2 (neighbours.hpp). Pure topology:
// the boundary relation of the elements and their convexity; no coordinates are read.
//
// Reading of the paper's LCN CF definition ("for every PC in CF_j, it either belongs to CF_i
// or is an LCN PC of a unique PC in CF_i, and no two PCs in CF_j are LCN PCs of the same PC
// in CF_i"): CF_j is an LCN CF of CF_i iff 0 < |CF_j| ≤ |CF_i|, CF_j ≠ CF_i, and there is an
// injective assignment of CF_j's PCs to PCs of CF_i in which every PC is assigned to itself
// (when it belongs to CF_i) or to a PC of CF_i of which it is an LCN PC. The assignment
// makes "unique" precise: each relaxed PC has its own parent, no parent is used twice, and a
// kept PC uses up itself (so {f-f(f,g), e-f(e,g)} with e bounding f is not an LCN CF of
// {f-f(f,g), X}: both would need f-f(f,g)). A PC of CF_i that no PC of CF_j is assigned to
// is dropped. lcn_cfs enumerates exactly these CFs: per PC of CF_i keep / drop / replace by
// one of its LCN PCs (any assignment is such a choice and every choice gives an
// assignment), with the results deduplicated.
#include "cstate/contact/neighbours.hpp"

#include "cstate/kernel/error.hpp"
#include "cstate/kernel/number.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/max_cardinality_matching.hpp>

#include <algorithm>
#include <functional>
#include <optional>
#include <set>
#include <string>

namespace cstate {
namespace {

/// The PCs an element pair can form: one type, or for edge–edge both e-e-cross and
/// e-e-touch; only the admissible ones (is_admissible).
void add_pcs_of_pair(const Polyhedron& a, const Polyhedron& b, const Element_ref& ra, const Element_ref& rb,
                     std::vector<Principal_contact>& out) {
  auto add = [&](Pc_type t) {
    const Principal_contact pc{t, ra.index, rb.index};
    if (is_admissible(a, b, pc)) out.push_back(pc);
  };
  if (ra.kind == Element_kind::edge && rb.kind == Element_kind::edge) {
    add(Pc_type::e_e_cross);
    add(Pc_type::e_e_touch);
  } else {
    add(pc_type_of(ra.kind, rb.kind));
  }
}

void canonicalize(std::vector<Principal_contact>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

void check_pc(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc) {
  a.check(pc.a_ref());
  b.check(pc.b_ref());
}

bool same_pair(const Element_pair& p, const Element_ref& a, const Element_ref& b) { return p.a == a && p.b == b; }

/// Can every left node be matched to a distinct right node along `allowed`? A maximum
/// cardinality matching (Boost.Graph, Edmonds) of the bipartite graph left ∪ right.
bool perfect_left_matching(const std::vector<std::vector<int>>& allowed, int right_count) {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  const auto left = allowed.size();
  Graph g(left + static_cast<std::size_t>(right_count));
  for (std::size_t l = 0; l < left; ++l)
    for (int r : allowed[l]) boost::add_edge(l, left + static_cast<std::size_t>(r), g);
  std::vector<Graph::vertex_descriptor> mate(boost::num_vertices(g));
  boost::edmonds_maximum_cardinality_matching(g, mate.data());
  return boost::matching_size(g, mate.data()) == left;
}

}  // namespace

namespace {

std::string kind_of(const Polyhedron& p, const Element_ref& r) {
  if (r.kind == Element_kind::edge) return p.edge(r.index).convex ? "convex edge" : "concave edge";
  if (r.kind == Element_kind::vertex) return std::string(to_string(p.vertex(r.index).kind)) + " vertex";
  return "face";
}

bool not_concave_vertex(const Polyhedron& p, const Element_ref& r) {
  return p.vertex(r.index).kind != Vertex_kind::concave;
}

std::string refusal(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc, const char* needs,
                    const char* rule) {
  return to_string(pc) + " cannot be a principal contact: " + to_string(pc.a_ref()) + " is a " + kind_of(a, pc.a_ref()) +
         " and " + to_string(pc.b_ref()) + " a " + kind_of(b, pc.b_ref()) + ", but " + to_string(pc.type) + " needs " +
         needs + " (contact/README.md, " + rule + ")";
}

}  // namespace

std::optional<std::string> inadmissibility_reason(const Polyhedron& a, const Polyhedron& b,
                                                  const Principal_contact& pc) {
  check_pc(a, b, pc);
  const Element_ref ra = pc.a_ref(), rb = pc.b_ref();
  bool ok = true;
  const char* needs = "";
  switch (pc.type) {
    case Pc_type::e_e_touch: ok = a.is_convex(ra) && b.is_convex(rb); needs = "both edges convex"; break;
    case Pc_type::v_v: ok = a.is_convex(ra) && b.is_convex(rb); needs = "both vertices convex"; break;
    case Pc_type::e_v:
      ok = a.is_convex(ra) && not_concave_vertex(b, rb);
      needs = "a convex edge and a convex or saddle vertex";
      break;
    case Pc_type::v_e:
      ok = not_concave_vertex(a, ra) && b.is_convex(rb);
      needs = "a convex or saddle vertex and a convex edge";
      break;
    default: break;  // non-degenerate types: any elements
  }
  if (ok) return std::nullopt;
  return refusal(a, b, pc, needs, "PC vocabulary");
}

std::optional<std::string> convexity_conflict(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc) {
  if (auto why = inadmissibility_reason(a, b, pc)) return why;
  const Element_ref ra = pc.a_ref(), rb = pc.b_ref();
  bool ok = true;
  const char* needs = "";
  switch (pc.type) {
    case Pc_type::f_e: ok = b.is_convex(rb); needs = "B's edge convex"; break;
    case Pc_type::e_f: ok = a.is_convex(ra); needs = "A's edge convex"; break;
    case Pc_type::f_v: ok = not_concave_vertex(b, rb); needs = "B's vertex convex or saddle"; break;
    case Pc_type::v_f: ok = not_concave_vertex(a, ra); needs = "A's vertex convex or saddle"; break;
    case Pc_type::e_e_cross: ok = a.is_convex(ra) && b.is_convex(rb); needs = "both edges convex"; break;
    default: break;
  }
  if (ok) return std::nullopt;
  return refusal(a, b, pc, needs, "local applicability");
}

bool convexity_allows(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc) {
  return !convexity_conflict(a, b, pc).has_value();
}

bool is_admissible(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc) {
  return !inadmissibility_reason(a, b, pc).has_value();
}

void check_admissible(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf) {
  for (const auto& pc : cf.pcs())
    if (auto why = inadmissibility_reason(a, b, pc)) throw Input_error(*why);
}

namespace {
void require_admissible(const char* who, const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf) {
  for (const auto& pc : cf.pcs())
    if (auto why = inadmissibility_reason(a, b, pc)) throw Precondition_error(std::string(who) + ": " + *why);
}
}  // namespace

std::vector<Principal_contact> lcn_pcs(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc) {
  if (!is_admissible(a, b, pc)) return {};
  std::vector<Principal_contact> out;
  for (const auto& x : a.boundary(pc.a_ref())) add_pcs_of_pair(a, b, x, pc.b_ref(), out);
  for (const auto& y : b.boundary(pc.b_ref())) add_pcs_of_pair(a, b, pc.a_ref(), y, out);
  canonicalize(out);
  return out;
}

// The converse of lcn_pcs: the candidates (one element replaced by an element it bounds) are
// kept only when pc is among their LCN PCs, so q ∈ mcn_pcs(p) ⇔ p ∈ lcn_pcs(q) exactly, for
// all PCs p, q (an inadmissible PC has neither LCN nor MCN PCs, and is never produced).
std::vector<Principal_contact> mcn_pcs(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc) {
  if (!is_admissible(a, b, pc)) return {};
  std::vector<Principal_contact> candidates;
  for (const auto& x : a.cofaces(pc.a_ref())) add_pcs_of_pair(a, b, x, pc.b_ref(), candidates);
  for (const auto& y : b.cofaces(pc.b_ref())) add_pcs_of_pair(a, b, pc.a_ref(), y, candidates);
  canonicalize(candidates);
  std::vector<Principal_contact> out;
  for (const auto& q : candidates) {
    const auto l = lcn_pcs(a, b, q);
    if (std::binary_search(l.begin(), l.end(), pc)) out.push_back(q);
  }
  return out;
}

Lcn_test::Lcn_test(const Polyhedron& a, const Polyhedron& b, Contact_formation cf) : a_(&a), b_(&b), cf_(std::move(cf)) {
  for (const auto& pc : cf_.pcs()) check_pc(a, b, pc);
  admissible_ = std::all_of(cf_.pcs().begin(), cf_.pcs().end(),
                            [&](const Principal_contact& pc) { return is_admissible(a, b, pc); });
  if (!admissible_) return;
  relaxed_.reserve(cf_.size());
  for (const auto& pc : cf_.pcs()) relaxed_.push_back(lcn_pcs(a, b, pc));
}

bool Lcn_test::operator()(const Contact_formation& lcn) const {
  const Polyhedron& a = *a_;
  const Polyhedron& b = *b_;
  for (const auto& pc : lcn.pcs()) check_pc(a, b, pc);
  const auto admissible = [&](const Principal_contact& pc) { return is_admissible(a, b, pc); };
  if (!std::all_of(lcn.pcs().begin(), lcn.pcs().end(), admissible) || !admissible_) return false;
  if (lcn.empty() || lcn.size() > cf_.size() || lcn == cf_) return false;
  std::vector<std::vector<int>> allowed(lcn.size());
  for (std::size_t i = 0; i < lcn.size(); ++i) {
    const auto& p = lcn.pcs()[i];
    for (std::size_t j = 0; j < cf_.size(); ++j)
      if (cf_.pcs()[j] == p || std::binary_search(relaxed_[j].begin(), relaxed_[j].end(), p))
        allowed[i].push_back(static_cast<int>(j));
    if (allowed[i].empty()) return false;
  }
  return perfect_left_matching(allowed, static_cast<int>(cf_.size()));
}

bool is_lcn_cf(const Polyhedron& a, const Polyhedron& b, const Contact_formation& lcn, const Contact_formation& cf) {
  // lcn's element ids are checked first, as before (the error names the first bad PC).
  for (const auto& pc : lcn.pcs()) check_pc(a, b, pc);
  return Lcn_test(a, b, cf)(lcn);
}

std::vector<Contact_formation> lcn_cfs(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf,
                                       const Lcn_options& options) {
  require_admissible("lcn_cfs", a, b, cf);
  const std::size_t limit = options.limit;
  const std::size_t n = cf.size();
  // Option k of PC i: 0 keep, 1 drop, 2 + j replace by its j-th LCN PC.
  std::vector<std::vector<Principal_contact>> relaxed;
  Integer count = 1;  // exact, cannot overflow
  for (const auto& pc : cf.pcs()) {
    relaxed.push_back(lcn_pcs(a, b, pc));
    count *= static_cast<unsigned long>(2 + relaxed.back().size());
  }
  if (count > Integer(std::to_string(limit)))
    throw Precondition_error("lcn_cfs: '" + to_string(cf) + "' has more than " + std::to_string(limit) +
                             " keep/drop/relax choices (the product over its PCs of 2 + its LCN PC count)");
  std::set<Contact_formation> found;
  if (n == 0) return {};
  std::vector<std::size_t> choice(n, 0);
  for (;;) {
    // next choice (odometer); the all-keep start is skipped by incrementing first
    std::size_t i = 0;
    while (i < n && ++choice[i] == 2 + relaxed[i].size()) choice[i++] = 0;
    if (i == n) break;
    std::vector<Principal_contact> pcs;
    for (std::size_t k = 0; k < n; ++k) {
      if (choice[k] == 0) pcs.push_back(cf.pcs()[k]);
      else if (choice[k] >= 2) pcs.push_back(relaxed[k][choice[k] - 2]);
    }
    if (pcs.empty()) continue;
    found.insert(Contact_formation(std::move(pcs)));
  }
  std::vector<Contact_formation> out;
  const Lcn_test is_lcn(a, b, cf);  // cf's relaxations computed once for all candidates
  for (const auto& c : found)
    if (is_lcn(c)) out.push_back(c);
  return out;
}

std::vector<Contact_formation> mcn_cfs(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf,
                                       const std::vector<Element_pair>& candidates, const Mcn_options& options) {
  require_admissible("mcn_cfs", a, b, cf);
  const std::size_t max_added = cf.empty() ? 1 : options.max_added, limit = options.limit;
  for (const auto& c : candidates) {
    a.check(c.a);
    b.check(c.b);
  }
  auto is_candidate = [&](const Principal_contact& pc) {
    return std::any_of(candidates.begin(), candidates.end(),
                       [&](const Element_pair& p) { return same_pair(p, pc.a_ref(), pc.b_ref()); });
  };
  // Per PC of cf: option 0 keep, 1 + j replace by its j-th candidate MCN PC.
  const std::size_t n = cf.size();
  std::vector<std::vector<Principal_contact>> upgraded;
  Integer count = 1;  // exact, cannot overflow
  for (const auto& pc : cf.pcs()) {
    std::vector<Principal_contact> u;
    for (const auto& q : mcn_pcs(a, b, pc))
      if (is_candidate(q)) u.push_back(q);
    count *= static_cast<unsigned long>(1 + u.size());
    upgraded.push_back(std::move(u));
  }
  // PCs that may be added: every valid type of every candidate pair, not already in cf.
  std::vector<Principal_contact> addable;
  for (const auto& c : candidates) add_pcs_of_pair(a, b, c.a, c.b, addable);
  canonicalize(addable);
  addable.erase(std::remove_if(addable.begin(), addable.end(), [&](const Principal_contact& p) { return cf.contains(p); }),
                addable.end());
  // Number of subsets of `addable` of size ≤ max_added.
  Integer subsets = 0, binom = 1;
  const std::size_t n_add = addable.size();
  for (std::size_t k = 0; k <= std::min(max_added, n_add); ++k) {
    if (k > 0) binom = binom * static_cast<unsigned long>(n_add - k + 1) / static_cast<unsigned long>(k);  // C(N, k)
    subsets += binom;
  }
  count *= subsets;
  if (count > Integer(std::to_string(limit)))
    throw Precondition_error("mcn_cfs: '" + to_string(cf) + "' has more than " + std::to_string(limit) +
                             " upgrade/add choices with the given candidates");

  std::set<Contact_formation> found;
  std::vector<std::size_t> choice(n, 0);
  std::vector<std::size_t> added;  // increasing indices into `addable`
  std::function<void(std::size_t)> visit_additions = [&](std::size_t from) {
    std::vector<Principal_contact> pcs;
    for (std::size_t k = 0; k < n; ++k) pcs.push_back(choice[k] == 0 ? cf.pcs()[k] : upgraded[k][choice[k] - 1]);
    for (std::size_t i : added) pcs.push_back(addable[i]);
    Contact_formation r(std::move(pcs));
    if (r != cf) found.insert(std::move(r));
    if (added.size() == max_added) return;
    for (std::size_t i = from; i < addable.size(); ++i) {
      added.push_back(i);
      visit_additions(i + 1);
      added.pop_back();
    }
  };
  for (;;) {
    visit_additions(0);
    std::size_t i = 0;
    while (i < n && ++choice[i] == 1 + upgraded[i].size()) choice[i++] = 0;
    if (i == n) break;
  }
  std::vector<Contact_formation> out;
  for (const auto& r : found)
    // From free space (cf = none) the MCN CFs are the first contacts: single PCs.
    if (cf.empty() ? r.size() == 1 : is_lcn_cf(a, b, cf, r)) out.push_back(r);
  return out;
}

}  // namespace cstate
