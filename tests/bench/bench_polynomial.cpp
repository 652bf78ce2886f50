// Google Benchmark of the kernel's exact univariate root machinery (polynomial.hpp), on the
// shapes the motion certifier (DESIGN.md §8) produces: degree 2..12, coefficients of ~200 bits,
// the path parameter on (0, 1) or a sub-interval.
//
//   bm_has_root_filtered_negative  no root near the interval: the interval filter answers
//   bm_has_root_filtered_positive  a simple root inside: endpoint signs / Descartes in intervals
//   bm_has_root_root_at_start      σ·q(σ) on (0, 1) (a contact holding at σ = 0), no root inside
//   bm_has_root_exact              two roots 2^-60 and 2^-59 beyond the right end: exact Descartes
//   bm_first_root_none / _one      first_root on the two sets above
//   bm_real_roots/d                dense random integer polynomials of degree d on (-2, 2)
//   bm_real_roots_big/d            products of d/2 quadratics with 60-bit rational roots, × 2^200
//   bm_sign_at_irrational          sign of a degree-6 g at a root of a degree-8 polynomial
//   bm_sign_at_zero                the same g times the root's polynomial (zero, by gcd)
//   bm_compare_roots               two roots ~2^-40 apart, from different polynomials
// Counters: fraction of has_root calls past the first filter ("exact") and past the
// end-deflation (Descartes bisection), exact gcds per call.
//
// Run: build/tests/bench/cstate_bench_polynomial --benchmark_min_time=0.5
#include "cstate/kernel/polynomial.hpp"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

using cstate::Integer;
using cstate::Polynomial;
using cstate::Rational;
using cstate::Real_root;

Rational Q(long n, long d = 1) {
  Rational r(n, d);
  r.canonicalize();
  return r;
}

Integer random_bits(std::mt19937_64& g, int bits) {
  Integer z = 0;
  for (int b = 0; b < bits; b += 60) z = (z << 60) + Integer(static_cast<unsigned long>(g() >> 4));
  return z;
}

// K · ∏ (x - r_i) · ∏ (x^2 + c_j) with real roots r_i in (1, 5) or (-5, -1), over a random
// ~200-bit K, plus random low bits in every coefficient (keeps them unstructured, and the
// roots where they were up to ~2^-150): positive or negative on (0, 1), no root near it.
Polynomial certifier_like(std::mt19937_64& g, int degree) {
  Polynomial p = Polynomial::constant(1);
  int d = 0;
  while (d < degree) {
    if (degree - d >= 2 && g() % 2 == 0) {
      p *= Polynomial(std::vector<Integer>{Integer(static_cast<long>(1 + g() % 50)), 0, Integer(static_cast<long>(1 + g() % 7))});
      d += 2;
    } else {
      const long num = static_cast<long>(100 + g() % 400), den = 100;
      const long sign = g() % 2 ? 1 : -1;
      p *= Polynomial::linear_with_root(Q(sign * num, den));
      d += 1;
    }
  }
  std::vector<Integer> c = p.coefficients();
  const Integer K = random_bits(g, 200) + 1;
  for (auto& x : c) x = x * K + random_bits(g, 40);
  return Polynomial(std::move(c));
}

std::vector<Polynomial> certifier_set(std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<Polynomial> out;
  for (int i = 0; i < 64; ++i) out.push_back(certifier_like(g, 2 + i % 11));
  return out;
}

void report(benchmark::State& state, const cstate::Polynomial_stats& before) {
  const auto& st = cstate::polynomial_stats();
  const double calls = static_cast<double>(st.has_root_calls - before.has_root_calls);
  if (calls > 0) {
    state.counters["exact"] = static_cast<double>(st.has_root_exact - before.has_root_exact) / calls;
    state.counters["descartes"] = static_cast<double>(st.has_root_descartes - before.has_root_descartes) / calls;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["gcd/call"] = static_cast<double>(st.gcd_exact - before.gcd_exact) / n;
}

void bm_has_root_filtered_negative(benchmark::State& state) {
  const auto set = certifier_set(1);
  const Rational lo = 0, hi = 1;
  const auto before = cstate::polynomial_stats();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cstate::has_root(set[i++ % set.size()], lo, hi));
  report(state, before);
}

