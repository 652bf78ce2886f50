// Exact CF-compliant configurations and seeded sampling (sampling.hpp; DESIGN.md §3, §7).
//
// Exactness: every rotation returned or used is a rational quaternion built from exact
// data (orientation bases from integer normals and directions, spins (c, s·axis) with
// integer c, s and an integer axis); every translation is solved exactly; every sample is
// verified by detect(). Doubles appear only to *aim* proposals (angles, proposal
// rotations), and what they propose is rounded to rationals and then decided exactly.
//
// Rational rotations and the orientation equalities (DESIGN.md §3):
//  * A rational R maps u onto a multiple of v only with |R u| = |u|, so R u = ±(|u|/|v|) v
//    needs |u|·|v| ∈ Q, i.e. |u|²|v|² a square of Q. When it is, the quaternion
//    (|u||v| + u·v, u × v) maps u onto (|u|/|v|) v (half-angle formula); for u, v
//    antiparallel it is zero and (0, w) with w ⊥ u (a half turn) is used.
//  * e-f needs R u ⊥ n, i.e. a rational w ⊥ n with |w|² = |u|² (then R maps u onto w as
//    above; conversely w = R u). With y1 = n × e_k (k: smallest |n_k|), A = |y1|²,
//    y2 = n × y1 (|y2|² = N A, N = |n|², y1 ⊥ y2), w = α y1 + β y2 has |w|² = A(α² + Nβ²),
//    so a rational w exists iff x² + N y² = (cA) z² (c = |u|²) has an integer solution
//    with z ≠ 0 (any nontrivial one: x² + N y² > 0 unless x = y = 0); then α = x/(Az),
//    β = y/(Az). Legendre's equation is decided by Holzer's theorem: after making the
//    coefficients squarefree and pairwise coprime, a nontrivial solution exists iff one
//    exists with |x| ≤ √|bc|, |y| ≤ √|ca|, |z| ≤ √|ab| (L. Holzer, 1950; Mordell,
//    "Diophantine Equations" §7) — an exhaustive search over that box is the decision.
#include "cstate/contact/sampling.hpp"

#include "cstate/contact/constraints.hpp"
#include "cstate/contact/internal/linear.hpp"
#include "cstate/contact/neighbours.hpp"
#include "cstate/kernel/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <unordered_set>
#include <utility>

