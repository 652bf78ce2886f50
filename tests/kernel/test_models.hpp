// Small exact meshes built in code for the kernel tests.
#pragma once

#include "cstate/kernel/polyhedron.hpp"

#include <utility>
#include <vector>

namespace cstate::test {

struct Mesh {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> faces;
};

/// Prism over a simple polygon given counter-clockwise in the xy-plane, from z0 to z1 > z0:
/// one bottom face, one top face, one quad per polygon edge, all CCW seen from outside.
inline Mesh extrude(const std::vector<std::pair<Rational, Rational>>& poly, Rational z0, Rational z1) {
  Mesh m;
  const int n = static_cast<int>(poly.size());
  for (const auto& [x, y] : poly) m.points.emplace_back(x, y, z0);
  for (const auto& [x, y] : poly) m.points.emplace_back(x, y, z1);
  std::vector<int> bottom, top;
  for (int i = n - 1; i >= 0; --i) bottom.push_back(i);
  for (int i = 0; i < n; ++i) top.push_back(n + i);
  m.faces.push_back(bottom);
  m.faces.push_back(top);
  for (int i = 0; i < n; ++i) {
    int j = (i + 1) % n;
    m.faces.push_back({i, j, n + j, n + i});
  }
  return m;
}

/// Axis-aligned box [x0,x1] × [y0,y1] × [z0,z1].
inline Mesh box(Rational x0, Rational y0, Rational z0, Rational x1, Rational y1, Rational z1) {
  return extrude({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, z0, z1);
}

/// The L profile (0,0),(2,0),(2,1),(1,1),(1,2),(0,2) extruded over z in [0,1].
inline Mesh l_block() { return extrude({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 0, 1); }

/// The square plate [0,3]² × [0,1] with the square hole [1,2]² through it. Top and bottom
/// are each given as four trapezoids, which merge into one face with a hole.
inline Mesh plate_with_hole() {
  Mesh m;
  const int o[4][2] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}}, in[4][2] = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
  for (int z = 0; z <= 1; ++z) {
    for (auto& p : o) m.points.emplace_back(p[0], p[1], z);   // O_k at 8z + k
    for (auto& p : in) m.points.emplace_back(p[0], p[1], z);  // I_k at 8z + 4 + k
  }
  auto O = [](int k, int z) { return 8 * z + k % 4; };
  auto I = [](int k, int z) { return 8 * z + 4 + k % 4; };
  for (int k = 0; k < 4; ++k) {
    m.faces.push_back({O(k, 1), O(k + 1, 1), I(k + 1, 1), I(k, 1)});  // top trapezoid, CCW about +z
    m.faces.push_back({O(k, 0), I(k, 0), I(k + 1, 0), O(k + 1, 0)});  // bottom, CCW about −z
    m.faces.push_back({O(k, 0), O(k + 1, 0), O(k + 1, 1), O(k, 1)});  // outer wall
    m.faces.push_back({I(k + 1, 0), I(k, 0), I(k, 1), I(k + 1, 1)});  // inner wall, facing the hole
  }
  return m;
}

inline Polyhedron make(const Mesh& m, const std::string& name = "test") { return Polyhedron(m.points, m.faces, name); }

}  // namespace cstate::test
