// cstate/contact/io/json.hpp — JSON forms of the contact vocabulary (library target
// cstate_contact_io; nlohmann_json is a dependency of this target only, not of
// cstate_contact).
//
// Every exact number is a string in cstate's exact form ("p/q" or "p"), never a JSON number:
//   PC    {"type": "v-f", "a": "v3", "b": "f1"}
//   CF    [PC, ...] in canonical order ([] is the empty CF "none")
//   pose  {"q": ["W", "X", "Y", "Z"], "t": ["X", "Y", "Z"]}
//   vec   ["X", "Y", "Z"]
//   plane {"normal": vec, "offset": "D"}
// Readers throw Input_error naming what is wrong ("pose.q: expected an array of 4 numbers").
#pragma once

#include "cstate/contact/contact_plane.hpp"
#include "cstate/contact/principal_contact.hpp"
#include "cstate/kernel/pose.hpp"

#include <nlohmann/json.hpp>

#include <string_view>

namespace cstate {

nlohmann::json to_json(const Principal_contact& pc);
nlohmann::json to_json(const Contact_formation& cf);
nlohmann::json to_json(const Pose& pose);
nlohmann::json to_json(const Vec3& v);
nlohmann::json to_json(const Plane& plane);

/// `where` names the value in messages (e.g. "start.cf"). Elements are checked against the
/// models when given.
Principal_contact principal_contact_from_json(const nlohmann::json& j, std::string_view where,
                                              const Polyhedron* a = nullptr, const Polyhedron* b = nullptr);
Contact_formation contact_formation_from_json(const nlohmann::json& j, std::string_view where,
                                              const Polyhedron* a = nullptr, const Polyhedron* b = nullptr);
Pose pose_from_json(const nlohmann::json& j, std::string_view where);
Vec3 vec3_from_json(const nlohmann::json& j, std::string_view where);
/// An exact number written as a string ("3/4", "-2", "0.5").
Rational rational_from_json(const nlohmann::json& j, std::string_view where);

}  // namespace cstate
