// Exact linear algebra over Q shared by the motion search and the samplers (internal).
#pragma once

#include "cstate/kernel/number.hpp"

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace cstate::internal {

// Gauss–Jordan over Q on the rows of m, pivoting on the first `cols` columns (the rest ride
// along): the reduced rows come first; returns the pivot column of each of them.
template <std::size_t N>
std::vector<int> reduce_rows(std::vector<std::array<Rational, N>>& m, int cols) {
  std::vector<int> pivot_col;
  std::size_t r = 0;
  for (int c = 0; c < cols && r < m.size(); ++c) {
    std::size_t p = r;
    while (p < m.size() && sgn(m[p][static_cast<std::size_t>(c)]) == 0) ++p;
    if (p == m.size()) continue;
    std::swap(m[p], m[r]);
    const Rational inv = 1 / m[r][static_cast<std::size_t>(c)];
    for (auto& x : m[r]) x *= inv;
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (i == r || sgn(m[i][static_cast<std::size_t>(c)]) == 0) continue;
      const Rational f = m[i][static_cast<std::size_t>(c)];
      for (std::size_t k = 0; k < N; ++k) m[i][k] -= f * m[r][k];
    }
    pivot_col.push_back(c);
    ++r;
  }
  return pivot_col;
}

}  // namespace cstate::internal