namespace cstate {

const char* to_string(Translations_status s) {
  switch (s) {
    case Translations_status::ok: return "ok";
    case Translations_status::orientation_fails: return "orientation_fails";
    case Translations_status::inconsistent: return "inconsistent";
  }
  return "?";
}

const char* to_string(Rotation_status s) {
  switch (s) {
    case Rotation_status::found: return "found";
    case Rotation_status::needs_algebraic_numbers: return "needs_algebraic_numbers";
    case Rotation_status::undecided: return "undecided";
  }
  return "?";
}

const char* to_string(Sample_status s) {
  switch (s) {
    case Sample_status::found: return "found";
    case Sample_status::needs_algebraic_numbers: return "needs_algebraic_numbers";
    case Sample_status::proved_infeasible: return "proved_infeasible";
    case Sample_status::isolated: return "isolated";
    case Sample_status::not_found_within_budget: return "not_found_within_budget";
  }
  return "?";
}

bool Translation_set::contains(const Vec3& t) const {
  const Vec3 d = t - point;
  switch (directions.size()) {
    case 0: return d.is_zero();
    case 1: return parallel(d, directions[0]);
    case 2: return sgn(dot(d, cross(directions[0], directions[1]))) == 0;
    default: return true;
  }
}

namespace {

const Vec3 unit_axis[3] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};

// --- exact linear algebra ---------------------------------------------------------------

struct Row3 {
  Vec3 c;
  Rational r;
};

/// The solutions of c·x = r over all rows (Gaussian elimination to reduced row echelon
/// form over Q), or nullopt when inconsistent.
std::optional<Translation_set> solve_affine(const std::vector<Row3>& rows) {
  std::vector<std::array<Rational, 4>> m;
  m.reserve(rows.size());
  for (const auto& row : rows) m.push_back({row.c.x, row.c.y, row.c.z, row.r});
  const std::vector<int> pivot_col = internal::reduce_rows(m, 3);
  const std::size_t rank = pivot_col.size();
  for (std::size_t i = rank; i < m.size(); ++i)
    if (sgn(m[i][3]) != 0) return std::nullopt;
  Translation_set s;
  for (std::size_t k = 0; k < rank; ++k) s.point[pivot_col[k]] = m[k][3];
  for (int col = 0; col < 3; ++col) {
    if (std::find(pivot_col.begin(), pivot_col.end(), col) != pivot_col.end()) continue;
    Vec3 d;
    d[col] = 1;
    for (std::size_t k = 0; k < rank; ++k) d[pivot_col[k]] = -m[k][static_cast<std::size_t>(col)];
    s.directions.push_back(primitive_direction(d));
  }
  return s;
}

/// The orthogonal projection of g onto the affine set (exact).
Vec3 project(const Translation_set& s, const Vec3& g) {
  const Vec3 d = g - s.point;
  switch (s.directions.size()) {
    case 0: return s.point;
    case 1: {
      const Vec3& u = s.directions[0];
      return s.point + u * (dot(u, d) / dot(u, u));
    }
    case 2: {
      const Vec3 n = cross(s.directions[0], s.directions[1]);
      return g - n * (dot(n, d) / dot(n, n));
    }
    default: return g;
  }
}

// --- number theory ----------------------------------------------------------------------

/// √x when x is the square of a rational.
std::optional<Rational> rational_sqrt(const Rational& x) {
  if (sgn(x) < 0) return std::nullopt;
  const mpz_srcptr n = x.get_num_mpz_t(), d = x.get_den_mpz_t();
  if (!mpz_perfect_square_p(n) || !mpz_perfect_square_p(d)) return std::nullopt;
  Integer rn, rd;
  mpz_sqrt(rn.get_mpz_t(), n);
  mpz_sqrt(rd.get_mpz_t(), d);
  return Rational(rn) / rd;
}

__extension__ typedef __int128 i128;

/// Integer square root of 0 ≤ v < 2^100.
i128 isqrt128(i128 v) {
  if (v <= 0) return 0;
  i128 r = static_cast<i128>(std::sqrt(static_cast<long double>(v)));
  while (r > 0 && r * r > v) --r;
  while ((r + 1) * (r + 1) <= v) ++r;
  return r;
}

constexpr long max_legendre_coefficient = 1000000000000L;  // 10^12: trial division ≤ 10^6
constexpr i128 max_holzer_work = 4000000;

enum class Ternary { solved, unsolvable, undecided };

/// A nontrivial integer solution of k0 x0² + k1 x1² + k2 x2² = 0 (k_i nonzero), decided
/// exactly (file comment: squarefree and pairwise coprime reduction, then Holzer's box).
Ternary solve_ternary(std::array<Integer, 3> k, std::array<Integer, 3>& solution) {
  // Original x_i = mult_i · X_i for the reduced variables X_i.
  std::array<Rational, 3> mult = {Rational(1), Rational(1), Rational(1)};
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < 3; ++i) {
      if (abs(k[i]) > max_legendre_coefficient) return Ternary::undecided;
      // Square part s² of k_i: k x² = (k/s²)(s x)², so x = X / s.
      std::uint64_t r = Integer(abs(k[i])).get_ui();
      std::uint64_t s = 1;
      for (std::uint64_t p = 2; p * p <= r; ++p) {
        int e = 0;
        while (r % p == 0) {
          r /= p;
          ++e;
        }
        for (int j = 0; j + 1 < e; j += 2) s *= p;
      }
      if (s > 1) {
        const Integer s2 = Integer(static_cast<unsigned long>(s)) * Integer(static_cast<unsigned long>(s));
        k[i] /= s2;
        mult[i] /= Integer(static_cast<unsigned long>(s));
        changed = true;
      }
    }
    Integer g = gcd(gcd(k[0], k[1]), k[2]);
    if (g > 1) {
      for (auto& c : k) c /= g;
      changed = true;
    }
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const Integer h = gcd(k[i], k[j]);
        if (h > 1) {  // h | k_l x_l² with gcd(h, k_l) = 1, h squarefree: x_l = h X_l
          const int l = 3 - i - j;
          k[i] /= h;
          k[j] /= h;
          k[l] *= h;
          mult[l] *= h;
          changed = true;
        }
      }
  }
  if (sgn(k[0]) == sgn(k[1]) && sgn(k[1]) == sgn(k[2])) return Ternary::unsolvable;
  for (const auto& c : k)
    if (abs(c) > max_legendre_coefficient) return Ternary::undecided;
  std::array<i128, 3> kc;
  for (int i = 0; i < 3; ++i) kc[static_cast<std::size_t>(i)] = static_cast<i128>(k[i].get_si());
  std::array<i128, 3> bound;
  for (int i = 0; i < 3; ++i) {
    const i128 p = kc[static_cast<std::size_t>((i + 1) % 3)] * kc[static_cast<std::size_t>((i + 2) % 3)];
    bound[static_cast<std::size_t>(i)] = isqrt128(p < 0 ? -p : p);
  }
  // Solve for the variable with the largest bound; loop over the other two.
  int solve = 0;
  for (int i = 1; i < 3; ++i)
    if (bound[static_cast<std::size_t>(i)] > bound[static_cast<std::size_t>(solve)]) solve = i;
  const int u = (solve + 1) % 3, v = (solve + 2) % 3;
  const auto U = static_cast<std::size_t>(u), V = static_cast<std::size_t>(v), S = static_cast<std::size_t>(solve);
  if ((bound[U] + 1) * (bound[V] + 1) > max_holzer_work) return Ternary::undecided;
  for (i128 xu = 0; xu <= bound[U]; ++xu)
    for (i128 xv = 0; xv <= bound[V]; ++xv) {
      if (xu == 0 && xv == 0) continue;
      const i128 rest = -(kc[U] * xu * xu + kc[V] * xv * xv);
      if (rest % kc[S] != 0) continue;
      const i128 sq = rest / kc[S];
      if (sq < 0) continue;
      const i128 xs = isqrt128(sq);
      if (xs * xs != sq) continue;
      std::array<Rational, 3> x;
      x[U] = Rational(Integer(static_cast<long>(xu))) * mult[U];
      x[V] = Rational(Integer(static_cast<long>(xv))) * mult[V];
      x[S] = Rational(Integer(static_cast<long>(xs))) * mult[S];
      Integer l = 1;
      for (const auto& c : x) l = lcm(l, Integer(c.get_den()));
      for (int i = 0; i < 3; ++i) solution[static_cast<std::size_t>(i)] = Integer(Rational(x[static_cast<std::size_t>(i)] * l));
      return Ternary::solved;
    }
  return Ternary::unsolvable;
}

