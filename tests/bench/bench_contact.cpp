// Google Benchmark of contact detection, detect() (interval filter + exact fallback)
// against internal::detect_double() (the same code on plain doubles, not exact), for pairs
// of about 12 faces (cube.off on box.off), 100 faces per body (comb_25.off with itself) and
// 1000 faces per body (comb.off with itself), on contact poses:
//  * "flat": A's face exactly on a face of B, turned about that face's normal by a random
//    rational rotation and slid by a random rational offset (f-f, often with rational
//    coordinates the filter cannot settle);
//  * "tilted": a random rational rotation, then A's lowest vertex along a face normal of B
//    moved exactly into that face plane (v-f, e-f, v-e, ... or penetration; only the poses
//    that touch are kept);
//  * "generic": random rational poses around B (mostly separated or penetrating).
// Counters: candidate pairs per call, exact tests per call, touching pairs per call.
//
// Run: ./dev bench   (or build-bench/tests/bench/cstate_bench_contact --benchmark_min_time=0.5)
#include "cstate/contact/detect.hpp"
#include "cstate/contact/internal/detect_internal.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>

namespace {

using namespace cstate;

const Contact_body& body(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Contact_body>> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache
             .emplace(name, std::make_unique<Contact_body>(
                                read_polyhedron(std::string(CSTATE_SOURCE_DIR) + "/datasets/models/" + name + ".off")))
             .first;
  return *it->second;
}

Rational frac(long n, long d) { return Rational(n) / d; }

Quaternion random_quaternion(std::mt19937_64& g) {
  std::uniform_int_distribution<long> c(-6, 6);
  for (;;) {
    long w = c(g), x = c(g), y = c(g), z = c(g);
    if (w || x || y || z) return Quaternion(w, x, y, z);
  }
}

// Tilted contact poses that touch.
std::vector<Pose> tilted(const Contact_body& a, const Contact_body& b, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<Pose> out;
  const auto& faces = b.polyhedron().faces();
  while (out.size() < 256) {
    Quaternion q = random_quaternion(g);
    Pose rot(q, Vec3());
    const auto& f = faces[std::uniform_int_distribution<std::size_t>(0, faces.size() - 1)(g)];
    Vec3 low;
    Rational m;
    bool first = true;
    for (const auto& v : a.polyhedron().vertices()) {
      Vec3 x = rot.apply(v.point);
      Rational d = dot(f.normal, x);
      if (first || d < m) {
        m = d;
        low = x;
        first = false;
      }
    }
    const auto& loop = f.loops[0];
    const Vec3& p = b.polyhedron().vertex(loop[std::uniform_int_distribution<std::size_t>(0, loop.size() - 1)(g)]).point;
    const Vec3& r = b.polyhedron().vertex(loop[(std::uniform_int_distribution<std::size_t>(0, loop.size() - 1)(g))]).point;
    Vec3 target = p + frac(static_cast<long>(g() % 5), 8) * (r - p);
    Vec3 t0 = target - low;
    Vec3 t = t0 + ((f.offset - m - dot(f.normal, t0)) / dot(f.normal, f.normal)) * f.normal;
    Pose pose(q, t);
    if (relation(a.body(), b.body(), pose) == Relation::touching) out.push_back(pose);
  }
  return out;
}

// Flat contact poses: A's face 0 on B's top face (+z), turned about z, slid in x and y.
std::vector<Pose> flat(const Contact_body& a, const Contact_body& b, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<Pose> out;
  // A's bottom (z = 0 in A's frame for the bundled models) on B's highest plane z = zmax.
  Rational zmax = b.polyhedron().vertex(0).point.z;
  for (const auto& v : b.polyhedron().vertices()) zmax = std::max(zmax, v.point.z);
  while (out.size() < 256) {
    std::uniform_int_distribution<long> c(-6, 6);
    long w = c(g), z = c(g);
    if (!w && !z) continue;
    Pose pose(Quaternion(w, 0, 0, z), Vec3(frac(static_cast<long>(g() % 17), 16), frac(static_cast<long>(g() % 17), 16), zmax));
    if (relation(a.body(), b.body(), pose) == Relation::touching) out.push_back(pose);
  }
  return out;
}

// Generic poses: a random rational rotation and a translation putting A's first vertex
// anywhere in B's bounding box (mostly separated or penetrating: detect() returns after
// the exact non-penetration test).
std::vector<Pose> generic(const Contact_body& a, const Contact_body& b, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  Vec3 lo = b.polyhedron().vertex(0).point, hi = lo;
  for (const auto& v : b.polyhedron().vertices())
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], v.point[k]);
      hi[k] = std::max(hi[k], v.point[k]);
    }
  std::vector<Pose> out;
  while (out.size() < 256) {
    Quaternion q = random_quaternion(g);
    Vec3 t;
    for (int k = 0; k < 3; ++k) t[k] = lo[k] - 1 + (hi[k] - lo[k] + 2) * frac(static_cast<long>(g() % 65), 64);
    out.emplace_back(q, t - Pose(q, Vec3()).apply(a.polyhedron().vertex(0).point));
  }
  return out;
}

