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

}  // namespace cstate
