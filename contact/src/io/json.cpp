#include "cstate/contact/io/json.hpp"

#include "cstate/kernel/error.hpp"

#include <string>

namespace cstate {
namespace {

std::string at(std::string_view where) { return std::string(where) + ": "; }

std::string shown(const nlohmann::json& j) { return excerpt(j.dump()); }

const nlohmann::json& member(const nlohmann::json& j, const char* key, std::string_view where) {
  if (!j.is_object()) throw Input_error(at(where) + "expected an object, got " + shown(j));
  auto it = j.find(key);
  if (it == j.end()) throw Input_error(at(where) + "missing \"" + key + "\"");
  return *it;
}

std::string text_of(const nlohmann::json& j, std::string_view where) {
  if (!j.is_string()) throw Input_error(at(where) + "expected a string, got " + shown(j));
  return j.get<std::string>();
}

}  // namespace

nlohmann::json to_json(const Principal_contact& pc) {
  return {{"type", to_string(pc.type)}, {"a", to_string(pc.a_ref())}, {"b", to_string(pc.b_ref())}};
}

nlohmann::json to_json(const Contact_formation& cf) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& pc : cf.pcs()) j.push_back(to_json(pc));
  return j;
}

nlohmann::json to_json(const Vec3& v) { return {to_string(v.x), to_string(v.y), to_string(v.z)}; }

nlohmann::json to_json(const Pose& pose) {
  const Quaternion& q = pose.rotation();
  return {{"q", {q.w().get_str(), q.x().get_str(), q.y().get_str(), q.z().get_str()}},
          {"t", to_json(pose.translation())}};
}

nlohmann::json to_json(const Plane& plane) { return {{"normal", to_json(plane.normal)}, {"offset", to_string(plane.offset)}}; }

Rational rational_from_json(const nlohmann::json& j, std::string_view where) {
  if (!j.is_string())
    throw Input_error(at(where) + "expected an exact number as a string (e.g. \"3/4\"), got " + shown(j));
  try {
    return parse_rational(j.get<std::string>());
  } catch (const Input_error& e) {
    throw Input_error(at(where) + e.what());
  }
}

Vec3 vec3_from_json(const nlohmann::json& j, std::string_view where) {
  if (!j.is_array() || j.size() != 3) throw Input_error(at(where) + "expected an array of 3 numbers, got " + shown(j));
  const std::string w(where);
  return Vec3(rational_from_json(j[0], w + "[0]"), rational_from_json(j[1], w + "[1]"), rational_from_json(j[2], w + "[2]"));
}

Pose pose_from_json(const nlohmann::json& j, std::string_view where) {
  const std::string w(where);
  const nlohmann::json& q = member(j, "q", where);
  if (!q.is_array() || q.size() != 4) throw Input_error(at(w + ".q") + "expected an array of 4 numbers, got " + shown(q));
  Rational c[4];
  for (std::size_t i = 0; i < 4; ++i) c[i] = rational_from_json(q[i], w + ".q[" + std::to_string(i) + "]");
  if (c[0] == 0 && c[1] == 0 && c[2] == 0 && c[3] == 0) throw Input_error(at(w + ".q") + "the zero quaternion is no rotation");
  return Pose(Quaternion::from_rationals(c[0], c[1], c[2], c[3]), vec3_from_json(member(j, "t", where), w + ".t"));
}

Principal_contact principal_contact_from_json(const nlohmann::json& j, std::string_view where, const Polyhedron* a,
                                              const Polyhedron* b) {
  const std::string w(where);
  const std::string type = text_of(member(j, "type", where), w + ".type");
  const std::string ea = text_of(member(j, "a", where), w + ".a");
  const std::string eb = text_of(member(j, "b", where), w + ".b");
  try {
    return parse_principal_contact(type + "(" + ea + "," + eb + ")", a, b);
  } catch (const Input_error& e) {
    throw Input_error(at(where) + e.what());
  }
}