// --- exact rotations --------------------------------------------------------------------

Vec3 perpendicular(const Vec3& u) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (abs(u[i]) < abs(u[k])) k = i;
  return cross(u, unit_axis[k]);
}

/// The rotation mapping u onto (|u|/|v|) v, given len = |u|·|v| (rational).
Quaternion rotation_onto(const Vec3& u, const Vec3& v, const Rational& len) {
  const Rational w = len + dot(u, v);
  const Vec3 x = cross(u, v);
  if (sgn(w) == 0 && x.is_zero()) {
    const Vec3 p = perpendicular(u);
    return Quaternion::from_rationals(0, p.x, p.y, p.z);
  }
  return Quaternion::from_rationals(w, x.x, x.y, x.z);
}

/// A rational w ⊥ n with |w|² = |u|² (file comment), or why none is known.
Rotation_status circle_point(const Vec3& u, const Vec3& n, Vec3& w) {
  const Rational N = dot(n, n), c = dot(u, u);
  const Vec3 y1 = perpendicular(n);
  const Vec3 y2 = cross(n, y1);
  const Rational A = dot(y1, y1);
  const Rational M = c * A;
  // x² + N y² − M z² = 0 over integers: scale N and M to integers (they are, for integer u,
  // n; keep general): multiply through by the lcm of denominators.
  const Integer l = lcm(Integer(N.get_den()), Integer(M.get_den()));
  std::array<Integer, 3> k = {l, Integer(Rational(N * l)), Integer(Rational(-M * l))};
  std::array<Integer, 3> x;
  switch (solve_ternary(k, x)) {
    case Ternary::undecided: return Rotation_status::undecided;
    case Ternary::unsolvable: return Rotation_status::needs_algebraic_numbers;
    case Ternary::solved: break;
  }
  const Rational az = A * Rational(x[2]);
  w = y1 * (Rational(x[0]) / az) + y2 * (Rational(x[1]) / az);
  if (dot(w, w) != c || sgn(dot(w, n)) != 0) throw Internal_error("circle_point: the Legendre solution does not check");
  return Rotation_status::found;
}

std::string vec_text(const Vec3& v) {
  std::string s(1, '(');  // appended, not "(" + ...: GCC 12 warns falsely (-Wrestrict) on that
  s += to_string(v);
  s += ')';
  return s;
}

// --- doubles: proposals only ------------------------------------------------------------

struct D3 {
  double x = 0, y = 0, z = 0;
};
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 operator-(D3 a) { return {-a.x, -a.y, -a.z}; }
D3 operator*(double s, D3 a) { return {s * a.x, s * a.y, s * a.z}; }
double ddot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 dcross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dnorm(D3 a) { return std::sqrt(ddot(a, a)); }
D3 dunit(D3 a) {
  const double n = dnorm(a);
  return n > 0 ? (1 / n) * a : a;
}
D3 to_d(const Vec3& v) { return {to_double(v.x), to_double(v.y), to_double(v.z)}; }

struct DQ {
  double w = 1, x = 0, y = 0, z = 0;
};
DQ dmul(DQ p, DQ q) {
  return {p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z, p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
          p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x, p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w};
}
DQ to_dq(const Quaternion& q) {
  DQ r{q.w().get_d(), q.x().get_d(), q.y().get_d(), q.z().get_d()};
  const double n = std::sqrt(r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z);
  return {r.w / n, r.x / n, r.y / n, r.z / n};
}
D3 drot(DQ q, D3 v) {
  const DQ p{0, v.x, v.y, v.z};
  const DQ c{q.w, -q.x, -q.y, -q.z};
  const DQ r = dmul(dmul(q, p), c);
  return {r.x, r.y, r.z};
}
DQ axis_angle(D3 unit, double angle) {
  const double s = std::sin(angle / 2);
  return {std::cos(angle / 2), s * unit.x, s * unit.y, s * unit.z};
}
/// A rotation mapping unit a onto unit b.
DQ from_to(D3 a, D3 b) {
  const double c = ddot(a, b);
  if (c < -0.999999) {
    D3 p = dcross(a, std::fabs(a.x) < 0.6 ? D3{1, 0, 0} : D3{0, 1, 0});
    p = dunit(p);
    return {0, p.x, p.y, p.z};
  }
  const D3 x = dcross(a, b);
  DQ q{1 + c, x.x, x.y, x.z};
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}
/// The signed angle about unit axis k from a to b (both ⊥ k, roughly).
double angle_about(D3 k, D3 a, D3 b) { return std::atan2(ddot(dcross(a, b), k), ddot(a, b)); }

/// The seeded generator: mt19937_64's output is fixed by the standard, and the helpers
/// below use only it, so samples are reproducible across standard libraries.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  std::uint64_t next() { return g_(); }
  double uniform01() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// An integer in [0, n).
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(g_() % n); }

 private:
  std::mt19937_64 g_;
};

constexpr double pi = 3.14159265358979323846;

