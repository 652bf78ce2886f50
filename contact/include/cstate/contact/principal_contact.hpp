// cstate/contact/principal_contact.hpp — principal contacts (PCs) and contact formations
// (CFs), the topological vocabulary of the paper (Xiao & Ji, §2.1).
//
// A PC is (type, element of A, element of B). The ten types are named with A's element
// first: f-f, f-e, e-f, f-v, v-f, e-e-cross, e-v, v-e, v-v, e-e-touch (the last four are
// the degenerate ones). A CF is a set of PCs, kept sorted in the canonical order (type in
// the order just listed, then A's element, then B's element) and without duplicates.
//
// Text form of a PC: "type(a,b)", e.g. "v-f(v3,f1)". Text form of a CF: its PCs in
// canonical order joined by " + ", e.g. "f-f(f0,f5) + e-f(e3,f2)"; the empty CF is "none".
// The parser accepts any order and white space and canonicalizes.
#pragma once

#include "cstate/kernel/polyhedron.hpp"

#include <compare>
#include <string>
#include <string_view>
#include <vector>

namespace cstate {

enum class Pc_type { f_f, f_e, e_f, f_v, v_f, e_e_cross, e_v, v_e, v_v, e_e_touch };

inline constexpr Pc_type all_pc_types[] = {Pc_type::f_f, Pc_type::f_e,       Pc_type::e_f, Pc_type::f_v,
                                           Pc_type::v_f, Pc_type::e_e_cross, Pc_type::e_v, Pc_type::v_e,
                                           Pc_type::v_v, Pc_type::e_e_touch};

/// "f-f", "e-e-cross", ...
const char* to_string(Pc_type t);
/// Parses a type name. Throws Input_error naming the token.
Pc_type parse_pc_type(std::string_view s);

/// Element kinds a type relates: (kind of A's element, kind of B's element).
Element_kind a_kind(Pc_type t);
Element_kind b_kind(Pc_type t);
/// true for e-v, v-e, v-v, e-e-touch (no contact plane).
bool is_degenerate(Pc_type t);
/// The type for a pair of element kinds; for edge–edge, `touch` selects e-e-touch.
Pc_type pc_type_of(Element_kind a, Element_kind b, bool touch = false);
/// The same type with the roles of A and B exchanged (f-e <-> e-f, ...).
Pc_type mirrored(Pc_type t);

struct Principal_contact {
  Pc_type type = Pc_type::v_f;
  int a = 0;  ///< index of A's element (its kind is a_kind(type))
  int b = 0;  ///< index of B's element

  Element_ref a_ref() const { return {a_kind(type), a}; }
  Element_ref b_ref() const { return {b_kind(type), b}; }

  friend bool operator==(const Principal_contact&, const Principal_contact&) = default;
  friend auto operator<=>(const Principal_contact&, const Principal_contact&) = default;
};

/// "v-f(v3,f1)".
std::string to_string(const Principal_contact& pc);
/// Parses "type(a,b)". Throws Input_error. The elements are checked against a and b when
/// given (non-null): "model 'box.off' has no element e99 (it has 12 edges)".
Principal_contact parse_principal_contact(std::string_view s, const Polyhedron* a = nullptr,
                                          const Polyhedron* b = nullptr);

/// A contact formation: a canonical (sorted, duplicate-free) set of PCs.
class Contact_formation {
 public:
  Contact_formation() = default;
  /// Sorts and removes duplicates.
  explicit Contact_formation(std::vector<Principal_contact> pcs);

  const std::vector<Principal_contact>& pcs() const { return pcs_; }
  std::size_t size() const { return pcs_.size(); }
  bool empty() const { return pcs_.empty(); }
  bool contains(const Principal_contact& pc) const;

  friend bool operator==(const Contact_formation&, const Contact_formation&) = default;
  friend auto operator<=>(const Contact_formation& x, const Contact_formation& y) { return x.pcs_ <=> y.pcs_; }

 private:
  std::vector<Principal_contact> pcs_;
};

/// "f-f(f0,f5) + e-f(e3,f2)", or "none".
std::string to_string(const Contact_formation& cf);
/// Parses the text form (PCs separated by '+', any order). Throws Input_error with the
/// offending part; element ids are checked against the models when given.
Contact_formation parse_contact_formation(std::string_view s, const Polyhedron* a = nullptr,
                                          const Polyhedron* b = nullptr);

/// The CF with A and B exchanged: every PC mirrored (a and b swapped), re-sorted.
Contact_formation mirrored(const Contact_formation& cf);

}  // namespace cstate