enum class Kind { flat, tilted, generic };
struct Scenario {
  const char* a;
  const char* b;
  Kind kind;
};
const Scenario scenarios[] = {{"cube", "box", Kind::flat},         {"cube", "box", Kind::tilted},
                              {"cube", "box", Kind::generic},      {"comb_25", "comb_25", Kind::flat},
                              {"comb_25", "comb_25", Kind::tilted}, {"comb_25", "comb_25", Kind::generic},
                              {"comb", "comb", Kind::flat},         {"comb", "comb", Kind::tilted},
                              {"comb", "comb", Kind::generic}};

const std::vector<Pose>& poses(int i) {
  static std::map<int, std::vector<Pose>> cache;
  auto it = cache.find(i);
  if (it == cache.end()) {
    const Scenario& s = scenarios[i];
    const auto& a = body(s.a);
    const auto& b = body(s.b);
    it = cache.emplace(i, s.kind == Kind::tilted ? tilted(a, b, 5) : s.kind == Kind::flat ? flat(a, b, 9) : generic(a, b, 3))
             .first;
  }
  return it->second;
}

std::string label(int i, const char* kind) {
  const Scenario& s = scenarios[i];
  return std::string(s.a) + "/" + s.b + (s.kind == Kind::tilted ? " tilted " : s.kind == Kind::flat ? " flat " : " generic ") +
         kind;
}

void bm_detect(benchmark::State& state) {
  const int i = static_cast<int>(state.range(0));
  const auto& a = body(scenarios[i].a);
  const auto& b = body(scenarios[i].b);
  const auto& ps = poses(i);
  Detect_stats st;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(detect(a, b, ps[k], &st));
    if (++k == ps.size()) k = 0;
  }
  const double n = static_cast<double>(st.calls);
  state.counters["candidates"] = static_cast<double>(st.candidate_pairs) / n;
  state.counters["exact_tests"] = static_cast<double>(st.exact_tests) / n;
  state.counters["gmp_tests"] = static_cast<double>(st.gmp_tests) / n;
  state.counters["int128_tests"] = static_cast<double>(st.int128_tests) / n;
  state.counters["touching"] = static_cast<double>(st.touching_pairs) / n;
  const char* kinds[] = {"vv", "ve", "vf", "ev", "ee", "ef", "fv", "fe", "ff"};
  for (int k = 0; k < 9; ++k)
    if (st.exact_by_kinds[k]) state.counters[std::string("x_") + kinds[k]] = static_cast<double>(st.exact_by_kinds[k]) / n;
  state.counters["faces"] = static_cast<double>(a.polyhedron().faces().size() + b.polyhedron().faces().size());
  state.SetLabel(label(i, "filtered-exact"));
}

void bm_detect_double(benchmark::State& state) {
  const int i = static_cast<int>(state.range(0));
  const auto& a = body(scenarios[i].a);
  const auto& b = body(scenarios[i].b);
  const auto& ps = poses(i);
  std::size_t wrong = 0;
  for (const Pose& p : ps) {
    auto d = internal::detect_double(a, b, p);
    auto e = detect(a, b, p);
    if (d.status != e.status || d.cf != e.cf) ++wrong;
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(internal::detect_double(a, b, ps[k]));
    if (++k == ps.size()) k = 0;
  }
  state.counters["wrong_frac"] = static_cast<double>(wrong) / static_cast<double>(ps.size());
  state.SetLabel(label(i, "double (not exact)"));
}

// One iteration = one call on each of the scenario's 256 poses, in order (after one pass
// that warms the bodies' lazily built data): every iteration does the same work, so
// instruction counts (callgrind, --benchmark_min_time=0) and times compare between builds
// exactly. items_per_second: calls per second over the pass.
template <bool Exact>
void bm_pass(benchmark::State& state) {
  const int i = static_cast<int>(state.range(0));
  const auto& a = body(scenarios[i].a);
  const auto& b = body(scenarios[i].b);
  const auto& ps = poses(i);
  auto call = [&](const Pose& p) { return Exact ? detect(a, b, p) : internal::detect_double(a, b, p); };
  for (const Pose& p : ps) benchmark::DoNotOptimize(call(p));
  for (auto _ : state)
    for (const Pose& p : ps) benchmark::DoNotOptimize(call(p));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * ps.size()));
  state.SetLabel(label(i, Exact ? "filtered-exact, pass" : "double (not exact), pass"));
}

}  // namespace

BENCHMARK(bm_detect)->DenseRange(0, 8)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_detect_double)->DenseRange(0, 8)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(bm_pass, true)->Name("bm_detect_pass")->DenseRange(0, 8)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(bm_pass, false)->Name("bm_detect_double_pass")->DenseRange(0, 8)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
