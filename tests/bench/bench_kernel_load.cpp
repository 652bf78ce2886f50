// Google Benchmark of model loading: read_polyhedron (OFF parse with exact numbers) plus
// Polyhedron construction and validation (closed, manifold, planar simple faces, exact
// self-intersection test, merging, element ids). Not Body / convex decomposition.
//
// Issue 6 targets for the whole load: <= 2 s for a closed 5,000-face mesh, <= 20 s for
// 50,000 faces. The meshes are generated here (nothing is read from outside the build):
//  * height_field/n: a closed "terrain box": the top is an n x n grid of rational points
//    (i/3, j/3, 4 + h/16) with pseudo-random h in 0..15, two triangles per cell (2n² faces,
//    non-convex, saddle vertices, few coplanar neighbours); four walls, each one (n+3)-gon,
//    and a square bottom. n = 50 gives 5,005 faces, n = 158 gives 49,933.
//  * rod/m: a long thin square tube along y (width 1/10, length m) whose rings wobble in z,
//    4 m quads: every box overlaps every other along x (a sweep along x alone is quadratic),
//    and the two side walls merge into two (2m+2)-gons.
//  * prism/k: a prism over a convex k-gon of exact rational points on the unit circle
//    ((1-t²)/(1+t²), 2t/(1+t²)): two k-sided caps, k side quads.
//
//
// BM_first_queries_*: the height fields and gear/k/layers (a pinion look-alike, see gear())
// as two bodies A and B:
// load, Body construction, then the first relation() queries at three exact poses —
// touching (A translated so that its lowest vertex, the least in (z, x, y), lies on B's
// highest vertex: A ⊂ {z ≥ c}, B ⊂ {z ≤ c}, one common point), penetrating (translated by
// (1/3, 1/5, 1/7): the overlap of a body with a slightly shifted copy of itself), separated
// (translated by 2 h + 1 along z, h the height). The first query pays the preparation (for
// these non-convex bodies beyond the thresholds: the surface method's triangle data, no
// convex decomposition). Counters: seconds per step and the three answers (0 separated,
// 1 touching, 2 penetrating).
//
// Run: build-bench/tests/bench/cstate_bench_kernel_load
#include "cstate/kernel/non_penetration.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Off {
  std::vector<std::string> points;            // "x y z"
  std::vector<std::vector<int>> faces;
  std::string text() const {
    std::ostringstream o;
    o << "OFF\n" << points.size() << " " << faces.size() << " 0\n";
    for (const auto& p : points) o << p << "\n";
    for (const auto& f : faces) {
      o << f.size();
      for (int i : f) o << " " << i;
      o << "\n";
    }
    return o.str();
  }
};

std::string frac(long p, long q) { return q == 1 ? std::to_string(p) : std::to_string(p) + "/" + std::to_string(q); }

Off height_field(int n) {
  Off m;
  auto id = [n](int i, int j) { return i * (n + 1) + j; };
  unsigned long s = 12345;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      s = s * 6364136223846793005UL + 1442695040888963407UL;
      const long h = static_cast<long>((s >> 33) % 16);
      m.points.push_back(frac(i, 3) + " " + frac(j, 3) + " " + frac(64 + h, 16));
    }
  const int b = static_cast<int>(m.points.size());  // B00, Bn0, Bnn, B0n
  m.points.push_back("0 0 0");
  m.points.push_back(frac(n, 3) + " 0 0");
  m.points.push_back(frac(n, 3) + " " + frac(n, 3) + " 0");
  m.points.push_back("0 " + frac(n, 3) + " 0");
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {  // CCW seen from +z
      m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  m.faces.push_back({b, b + 3, b + 2, b + 1});  // bottom, CCW seen from -z
  std::vector<int> w;
  w = {b, b + 1};  // y = 0, seen from -y: right is +x
  for (int i = n; i >= 0; --i) w.push_back(id(i, 0));
  m.faces.push_back(w);
  w = {b + 1, b + 2};  // x = n/3, seen from +x: right is +y
  for (int j = n; j >= 0; --j) w.push_back(id(n, j));
  m.faces.push_back(w);
  w = {b + 2, b + 3};  // y = n/3, seen from +y: right is -x
  for (int i = 0; i <= n; ++i) w.push_back(id(i, n));
  m.faces.push_back(w);
  w = {b + 3, b};  // x = 0, seen from -x: right is -y
  for (int j = 0; j <= n; ++j) w.push_back(id(0, j));
  m.faces.push_back(w);
  return m;
}

