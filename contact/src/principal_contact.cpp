// PC / CF model, canonical order, text and JSON forms.
#include "cstate/contact/principal_contact.hpp"

#include "cstate/kernel/error.hpp"


#include <algorithm>

namespace cstate {
namespace {

struct Type_info {
  Pc_type type;
  const char* name;
  Element_kind a, b;
  bool degenerate;
};

constexpr Type_info infos[] = {
    {Pc_type::f_f, "f-f", Element_kind::face, Element_kind::face, false},
    {Pc_type::f_e, "f-e", Element_kind::face, Element_kind::edge, false},
    {Pc_type::e_f, "e-f", Element_kind::edge, Element_kind::face, false},
    {Pc_type::f_v, "f-v", Element_kind::face, Element_kind::vertex, false},
    {Pc_type::v_f, "v-f", Element_kind::vertex, Element_kind::face, false},
    {Pc_type::e_e_cross, "e-e-cross", Element_kind::edge, Element_kind::edge, false},
    {Pc_type::e_v, "e-v", Element_kind::edge, Element_kind::vertex, true},
    {Pc_type::v_e, "v-e", Element_kind::vertex, Element_kind::edge, true},
    {Pc_type::v_v, "v-v", Element_kind::vertex, Element_kind::vertex, true},
    {Pc_type::e_e_touch, "e-e-touch", Element_kind::edge, Element_kind::edge, true},
};

const Type_info& info(Pc_type t) { return infos[static_cast<int>(t)]; }

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

}  // namespace

const char* to_string(Pc_type t) { return info(t).name; }

Pc_type parse_pc_type(std::string_view s) {
  for (const auto& i : infos)
    if (s == i.name) return i.type;
  throw Input_error("'" + excerpt(s) +
                    "' is not a PC type (expected one of f-f, f-e, e-f, f-v, v-f, e-e-cross, e-v, v-e, v-v, e-e-touch)");
}

Element_kind a_kind(Pc_type t) { return info(t).a; }
Element_kind b_kind(Pc_type t) { return info(t).b; }
bool is_degenerate(Pc_type t) { return info(t).degenerate; }

Pc_type pc_type_of(Element_kind a, Element_kind b, bool touch) {
  if (a == Element_kind::edge && b == Element_kind::edge) return touch ? Pc_type::e_e_touch : Pc_type::e_e_cross;
  for (const auto& i : infos)
    if (i.a == a && i.b == b) return i.type;
  throw Precondition_error("pc_type_of: no such element pair");
}

Pc_type mirrored(Pc_type t) {
  if (t == Pc_type::e_e_cross || t == Pc_type::e_e_touch) return t;
  return pc_type_of(b_kind(t), a_kind(t));
}

std::string to_string(const Principal_contact& pc) {
  return std::string(to_string(pc.type)) + "(" + to_string(pc.a_ref()) + "," + to_string(pc.b_ref()) + ")";
}

Principal_contact parse_principal_contact(std::string_view text, const Polyhedron* a, const Polyhedron* b) {
  const std::string s = trim(text);
  const std::string expected = " (expected type(a,b), e.g. v-f(v3,f1))";
  auto open = s.find('('), comma = s.find(','), close = s.find(')');
  if (open == std::string::npos || comma == std::string::npos || close == std::string::npos || !(open < comma) ||
      !(comma < close) || close + 1 != s.size() || s.find(',', comma + 1) != std::string::npos)
    throw Input_error("'" + excerpt(s) + "' is not a principal contact" + expected);
  Principal_contact pc;
  pc.type = parse_pc_type(trim(s.substr(0, open)));
  Element_ref ra = parse_element_ref(trim(s.substr(open + 1, comma - open - 1)));
  Element_ref rb = parse_element_ref(trim(s.substr(comma + 1, close - comma - 1)));
  if (ra.kind != a_kind(pc.type) || rb.kind != b_kind(pc.type))
    throw Input_error("'" + excerpt(s) + "': a " + to_string(pc.type) + " contact relates a" +
                      (a_kind(pc.type) == Element_kind::edge ? "n edge" : (a_kind(pc.type) == Element_kind::face ? " face" : " vertex")) +
                      " of A and a" +
                      (b_kind(pc.type) == Element_kind::edge ? "n edge" : (b_kind(pc.type) == Element_kind::face ? " face" : " vertex")) +
                      " of B");
  if (a) a->check(ra);
  if (b) b->check(rb);
  pc.a = ra.index;
  pc.b = rb.index;
  return pc;
}

Contact_formation::Contact_formation(std::vector<Principal_contact> pcs) : pcs_(std::move(pcs)) {
  std::sort(pcs_.begin(), pcs_.end());
  pcs_.erase(std::unique(pcs_.begin(), pcs_.end()), pcs_.end());
}

bool Contact_formation::contains(const Principal_contact& pc) const {
  return std::binary_search(pcs_.begin(), pcs_.end(), pc);
}

std::string to_string(const Contact_formation& cf) {
  if (cf.empty()) return "none";
  std::string s;
  for (std::size_t i = 0; i < cf.size(); ++i) s += (i ? " + " : "") + to_string(cf.pcs()[i]);
  return s;
}

Contact_formation parse_contact_formation(std::string_view text, const Polyhedron* a, const Polyhedron* b) {
  const std::string s = trim(text);
  if (s.empty()) throw Input_error("empty contact formation (expected e.g. \"f-f(f0,f5) + e-f(e3,f2)\" or \"none\")");
  if (s == "none") return {};
  std::vector<Principal_contact> pcs;
  std::size_t start = 0;
  for (;;) {
    std::size_t plus = s.find('+', start);
    std::string part = trim(s.substr(start, plus == std::string::npos ? std::string::npos : plus - start));
    if (part.empty()) throw Input_error("contact formation '" + excerpt(s) + "' has an empty part between '+' signs");
    pcs.push_back(parse_principal_contact(part, a, b));
    if (plus == std::string::npos) break;
    start = plus + 1;
  }
  Contact_formation cf(pcs);
  if (cf.size() != pcs.size()) throw Input_error("contact formation '" + excerpt(s) + "' lists a principal contact twice");
  return cf;
}

Contact_formation mirrored(const Contact_formation& cf) {
  std::vector<Principal_contact> out;
  for (const auto& pc : cf.pcs()) out.push_back({mirrored(pc.type), pc.b, pc.a});
  return Contact_formation(out);
}

}  // namespace cstate