/// The rotation about the integer axis by about `angle`: quaternion (c, s·axis) with
/// c = round(K cos(angle/2)), s = round(K sin(angle/2)/|axis|) — exactly a rotation
/// about the axis whatever the rounding. Identity when both round to zero.
Quaternion spin(const Vec3& axis, double angle, int K) {
  const double len = dnorm(to_d(axis));
  const long c = std::lround(K * std::cos(angle / 2));
  const long s = std::lround(K * std::sin(angle / 2) / len);
  if (c == 0 && s == 0) return Quaternion();
  const Integer si(s);
  return Quaternion(Integer(c), si * Integer(axis.x), si * Integer(axis.y), si * Integer(axis.z));
}

/// A unit quaternion in doubles rounded to the integer quaternion nearest K·q (identity if
/// it rounds to zero).
Quaternion rounded(DQ q, int K) {
  const long w = std::lround(K * q.w), x = std::lround(K * q.x), y = std::lround(K * q.y), z = std::lround(K * q.z);
  if (w == 0 && x == 0 && y == 0 && z == 0) return Quaternion();
  return Quaternion(Integer(w), Integer(x), Integer(y), Integer(z));
}

// --- elements: random relative-interior points and normal-cone directions ---------------

/// Per polyhedron: the triangles of each merged face (input point indices) with their
/// areas in doubles (for area-weighted choice; proposals only).
class Element_sampler {
 public:
  explicit Element_sampler(const Polyhedron& p) : p_(p), tris_(p.faces().size()), cum_(p.faces().size()) {
    const auto& in2f = p.input_face_to_face();
    const auto& tf = p.triangle_input_face();
    for (std::size_t i = 0; i < p.triangles().size(); ++i) {
      const auto f = static_cast<std::size_t>(in2f[static_cast<std::size_t>(tf[i])]);
      const auto& t = p.triangles()[i];
      const D3 a = to_d(point(t[0])), b = to_d(point(t[1])), c = to_d(point(t[2]));
      const double area = dnorm(dcross(b - a, c - a));
      tris_[f].push_back(t);
      cum_[f].push_back((cum_[f].empty() ? 0.0 : cum_[f].back()) + area);
    }
  }

  /// A random rational point in the relative interior of the element (the vertex itself;
  /// k/K along an edge, 0 < k < K; positive barycentric coordinates in a face triangle).
  Vec3 interior_point(const Element_ref& r, Rng& rng, int K) const {
    switch (r.kind) {
      case Element_kind::vertex: return p_.vertex(r.index).point;
      case Element_kind::edge: {
        const Rational lambda = Rational(static_cast<long>(1 + rng.below(static_cast<std::size_t>(K - 1)))) / K;
        return p_.edge_source(r.index) + p_.edge_direction(r.index) * lambda;
      }
      case Element_kind::face: {
        const auto f = static_cast<std::size_t>(r.index);
        const double x = rng.uniform01() * cum_[f].back();
        std::size_t i = static_cast<std::size_t>(std::lower_bound(cum_[f].begin(), cum_[f].end(), x) - cum_[f].begin());
        if (i >= tris_[f].size()) i = tris_[f].size() - 1;
        const auto& t = tris_[f][i];
        long u, v;
        do {
          u = 1 + static_cast<long>(rng.below(static_cast<std::size_t>(K - 2)));
          v = 1 + static_cast<long>(rng.below(static_cast<std::size_t>(K - 2)));
        } while (u + v > K - 1);
        const long w = K - u - v;
        return (point(t[0]) * Rational(u) + point(t[1]) * Rational(v) + point(t[2]) * Rational(w)) / Rational(K);
      }
    }
    return Vec3();
  }

  /// A random direction in the (relative interior of the) cone spanned by the unit outward
  /// normals of the faces at the element: for a convex element, a direction in which it is
  /// extreme. Doubles; a proposal only.
  D3 cone_direction(const Element_ref& r, Rng& rng) const {
    std::vector<int> faces;
    switch (r.kind) {
      case Element_kind::vertex: faces = p_.vertex(r.index).faces; break;
      case Element_kind::edge: faces = {p_.edge(r.index).face_left, p_.edge(r.index).face_right}; break;
      case Element_kind::face: faces = {r.index}; break;
    }
    D3 m;
    for (int f : faces) m = m + rng.uniform(0.25, 1.0) * dunit(to_d(p_.face(f).normal));
    return dunit(m);
  }

  double size() const {
    D3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const auto& v : p_.vertices()) {
      const D3 x = to_d(v.point);
      lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
      hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
    }
    return dnorm(hi - lo);
  }

 private:
  const Vec3& point(int input_index) const { return p_.input_points().at(static_cast<std::size_t>(input_index)); }
  const Polyhedron& p_;
  std::vector<std::vector<std::array<int, 3>>> tris_;
  std::vector<std::vector<double>> cum_;
};

bool has_orientation_equalities(Pc_type t) {
  return t == Pc_type::f_f || t == Pc_type::e_f || t == Pc_type::f_e || t == Pc_type::e_e_touch;
}

/// Classifies a detect() answer against the wanted CF; true when it is the CF.
bool verify(const Contact_body& a, const Contact_body& b, const Contact_formation& cf, const Pose& pose,
            Sample_stats& st) {
  const Detect_result r = detect(a, b, pose);
  switch (r.status) {
    case Detect_status::separated: ++st.rejected_separated; return false;
    case Detect_status::penetrating: ++st.rejected_penetrating; return false;
    case Detect_status::contact:
      if (r.cf == cf) return true;
      ++st.rejected_other_cf;
      return false;
  }
  return false;
}

