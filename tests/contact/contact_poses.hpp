// Exact contact poses for the detection tests (test_detect_property, test_detect_adversarial):
// at rotation q, a translation putting a chosen element point of A exactly on a chosen point
// of B — A's lowest vertex along a face normal of B into that face plane at a point of the
// face's outer loop, or a vertex / edge point of A onto a vertex / edge point of B.
#pragma once

#include "cstate/kernel/polyhedron.hpp"
#include "cstate/kernel/pose.hpp"

#include <random>

namespace cstate::test {

inline Pose contact_pose_at(const Polyhedron& a, const Polyhedron& b, const Quaternion& q, std::mt19937_64& g) {
  Pose rot(q, Vec3());
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(g); };
  auto edge_point = [&](const Polyhedron& p, int e, const Pose& m) {
    Rational s = Rational(static_cast<long>(g() % 5)) / 4;
    return m.apply(p.edge_source(e)) + s * (m.apply(p.edge_target(e)) - m.apply(p.edge_source(e)));
  };
  Vec3 from, to;
  switch (g() % 3) {
    case 0: {
      const auto& f = b.faces()[pick(b.faces().size())];
      Rational lo;
      bool first = true;
      for (const auto& v : a.vertices()) {
        Vec3 x = rot.apply(v.point);
        if (first || dot(f.normal, x) < lo) {
          lo = dot(f.normal, x);
          from = x;
          first = false;
        }
      }
      const auto& loop = f.loops[0];
      const Vec3& p0 = b.vertex(loop[pick(loop.size())]).point;
      const Vec3& p1 = b.vertex(loop[pick(loop.size())]).point;
      to = p0 + Rational(static_cast<long>(g() % 3)) / 2 * (p1 - p0);
      break;
    }
    case 1:
      from = rot.apply(a.vertices()[pick(a.vertices().size())].point);
      to = g() % 2 ? b.vertices()[pick(b.vertices().size())].point
                   : edge_point(b, static_cast<int>(pick(b.edges().size())), Pose());
      break;
    default:
      from = edge_point(a, static_cast<int>(pick(a.edges().size())), rot);
      to = edge_point(b, static_cast<int>(pick(b.edges().size())), Pose());
      break;
  }
  return Pose(q, to - from);
}

}  // namespace cstate::test
