// Region invariants (regions.hpp).
#include "cstate/contact/regions.hpp"

namespace cstate {

int crossing_sense(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc, const Pose& pose) {
  if (pc.type != Pc_type::e_e_cross) return 0;
  const Edge& e = b.edge(pc.b);
  if (!e.convex) return 0;
  const Vec3& n1 = b.face(e.face_left).normal;
  const Vec3& n2 = b.face(e.face_right).normal;
  const Rational d = dot(n1, n2);
  const Vec3 g = (dot(n2, n2) - d) * n1 + (dot(n1, n1) - d) * n2;
  const Vec3 c = cross(pose.apply_to_vector(a.edge_direction(pc.a)), b.edge_direction(pc.b));
  return sgn(dot(c, g));
}

int parallel_sense(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc, const Pose& pose) {
  if (pc.type != Pc_type::e_e_touch) return 0;
  return sgn(dot(pose.apply_to_vector(a.edge_direction(pc.a)), b.edge_direction(pc.b)));
}

namespace {
int sense(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc, const Pose& pose) {
  return pc.type == Pc_type::e_e_touch ? parallel_sense(a, b, pc, pose) : crossing_sense(a, b, pc, pose);
}
}  // namespace

std::vector<int> region_signature(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf,
                                  const Pose& pose) {
  std::vector<int> out;
  for (const auto& pc : cf.pcs()) out.push_back(sense(a, b, pc, pose));
  return out;
}

std::optional<std::string> proved_different_regions(const Polyhedron& a, const Polyhedron& b,
                                                    const Contact_formation& cf, const Pose& p, const Pose& q) {
  for (const auto& pc : cf.pcs()) {
    const int sp = sense(a, b, pc, p), sq = sense(a, b, pc, q);
    if (sp == 0 || sq == 0 || sp == sq) continue;
    if (pc.type == Pc_type::e_e_touch)
      return "the edges of " + to_string(pc) + " run the same way at one pose and opposite ways at the other (the "
             "sense of two parallel edges cannot change while they stay parallel)";
    return "the edges of " + to_string(pc) + " cross with opposite senses (they can change only through parallel "
           "edges, another CF)";
  }
  return std::nullopt;
}

}  // namespace cstate