/// One proposed rotation for the PC from its family (see sampling.hpp), aimed in doubles so
/// that the two elements' normal cones face each other.
Quaternion propose_rotation(const Principal_contact& pc, const Orientation_family& fam, const Element_sampler& sa,
                            const Element_sampler& sb, Rng& rng, int K) {
  const D3 m_a = sa.cone_direction(pc.a_ref(), rng);  // A's frame
  const D3 m_b = sb.cone_direction(pc.b_ref(), rng);  // world
  const int k2 = std::max(4, K / 4);                 // per factor of a composed rotation
  if (fam.any) {
    // R m_A ≈ −m_B, then a random spin about m_B.
    const DQ q = dmul(axis_angle(m_b, rng.uniform(-pi, pi)), from_to(m_a, -m_b));
    return rounded(q, K);
  }
  const Quaternion& base = fam.bases[rng.below(fam.bases.size())];
  const DQ b0 = to_dq(base);
  switch (pc.type) {
    case Pc_type::f_f:  // faces: any spin about n_B keeps the contact local
      return spin(fam.world_axis, rng.uniform(-pi, pi), K) * base;
    case Pc_type::e_e_touch: {  // spin about u_B aligning R0 m_A with −m_B
      const D3 k = dunit(to_d(fam.world_axis));
      const double phi = angle_about(k, drot(b0, m_a), -m_b);
      return spin(fam.world_axis, phi, K) * base;
    }
    case Pc_type::e_f: {  // body spin about u_A aligning m_A with −R0ᵀ n_B; random world spin about n_B
      const D3 k = dunit(to_d(fam.body_axis));
      const DQ c0{b0.w, -b0.x, -b0.y, -b0.z};
      const D3 target = drot(c0, -dunit(to_d(fam.world_axis)));
      const double phi = angle_about(k, m_a, target);
      return spin(fam.world_axis, rng.uniform(-pi, pi), k2) * base * spin(fam.body_axis, phi, k2);
    }
    case Pc_type::f_e: {  // world spin about u_B aligning R0 n_A with −m_B; random body spin about n_A
      const D3 k = dunit(to_d(fam.world_axis));
      const double phi = angle_about(k, drot(b0, dunit(to_d(fam.body_axis))), -m_b);
      return spin(fam.world_axis, phi, k2) * base * spin(fam.body_axis, rng.uniform(-pi, pi), k2);
    }
    default: break;
  }
  return base;
}

/// The rational quarter and half turns about an integer axis (those that are rational:
/// a quarter turn is (|a|, a), rational iff |a|² is a square).
std::vector<Quaternion> special_spins(const Vec3& axis) {
  std::vector<Quaternion> out{Quaternion()};
  if (axis.is_zero()) return out;
  out.push_back(Quaternion::from_rationals(0, axis.x, axis.y, axis.z));
  if (auto len = rational_sqrt(dot(axis, axis))) {
    out.push_back(Quaternion::from_rationals(*len, axis.x, axis.y, axis.z));
    out.push_back(Quaternion::from_rationals(*len, -axis.x, -axis.y, -axis.z));
  }
  return out;
}

class Pose_set {
 public:
  bool insert(const Pose& p) { return seen_.insert(to_string(p)).second; }

 private:
  std::unordered_set<std::string> seen_;
};

}  // namespace

// --- public: translations ---------------------------------------------------------------

Pc_translation_rows pc_translation_rows(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc,
                                        const Quaternion& q) {
  a.check(pc.a_ref());
  b.check(pc.b_ref());
  Pc_translation_rows out;
  const Pose at(q, Vec3());
  auto fails = [&](const char* what) {
    out.status = Translations_status::orientation_fails;
    out.reason = to_string(pc) + what;
    return out;
  };
  if (pc.type == Pc_type::e_e_cross && parallel(at.apply_to_vector(a.edge_direction(pc.a)), b.edge_direction(pc.b)))
    return fails(": the edges are parallel at this rotation");
  if (pc.type == Pc_type::f_f && sgn(dot(at.apply_to_vector(a.face(pc.a).normal), b.face(pc.b).normal)) >= 0)
    return fails(": the face normals are not opposite at this rotation");
  Pc_equalities eq = equalities(a, b, pc, at);
  for (const auto& o : eq.orientation)
    if (sgn(dot(at.apply_to_vector(o.a_vector), o.b_vector)) != 0) return fails(": an orientation equality fails at this rotation");
  out.rows = std::move(eq.translational);
  return out;
}

Cf_translations solve_translations(const Contact_formation& cf, const std::vector<const Pc_translation_rows*>& per_pc) {
  Cf_translations out;
  std::vector<Row3> rows;
  for (const Pc_translation_rows* r : per_pc) {
    if (r->status != Translations_status::ok) {
      out.status = r->status;
      out.reason = r->reason;
      return out;
    }
    for (const auto& t : r->rows) rows.push_back({t.coefficient, t.rhs});
  }
  auto s = solve_affine(rows);
  if (!s) {
    out.status = Translations_status::inconsistent;
    out.reason = "the translational equalities of " + to_string(cf) + " have no common solution at this rotation";
    return out;
  }
  out.set = std::move(*s);
  return out;
}