Contact_formation contact_formation_from_json(const nlohmann::json& j, std::string_view where, const Polyhedron* a,
                                              const Polyhedron* b) {
  if (!j.is_array()) throw Input_error(at(where) + "expected an array of principal contacts, got " + shown(j));
  std::vector<Principal_contact> pcs;
  const std::string w(where);
  for (std::size_t i = 0; i < j.size(); ++i)
    pcs.push_back(principal_contact_from_json(j[i], w + "[" + std::to_string(i) + "]", a, b));
  Contact_formation cf(pcs);
  if (cf.size() != pcs.size()) throw Input_error(at(where) + "lists a principal contact twice");
  return cf;
}

nlohmann::json to_json(const Contact_path& path) {
  nlohmann::json segs = nlohmann::json::array();
  for (const auto& seg : path.segments) {
    nlohmann::json t = nlohmann::json::array();
    for (const auto& n : seg.t) {
      nlohmann::json c = nlohmann::json::array();
      for (const auto& x : n) c.push_back(to_string(x));
      t.push_back(std::move(c));
    }
    // Member by member, moved in (a braced list copies its elements).
    nlohmann::json j = nlohmann::json::object();
    j["axis"] = to_json(seg.axis);
    if (!seg.inner_axis.is_zero()) j["inner_axis"] = to_json(seg.inner_axis);
    j["end"] = to_string(seg.length);
    j["t"] = std::move(t);
    if (!seg.t_den.empty()) {
      nlohmann::json e = nlohmann::json::array();
      for (const auto& x : seg.t_den) e.push_back(to_string(x));
      j["t_denominator"] = std::move(e);
    }
    j["cf"] = to_json(seg.cf);
    if (seg.end_cf && *seg.end_cf != seg.cf) j["end_cf"] = to_json(*seg.end_cf);
    if (seg.reversed) j["reversed"] = true;
    segs.push_back(std::move(j));
  }
  nlohmann::json out = nlohmann::json::object();
  out["format"] = "cstate-path/1";
  out["start"] = {{"pose", to_json(path.start)}, {"cf", to_json(path.start_cf)}};
  out["segments"] = std::move(segs);
  return out;
}

Contact_path contact_path_from_json(const nlohmann::json& j0, std::string_view where, const Polyhedron* a,
                                    const Polyhedron* b) {
  std::string w(where);
  const nlohmann::json* jp = &j0;
  if (j0.is_object() && !j0.contains("format") && j0.contains("path")) {
    jp = &j0["path"];
    w += ".path";
  }
  const nlohmann::json& j = *jp;
  const std::string format = text_of(member(j, "format", w), w + ".format");
  if (format != "cstate-path/1")
    throw Input_error(at(w + ".format") + "expected \"cstate-path/1\", got " + shown(j["format"]));
  Contact_path path;
  const nlohmann::json& start = member(j, "start", w);
  path.start = pose_from_json(member(start, "pose", w + ".start"), w + ".start.pose");
  path.start_cf = contact_formation_from_json(member(start, "cf", w + ".start"), w + ".start.cf", a, b);
  const nlohmann::json& segs = member(j, "segments", w);
  if (!segs.is_array()) throw Input_error(at(w + ".segments") + "expected an array, got " + shown(segs));
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const std::string ws = w + ".segments[" + std::to_string(k) + "]";
    const nlohmann::json& js = segs[k];
    Path_segment seg;
    seg.axis = vec3_from_json(member(js, "axis", ws), ws + ".axis");
    if (js.contains("inner_axis")) seg.inner_axis = vec3_from_json(js["inner_axis"], ws + ".inner_axis");
    seg.length = rational_from_json(member(js, "end", ws), ws + ".end");
    if (sgn(seg.length) <= 0) throw Input_error(at(ws + ".end") + "the segment's end S must be > 0, got " + to_string(seg.length));
    const nlohmann::json& t = member(js, "t", ws);
    if (!t.is_array() || t.size() != 3)
      throw Input_error(at(ws + ".t") + "expected 3 coefficient arrays (one per coordinate), got " + shown(t));
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string wt = ws + ".t[" + std::to_string(i) + "]";
      if (!t[i].is_array() || t[i].empty())
        throw Input_error(at(wt) + "expected a nonempty array of coefficients, got " + shown(t[i]));
      for (std::size_t c = 0; c < t[i].size(); ++c)
        seg.t[i].push_back(rational_from_json(t[i][c], wt + "[" + std::to_string(c) + "]"));
    }
    if (js.contains("t_denominator")) {
      const nlohmann::json& e = js["t_denominator"];
      const std::string we = ws + ".t_denominator";
      if (!e.is_array() || e.empty()) throw Input_error(at(we) + "expected a nonempty array of coefficients, got " + shown(e));
      for (std::size_t c = 0; c < e.size(); ++c) seg.t_den.push_back(rational_from_json(e[c], we + "[" + std::to_string(c) + "]"));
      if (!positive_on(seg.t_den, seg.length))
        throw Input_error(at(we) + "the translation denominator E(σ) must be positive on [0, " + to_string(seg.length) +
                          "] (the segment's end)");
    }
    seg.cf = contact_formation_from_json(member(js, "cf", ws), ws + ".cf", a, b);
    if (js.contains("end_cf")) seg.end_cf = contact_formation_from_json(js["end_cf"], ws + ".end_cf", a, b);
    if (js.contains("reversed")) {
      if (!js["reversed"].is_boolean()) throw Input_error(at(ws + ".reversed") + "expected true or false, got " + shown(js["reversed"]));
      seg.reversed = js["reversed"].get<bool>();
    }
    path.segments.push_back(std::move(seg));
  }
  return path;
}