void bm_has_root_filtered_positive(benchmark::State& state) {
  // Each polynomial times (x - k/7): one simple root inside (0, 1).
  auto set = certifier_set(2);
  for (std::size_t i = 0; i < set.size(); ++i) set[i] *= Polynomial::linear_with_root(Q(1 + static_cast<long>(i % 6), 7));
  const Rational lo = 0, hi = 1;
  const auto before = cstate::polynomial_stats();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cstate::has_root(set[i++ % set.size()], lo, hi));
  report(state, before);
}

void bm_has_root_root_at_start(benchmark::State& state) {
  auto set = certifier_set(3);
  for (auto& p : set) p *= Polynomial::monomial(1, 1);
  const Rational lo = 0, hi = 1;
  const auto before = cstate::polynomial_stats();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cstate::has_root(set[i++ % set.size()], lo, hi));
  report(state, before);
}

void bm_has_root_exact(benchmark::State& state) {
  // Roots at 1 + 2^-60 and 1 + 2^-59, just beyond the right end of (0, 1): no root inside,
  // but the polynomial is ~2^-119 relative at σ = 1, below any double filter.
  auto set = certifier_set(4);
  const Rational e = Rational(1) / (Integer(1) << 60);
  for (auto& p : set) p = p * Polynomial::linear_with_root(1 + e) * Polynomial::linear_with_root(1 + 2 * e);
  const Rational lo = 0, hi = 1;
  const auto before = cstate::polynomial_stats();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cstate::has_root(set[i++ % set.size()], lo, hi));
  report(state, before);
}

void bm_first_root_none(benchmark::State& state) {
  // first_root on the root-free set of bm_has_root_filtered_negative.
  const auto set = certifier_set(1);
  const Rational lo = 0, hi = 1;
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cstate::first_root(set[i++ % set.size()], lo, hi));
}

void bm_first_root_one(benchmark::State& state) {
  // first_root on the set of bm_has_root_filtered_positive (a rational root k/7 inside).
  auto set = certifier_set(2);
  for (std::size_t i = 0; i < set.size(); ++i) set[i] *= Polynomial::linear_with_root(Q(1 + static_cast<long>(i % 6), 7));
  const Rational lo = 0, hi = 1;
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cstate::first_root(set[i++ % set.size()], lo, hi));
}