Cf_translations cf_translations(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf,
                                const Quaternion& q) {
  std::vector<Pc_translation_rows> per_pc;
  per_pc.reserve(cf.pcs().size());
  for (const auto& pc : cf.pcs()) {
    per_pc.push_back(pc_translation_rows(a, b, pc, q));
    if (per_pc.back().status != Translations_status::ok) break;  // the first PC that fails says why
  }
  std::vector<const Pc_translation_rows*> ptrs;
  for (const auto& r : per_pc) ptrs.push_back(&r);
  return solve_translations(cf, ptrs);
}

// --- public: orientation families -------------------------------------------------------

Orientation_family orientation_family(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc) {
  a.check(pc.a_ref());
  b.check(pc.b_ref());
  Orientation_family f;
  const std::string name = to_string(pc);
  auto parallel_family = [&](const Vec3& u, const Vec3& v, bool both_senses, const char* what) {
    const Rational p = dot(u, u) * dot(v, v);
    const auto len = rational_sqrt(p);
    if (!len) {
      f.status = Rotation_status::needs_algebraic_numbers;
      f.reason = name + ": " + what + ": |u|²|v|² = " + to_string(p) + " for u = " + vec_text(u) + ", v = " +
                 vec_text(v) + " is not a square, so |u|/|v| is irrational and no rational rotation maps u onto a multiple of v";
      return;
    }
    f.bases.push_back(rotation_onto(u, v, *len));
    if (both_senses) f.bases.push_back(rotation_onto(u, -v, *len));
  };
  auto perpendicular_family = [&](const Vec3& u, const Vec3& n, const char* what) {
    Vec3 w;
    const Rotation_status s = circle_point(u, n, w);
    if (s != Rotation_status::found) {
      f.status = s;
      f.reason = name + ": " + what + (s == Rotation_status::needs_algebraic_numbers
                                           ? ": no rational vector w ⊥ n with |w| = |u| exists (Legendre's equation "
                                             "has no rational solution, decided by Holzer's bound), so no rational "
                                             "rotation makes R u ⊥ n; u = "
                                           : ": the exact decision was not attempted (coefficients beyond the limits); u = ") +
                 vec_text(u) + ", n = " + vec_text(n);
      return;
    }
    f.bases.push_back(rotation_onto(u, w, dot(u, u)));
  };
  switch (pc.type) {
    case Pc_type::f_f: {
      const Vec3& na = a.face(pc.a).normal;
      const Vec3& nb = b.face(pc.b).normal;
      parallel_family(na, -nb, false, "R n_A = -k n_B");
      f.world_axis = nb;
      break;
    }
    case Pc_type::e_e_touch: {
      const Vec3 ua = primitive_direction(a.edge_direction(pc.a)), ub = primitive_direction(b.edge_direction(pc.b));
      parallel_family(ua, ub, true, "R u_A = ±k u_B");
      f.world_axis = ub;
      break;
    }
    case Pc_type::e_f: {
      const Vec3 ua = primitive_direction(a.edge_direction(pc.a));
      const Vec3& nb = b.face(pc.b).normal;
      perpendicular_family(ua, nb, "R u_A ⊥ n_B");
      f.world_axis = nb;
      f.body_axis = ua;
      break;
    }
    case Pc_type::f_e: {
      const Vec3& na = a.face(pc.a).normal;
      const Vec3 ub = primitive_direction(b.edge_direction(pc.b));
      perpendicular_family(na, ub, "(R n_A)·u_B = 0");
      f.world_axis = ub;
      f.body_axis = na;
      break;
    }
    default:
      f.any = true;
      f.bases.push_back(Quaternion());
      break;
  }
  if (f.status != Rotation_status::found) f.bases.clear();
  return f;
}

// --- public: sampling from nothing ------------------------------------------------------