Off rod(int len) {
  Off m;
  for (int j = 0; j <= len; ++j) {  // ring j: (0,0) (1,0) (1,1) (0,1) in (x, z) tenths, z wobbles
    const long z0 = (j % 2) * 1, z1 = z0 + 2;
    const std::string y = std::to_string(j);
    m.points.push_back("0 " + y + " " + frac(z0, 20));
    m.points.push_back("1/10 " + y + " " + frac(z0, 20));
    m.points.push_back("1/10 " + y + " " + frac(z1, 20));
    m.points.push_back("0 " + y + " " + frac(z1, 20));
  }
  for (int j = 0; j < len; ++j) {
    const int a = 4 * j, c = 4 * (j + 1);
    for (int k = 0; k < 4; ++k) {
      const int k1 = (k + 1) % 4;
      m.faces.push_back({a + k, c + k, c + k1, a + k1});  // outward: ring order is CW seen from +y
    }
  }
  m.faces.push_back({0, 1, 2, 3});
  m.faces.push_back({4 * len + 3, 4 * len + 2, 4 * len + 1, 4 * len});
  return m;
}

Off prism(int k) {
  Off m;
  for (int z = 0; z <= 1; ++z)
    for (int i = 0; i < k; ++i) {
      // t = tan(θ/2) from -1 (θ = -90°) up over k steps to just below 1 is only half a
      // circle; use t in (-3, 3) for a convex polygon covering most of it.
      const long q = k, p = -3 * q + (6 * q * i) / k;  // t = p / q
      const long den = p * p + q * q;
      m.points.push_back(frac(q * q - p * p, den) + " " + frac(2 * p * q, den) + " " + std::to_string(z));
    }
  std::vector<int> bottom, top;
  for (int i = k - 1; i >= 0; --i) bottom.push_back(i);
  for (int i = 0; i < k; ++i) top.push_back(k + i);
  m.faces.push_back(bottom);
  m.faces.push_back(top);
  for (int i = 0; i < k; ++i) m.faces.push_back({i, (i + 1) % k, k + (i + 1) % k, k + i});
  return m;
}

// A pinion look-alike: k teeth (star polygon of 2k corners at radii 1000 and 900) in
// `layers` layers, each ring turned by a quarter of a tooth pitch over the previous one
// (so no two side triangles are coplanar), integer coordinates; two 2k-gon caps and
// 2 · 2k · layers side triangles.
Off gear(int k, int layers) {
  Off m;
  const double pi = 3.14159265358979323846;
  const int n = 2 * k;
  for (int l = 0; l <= layers; ++l)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * pi * (i + 0.25 * l) / n, r = i % 2 ? 900.0 : 1000.0;
      m.points.push_back(std::to_string(std::lround(r * std::cos(a) * 100)) + " " +
                         std::to_string(std::lround(r * std::sin(a) * 100)) + " " + std::to_string(l * 2000));
    }
  std::vector<int> bottom, top;
  for (int i = n - 1; i >= 0; --i) bottom.push_back(i);
  for (int i = 0; i < n; ++i) top.push_back(layers * n + i);
  m.faces.push_back(bottom);
  m.faces.push_back(top);
  for (int l = 0; l < layers; ++l)
    for (int i = 0; i < n; ++i) {
      const int a = l * n + i, b = l * n + (i + 1) % n, c = a + n, d = b + n;
      m.faces.push_back({a, b, d});
      m.faces.push_back({a, d, c});
    }
  return m;
}