void bm_real_roots(benchmark::State& state) {
  const int d = static_cast<int>(state.range(0));
  std::mt19937_64 g(5);
  std::vector<Polynomial> set;
  for (int k = 0; k < 32; ++k) {
    std::vector<Integer> c(static_cast<std::size_t>(d) + 1);
    for (auto& x : c) x = Integer(static_cast<long>(g() % 2001) - 1000);
    if (sgn(c.back()) == 0) c.back() = 1;
    set.emplace_back(std::move(c));
  }
  const Rational lo = -2, hi = 2;
  std::size_t i = 0, roots = 0;
  for (auto _ : state) {
    auto r = cstate::real_roots(set[i++ % set.size()], lo, hi);
    roots += r.size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["roots"] = static_cast<double>(roots) / static_cast<double>(state.iterations());
}

void bm_real_roots_big(benchmark::State& state) {
  // ∏ (b x - a)(x^2 - m) style: d/2 factors (b_i x - a_i)(x - c_i) with 60-bit rationals in
  // (0, 1), half of them replaced by x^2 - m (m = 2, 3, 5, ...): rational and irrational roots.
  const int d = static_cast<int>(state.range(0));
  std::mt19937_64 g(6);
  std::vector<Polynomial> set;
  const long ms[] = {2, 3, 5, 6, 7, 10};
  for (int k = 0; k < 16; ++k) {
    Polynomial p = Polynomial::constant(Integer(1) << 200);
    for (int f = 0; f < d / 2; ++f) {
      if (f % 2 == 0) {
        Integer b = random_bits(g, 60) + 2, a = random_bits(g, 60) % b;
        Rational r(a, b);
        r.canonicalize();
        p *= Polynomial::linear_with_root(r);
        p *= Polynomial::linear_with_root(Q(static_cast<long>(g() % 1000), 1000));
      } else {
        p *= Polynomial(std::vector<Integer>{Integer(-ms[(f / 2) % 6]), 0, 1});
      }
    }
    set.push_back(p);
  }
  const Rational lo = -3, hi = 3;
  std::size_t i = 0, roots = 0;
  for (auto _ : state) {
    auto r = cstate::real_roots(set[i++ % set.size()], lo, hi);
    roots += r.size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["roots"] = static_cast<double>(roots) / static_cast<double>(state.iterations());
}

// Irrational roots of random degree-8 polynomials, and random degree-6 g.
struct Sign_case {
  std::vector<Real_root> roots;
  std::vector<Polynomial> g;
};

const Sign_case& sign_case() {
  static const Sign_case c = [] {
    Sign_case s;
    std::mt19937_64 gen(7);
    while (s.roots.size() < 32) {
      std::vector<Integer> c(9);
      for (auto& x : c) x = Integer(static_cast<long>(gen() % 2001) - 1000);
      c.back() = 1 + static_cast<long>(gen() % 100);
      for (auto& r : cstate::real_roots(Polynomial(c), -2, 2))
        if (!r.is_rational()) s.roots.push_back(r);
    }
    for (int k = 0; k < 32; ++k) {
      std::vector<Integer> c(7);
      for (auto& x : c) x = random_bits(gen, 100) - random_bits(gen, 100);
      s.g.emplace_back(std::move(c));
    }
    return s;
  }();
  return c;
}

// Per-call time of a batch benchmark: the iteration time divided by the calls it made
// (the copies of the roots, refined by each call, are made with the timer paused).
void per_call(benchmark::State& state, double calls) {
  state.counters["per_call"] = benchmark::Counter(calls, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void bm_sign_at_irrational(benchmark::State& state) {
  const Sign_case& c = sign_case();
  const auto before = cstate::polynomial_stats();
  double calls = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<Real_root> roots = c.roots;
    state.ResumeTiming();
    for (std::size_t i = 0; i < roots.size(); ++i) benchmark::DoNotOptimize(cstate::sign_at(c.g[i % c.g.size()], roots[i]));
    calls += static_cast<double>(roots.size());
  }
  const auto& st = cstate::polynomial_stats();
  state.counters["past_filter"] = static_cast<double>(st.sign_at_exact - before.sign_at_exact) / calls;
  per_call(state, calls);
}

void bm_sign_at_zero(benchmark::State& state) {
  const Sign_case& c = sign_case();
  std::vector<Polynomial> g;
  for (std::size_t k = 0; k < c.roots.size(); ++k) g.push_back(c.g[k % c.g.size()] * c.roots[k].polynomial());
  const auto before = cstate::polynomial_stats();
  double calls = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<Real_root> roots = c.roots;
    state.ResumeTiming();
    for (std::size_t i = 0; i < roots.size(); ++i) benchmark::DoNotOptimize(cstate::sign_at(g[i], roots[i]));
    calls += static_cast<double>(roots.size());
  }
  const auto& st = cstate::polynomial_stats();
  state.counters["gcd/call"] = static_cast<double>(st.gcd_exact - before.gcd_exact) / calls;
  per_call(state, calls);
}

void bm_compare_roots(benchmark::State& state) {
  // √2 against the root of 2^80 (x^2 - 2) - 1 (larger by ~2^-82): separated only by refinement.
  const Polynomial a(std::vector<Integer>{-2, 0, 1});
  const Integer k = Integer(1) << 80;
  const Polynomial b(std::vector<Integer>{-2 * k - 1, 0, k});
  const Real_root ra(a, 1, 2), rb(b, 1, 2);
  for (auto _ : state) {
    state.PauseTiming();
    Real_root x = ra, y = rb;
    state.ResumeTiming();
    benchmark::DoNotOptimize(cstate::compare(x, y));
  }
}

}  // namespace

BENCHMARK(bm_has_root_filtered_negative)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_has_root_filtered_positive)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_has_root_root_at_start)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_has_root_exact)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_first_root_none)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_first_root_one)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_real_roots)->Arg(4)->Arg(8)->Arg(12)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_real_roots_big)->Arg(4)->Arg(8)->Arg(12)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_sign_at_irrational)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_sign_at_zero)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_compare_roots)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