Sample_result sample_cf(const Contact_body& a, const Contact_body& b, const Contact_formation& cf,
                        const Sample_options& options) {
  if (cf.empty()) throw Precondition_error("sample_cf: the empty CF (free space) is not sampled here");
  const Polyhedron& pa = a.polyhedron();
  const Polyhedron& pb = b.polyhedron();
  Sample_result out;
  for (const auto& pc : cf.pcs()) {
    pa.check(pc.a_ref());
    pb.check(pc.b_ref());
    if (auto why = convexity_conflict(pa, pb, pc)) {
      out.status = Sample_status::proved_infeasible;
      out.reason = to_string(pc) + ": " + *why;
      return out;
    }
  }
  // The orientation families of every PC: one that needs irrational rotations decides.
  std::vector<Orientation_family> fams;
  for (const auto& pc : cf.pcs()) {
    fams.push_back(orientation_family(pa, pb, pc));
    if (fams.back().status == Rotation_status::needs_algebraic_numbers) {
      out.status = Sample_status::needs_algebraic_numbers;
      out.reason = fams.back().reason;
      return out;
    }
  }
  for (const auto& f : fams)
    if (f.status == Rotation_status::undecided) {
      out.status = Sample_status::not_found_within_budget;
      out.reason = f.reason;
      return out;
    }
  const Element_sampler sa(pa), sb(pb);
  Rng rng(options.seed);
  Pose_set seen;
  const int K = std::max(4, options.rotation_resolution);
  const int KP = std::max(4, options.point_resolution);
  auto& st = out.stats;

  if (cf.size() == 1) {
    const Principal_contact& pc = cf.pcs()[0];
    const Orientation_family& fam = fams[0];
    while (out.samples.size() < options.count && st.attempts < options.max_attempts) {
      ++st.attempts;
      const Quaternion q = propose_rotation(pc, fam, sa, sb, rng, K);
      const Vec3 p_a = sa.interior_point(pc.a_ref(), rng, KP);
      const Vec3 p_b = sb.interior_point(pc.b_ref(), rng, KP);
      const Rotation_matrix m(q);
      Pose pose(q, p_b - m.apply(p_a));
      if (!verify(a, b, cf, pose, st)) continue;
      if (!seen.insert(pose)) {
        ++st.rejected_other_cf;
        continue;
      }
      ++st.accepted;
      out.samples.push_back(std::move(pose));
    }
  } else {
    // The first PC with orientation equalities leads (else the first PC).
    std::size_t lead = 0;
    for (std::size_t i = 0; i < cf.size(); ++i)
      if (has_orientation_equalities(cf.pcs()[i].type)) {
        lead = i;
        break;
      }
    const Principal_contact& pc = cf.pcs()[lead];
    const Orientation_family& fam = fams[lead];
    const auto world_specials = special_spins(fam.world_axis);
    const auto body_specials = special_spins(fam.body_axis);
    while (out.samples.size() < options.count && st.attempts < options.max_attempts) {
      ++st.attempts;
      Quaternion q;
      if (fam.any || rng.below(2) == 0) {
        q = propose_rotation(pc, fam, sa, sb, rng, K);
      } else {
        const Quaternion& base = fam.bases[rng.below(fam.bases.size())];
        q = world_specials[rng.below(world_specials.size())] * base * body_specials[rng.below(body_specials.size())];
      }
      const Cf_translations ct = cf_translations(pa, pb, cf, q);
      if (ct.status == Translations_status::orientation_fails) {
        ++st.rejected_no_rotation;
        continue;
      }
      if (ct.status == Translations_status::inconsistent) {
        ++st.rejected_no_translation;
        continue;
      }
      const Rotation_matrix m(q);
      const Vec3 guess = sb.interior_point(pc.b_ref(), rng, KP) - m.apply(sa.interior_point(pc.a_ref(), rng, KP));
      Pose pose(q, project(ct.set, guess));
      if (!verify(a, b, cf, pose, st)) continue;
      if (!seen.insert(pose)) {
        ++st.rejected_other_cf;
        continue;
      }
      ++st.accepted;
      out.samples.push_back(std::move(pose));
    }
  }
  if (out.samples.size() >= options.count) {
    out.status = Sample_status::found;
  } else {
    out.status = Sample_status::not_found_within_budget;
    out.reason = std::to_string(out.samples.size()) + " of " + std::to_string(options.count) + " samples of " +
                 to_string(cf) + " within " + std::to_string(options.max_attempts) + " attempts";
  }
  return out;
}

// --- public: sampling near a pose -------------------------------------------------------