nlohmann::json to_json(const Real_root& sigma) {
  if (sigma.is_rational()) return {{"exact", to_string(sigma.rational())}};
  nlohmann::json c = nlohmann::json::array();
  for (const auto& x : sigma.polynomial().coefficients()) c.push_back(x.get_str());
  return {{"root_of", c}, {"interval", {to_string(sigma.lo()), to_string(sigma.hi())}}, {"approx", sigma.to_double()}};
}

nlohmann::json to_json(const Path_state& state) {
  nlohmann::json j = {{"status", to_string(state.status)}};
  if (state.status == Detect_status::contact) {
    j["cf"] = to_json(state.cf);
    j["text"] = to_string(state.cf);
  }
  return j;
}

nlohmann::json to_json(const Path_violation& v) {
  nlohmann::json j = {{"segment", v.segment},
                      {"kind", to_string(v.kind)},
                      {"instant", v.instant},
                      {"sigma", to_json(v.where)},
                      {"claimed", to_json(v.claimed)},
                      {"found", to_json(v.found)},
                      {"message", v.message}};
  if (!v.cell.instant) j["cell"] = {{"from", to_json(v.cell.from)}, {"to", to_json(v.cell.to)}};
  nlohmann::json gained = nlohmann::json::array(), lost = nlohmann::json::array();
  for (const auto& pc : v.gained) gained.push_back(to_json(pc));
  for (const auto& pc : v.lost) lost.push_back(to_json(pc));
  j["gained"] = gained;
  j["lost"] = lost;
  return j;
}

nlohmann::json to_json(const Path_event& e) {
  nlohmann::json j = to_json(e.state);
  j["instant"] = e.instant;
  j["from"] = {{"segment", e.from_segment}, {"sigma", to_json(e.from)}};
  j["to"] = {{"segment", e.to_segment}, {"sigma", to_json(e.to)}};
  return j;
}

nlohmann::json to_json(const Certify_stats& s) {
  return {{"segments", s.segments},       {"cells", s.cells},
          {"candidate_pairs", s.candidate_pairs}, {"dominated_pairs", s.dominated_pairs}, {"polynomials", s.polynomials},
          {"polynomials_with_roots", s.polynomials_with_roots}, {"roots", s.roots},
          {"algebraic_instants", s.algebraic_instants}, {"filtered_pair_tests", s.filtered_pair_tests},
          {"exact_pair_tests", s.exact_pair_tests}, {"separating_sign_tests", s.separating_sign_tests},
          {"pairs_by_filter", s.pairs_by_filter}, {"pairs_exact", s.pairs_exact}};
}

}  // namespace cstate