std::string write_temp(const std::string& name, const Off& m) {
  const std::string path = (std::filesystem::temp_directory_path() / ("cstate_bench_" + name + ".off")).string();
  std::ofstream(path) << m.text();
  return path;
}

void run(benchmark::State& state, const std::string& path) {
  std::size_t faces = 0;
  for (auto _ : state) {
    auto p = cstate::read_polyhedron(path);
    faces = p.triangles().size();
    benchmark::DoNotOptimize(faces);
  }
  state.counters["triangles"] = static_cast<double>(faces);
  std::filesystem::remove(path);
}

void BM_load_height_field(benchmark::State& state) {
  run(state, write_temp("hf" + std::to_string(state.range(0)), height_field(static_cast<int>(state.range(0)))));
}
void BM_load_rod(benchmark::State& state) {
  run(state, write_temp("rod" + std::to_string(state.range(0)), rod(static_cast<int>(state.range(0)))));
}
void BM_load_prism(benchmark::State& state) {
  run(state, write_temp("prism" + std::to_string(state.range(0)), prism(static_cast<int>(state.range(0)))));
}

double seconds_since(std::chrono::steady_clock::time_point& t) {
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

void first_queries(benchmark::State& state, const std::string& path) {
  using cstate::Rational;
  using cstate::Vec3;
  double load = 0, body = 0, touch = 0, pen = 0, sep = 0;
  int answers[3] = {0, 0, 0};
  std::size_t faces = 0;
  for (auto _ : state) {
    auto t = std::chrono::steady_clock::now();
    const cstate::Polyhedron p = cstate::read_polyhedron(path);
    load += seconds_since(t);
    const cstate::Body a(p), b(p);
    body += seconds_since(t);
    faces = p.faces().size();
    const auto& vs = p.vertices();
    auto key = [](const Vec3& x) { return std::array<Rational, 3>{x.z, x.x, x.y}; };
    Vec3 lo = vs[0].point, hi = vs[0].point;
    for (const auto& v : vs) {
      if (key(v.point) < key(lo)) lo = v.point;
      if (key(hi) < key(v.point)) hi = v.point;
    }
    const Rational h = hi.z - lo.z;
    const cstate::Relation rt = cstate::relation(a, b, cstate::Pose::translation_by(hi - lo));
    touch += seconds_since(t);
    const cstate::Relation rp = cstate::relation(a, b, cstate::Pose::translation_by(Vec3(Rational(1) / 3, Rational(1) / 5, Rational(1) / 7)));
    pen += seconds_since(t);
    const cstate::Relation rs = cstate::relation(a, b, cstate::Pose::translation_by(Vec3(0, 0, 2 * h + 1)));
    sep += seconds_since(t);
    answers[0] = static_cast<int>(rt);
    answers[1] = static_cast<int>(rp);
    answers[2] = static_cast<int>(rs);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["load_s"] = load / n;
  state.counters["body_s"] = body / n;
  state.counters["first_query_touching_s"] = touch / n;
  state.counters["query_penetrating_s"] = pen / n;
  state.counters["query_separated_s"] = sep / n;
  state.counters["total_s"] = (load + body + touch + pen + sep) / n;
  state.counters["answer_touching"] = answers[0];
  state.counters["answer_penetrating"] = answers[1];
  state.counters["answer_separated"] = answers[2];
  std::filesystem::remove(path);
}

void BM_first_queries_height_field(benchmark::State& state) {
  first_queries(state, write_temp("qhf" + std::to_string(state.range(0)), height_field(static_cast<int>(state.range(0)))));
}
void BM_first_queries_gear(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0)), layers = static_cast<int>(state.range(1));
  first_queries(state, write_temp("qgear" + std::to_string(k), gear(k, layers)));
}

}  // namespace

BENCHMARK(BM_first_queries_height_field)->Arg(50)->Arg(158)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_first_queries_gear)->Args({250, 5})->Args({1250, 10})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_load_height_field)->Arg(50)->Arg(158)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_load_rod)->Arg(2500)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_load_prism)->Arg(500)->Arg(2000)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