Sample_result sample_cf_near(const Contact_body& a, const Contact_body& b, const Contact_formation& cf,
                             const Pose& from, const Sample_options& options) {
  const Polyhedron& pa = a.polyhedron();
  const Polyhedron& pb = b.polyhedron();
  {
    const Detect_result r = detect(a, b, from);
    if (r.status != Detect_status::contact || r.cf != cf)
      throw Precondition_error("sample_cf_near: the start pose " + to_string(from) + " has CF " +
                               (r.status == Detect_status::contact ? to_string(r.cf) : std::string(to_string(r.status))) +
                               ", not " + to_string(cf));
  }
  Sample_result out;
  auto& st = out.stats;
  Rng rng(options.seed);
  Pose_set seen;
  seen.insert(from);
  const double size = Element_sampler(pa).size();

  std::vector<Pose> nodes{from};
  std::vector<std::size_t> depth{0};
  std::vector<std::size_t> open{0};  // nodes of depth < max_depth

  // Isolation: no keeping axis and no translation freedom at the start.
  {
    const Keeping_axes ka = keeping_axes(pa, pb, cf, from);
    const Cf_translations ct = cf_translations(pa, pb, cf, from.rotation());
    if (!ka.any && ka.directions.empty() && ct.status == Translations_status::ok && ct.set.dimension() == 0) {
      out.status = Sample_status::isolated;
      out.samples.push_back(from);
      out.reason = to_string(cf) + ": no rotation axis keeps every orientation equality (keeping_axes is empty) and "
                   "the translations form a single point: no exact-keeping move exists";
      return out;
    }
  }

  double step = options.initial_step;
  auto reject = [&]() {
    ++st.step_shrinks;
    step *= 0.5;
    if (step < options.min_step) step = options.initial_step;
  };
  auto rational_of = [](double x, long den) -> Rational { return Rational(std::lround(x * static_cast<double>(den))) / den; };

  while (out.samples.size() < options.count && st.attempts < options.max_attempts) {
    ++st.attempts;
    if (open.empty()) break;
    const std::size_t parent = open[rng.below(open.size())];
    const Pose& from_pose = nodes[parent];
    const Keeping_axes ka = keeping_axes(pa, pb, cf, from_pose);
    const bool can_rotate = ka.any || !ka.directions.empty();
    const Cf_translations ct0 = cf_translations(pa, pb, cf, from_pose.rotation());
    const bool can_translate = ct0.status == Translations_status::ok && ct0.set.dimension() > 0;
    bool do_rotate = can_rotate, do_translate = can_translate;
    if (can_rotate && can_translate) {
      const std::size_t c = rng.below(3);  // rotate, translate, or both
      do_rotate = c != 1;
      do_translate = c != 0;
    }
    const long den = 64L * std::max(1L, std::lround(1.0 / step));
    Sample_step rec;
    rec.parent = parent == 0 ? -1 : static_cast<long>(parent) - 1;
    Pose pose = from_pose;
    if (do_rotate) {
      Vec3 axis;
      if (ka.any) {
        do {
          axis = Vec3(static_cast<long>(rng.below(7)) - 3, static_cast<long>(rng.below(7)) - 3,
                      static_cast<long>(rng.below(7)) - 3);
        } while (axis.is_zero());
        axis = primitive_direction(axis);
      } else {
        axis = ka.directions[rng.below(ka.directions.size())];
      }
      const double len = dnorm(to_d(axis));
      const double phi = rng.uniform(-step, step);
      Rational s = rational_of(std::tan(phi / 2) / len, den);
      if (sgn(s) == 0) s = Rational(phi < 0 ? -1 : 1) / den;
      // The lines along `axis` whose rotation keeps every translational equality at the
      // parameters σ: c(σ)·(G(t − p) + p) = r(σ), i.e. (c − Gᵀc)·p = r − c·(G t).
      auto solve_line = [&](const std::vector<Rational>& sigmas) -> std::optional<Translation_set> {
        std::vector<Row3> rows;
        for (const Rational& sg : sigmas) {
          const Quaternion gq = Quaternion::from_rationals(1, sg * axis.x, sg * axis.y, sg * axis.z);
          const Rotation_matrix g(gq);
          const Pose at(gq * from_pose.rotation(), Vec3());
          const Vec3 gt = g.apply(from_pose.translation());
          for (const auto& pc : cf.pcs()) {
            if (pc.type == Pc_type::e_e_cross &&
                parallel(at.apply_to_vector(pa.edge_direction(pc.a)), pb.edge_direction(pc.b)))
              return std::nullopt;
            for (const auto& t : equalities(pa, pb, pc, at).translational)
              rows.push_back({t.coefficient - g.apply_transpose(t.coefficient), t.rhs - dot(t.coefficient, gt)});
          }
        }
        return solve_affine(rows);
      };
      bool along = true;
      auto line = solve_line({s / 4, s / 2, 3 * s / 4, s});
      if (!line && !options.keep_equalities_along) {
        line = solve_line({s});
        along = false;
      }
      if (!line) {
        ++st.rejected_no_rotation;
        reject();
        continue;
      }
      // Through the point of the line set nearest a random vertex of A's element of a
      // random PC (a face's or an edge's vertices, or the vertex itself).
      const Principal_contact& pc = cf.pcs()[rng.below(cf.size())];
      std::vector<int> vs;
      if (pc.a_ref().kind == Element_kind::vertex) vs.push_back(pc.a);
      for (const auto& e : pa.boundary(pc.a_ref()))
        if (e.kind == Element_kind::vertex) vs.push_back(e.index);
      const Vec3 guess = pa.vertex(vs[rng.below(vs.size())]).point;
      const Vec3 p = project(*line, from_pose.apply(guess));
      pose = Pose::rotation_about_axis(p, axis, s).compose(from_pose);
      rec.axis = axis;
      rec.point = p;
      rec.parameter = s;
      rec.equalities_kept_along = along;
    }
    if (do_translate) {
      const Cf_translations ct = do_rotate ? cf_translations(pa, pb, cf, pose.rotation()) : ct0;
      if (ct.status != Translations_status::ok) {
        ++(ct.status == Translations_status::orientation_fails ? st.rejected_no_rotation : st.rejected_no_translation);
        reject();
        continue;
      }
      Vec3 delta;
      for (const auto& d : ct.set.directions) {
        const double dn = dnorm(to_d(d));
        delta += d * rational_of(rng.uniform(-step, step) * size / dn, den);
      }
      pose = Pose(pose.rotation(), pose.translation() + delta);
      rec.translation = delta;
    }
    if (!verify(a, b, cf, pose, st)) {
      reject();
      continue;
    }
    if (!seen.insert(pose)) {
      ++st.rejected_other_cf;
      reject();
      continue;
    }
    ++st.accepted;
    step = std::min(options.max_step, step * 1.5);
    nodes.push_back(pose);
    depth.push_back(depth[parent] + 1);
    if (depth.back() < options.max_depth) open.push_back(nodes.size() - 1);
    out.samples.push_back(std::move(pose));
    out.steps.push_back(std::move(rec));
  }
  if (out.samples.size() >= options.count) {
    out.status = Sample_status::found;
  } else {
    out.status = Sample_status::not_found_within_budget;
    out.reason = std::to_string(out.samples.size()) + " of " + std::to_string(options.count) + " samples of " +
                 to_string(cf) + " near the start within " + std::to_string(options.max_attempts) + " attempts";
  }
  return out;
}

}  // namespace cstate
