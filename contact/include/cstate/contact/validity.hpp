// cstate/contact/validity.hpp — exact validity of a PC and of a CF at a pose.
#pragma once

#include "cstate/contact/detect.hpp"
#include "cstate/contact/principal_contact.hpp"

namespace cstate {

/// true iff the PC's contact condition holds at the pose (closed form, exact): its
/// orientation and translational equalities hold, its sign conditions hold (f-f: opposite
/// normals; e-e-cross: non-parallel edges), and the closed elements meet (e.g. v-f: the
/// vertex lies in the closed face). It does not ask whether the PC is principal or whether
/// other contacts exist — that is satisfies(). Throws Input_error for unknown elements.
bool is_valid(const Contact_body& a, const Contact_body& b, const Principal_contact& pc, const Pose& pose_of_a);

/// true iff at the pose the bodies do not penetrate and detect() gives exactly this CF
/// (the CF holds and no other contact exists). Exact.
bool satisfies(const Contact_body& a, const Contact_body& b, const Contact_formation& cf, const Pose& pose_of_a);

}  // namespace cstate
