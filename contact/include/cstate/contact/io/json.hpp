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
//   path  {"format": "cstate-path/1", "start": {"pose": pose, "cf": CF},
//          "segments": [{"axis": vec, "end": "S", "t": [[c0, c1, ...] x3], "cf": CF,
//                        "end_cf": CF (omitted: the same as cf), "reversed": true (omitted: false)}]}
//   parameter (a segment's σ)  {"exact": "p/q"} or
//          {"root_of": ["c0", "c1", ...], "interval": ["lo", "hi"], "approx": 1.4142}
// Readers throw Input_error naming what is wrong ("pose.q: expected an array of 4 numbers").
#pragma once

#include "cstate/contact/certify.hpp"
#include "cstate/contact/contact_plane.hpp"
#include "cstate/contact/path.hpp"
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
nlohmann::json to_json(const Contact_path& path);
nlohmann::json to_json(const Real_root& sigma);
nlohmann::json to_json(const Path_state& state);   ///< {"status", "cf"}
nlohmann::json to_json(const Path_violation& v);
nlohmann::json to_json(const Path_event& e);
nlohmann::json to_json(const Certify_stats& s);

/// `where` names the value in messages (e.g. "start.cf"). Elements are checked against the
/// models when given.
Principal_contact principal_contact_from_json(const nlohmann::json& j, std::string_view where,
                                              const Polyhedron* a = nullptr, const Polyhedron* b = nullptr);
Contact_formation contact_formation_from_json(const nlohmann::json& j, std::string_view where,
                                              const Polyhedron* a = nullptr, const Polyhedron* b = nullptr);
Pose pose_from_json(const nlohmann::json& j, std::string_view where);
Vec3 vec3_from_json(const nlohmann::json& j, std::string_view where);
/// A cstate-path/1 object, or any object holding one under "path" (a relax answer, ...).
/// Elements are checked against the models when given.
Contact_path contact_path_from_json(const nlohmann::json& j, std::string_view where, const Polyhedron* a = nullptr,
                                    const Polyhedron* b = nullptr);
/// An exact number written as a string ("3/4", "-2", "0.5").
Rational rational_from_json(const nlohmann::json& j, std::string_view where);

}  // namespace cstate
