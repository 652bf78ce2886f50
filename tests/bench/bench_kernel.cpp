// Google Benchmark of the kernel's non-penetration queries (DESIGN.md §5).
//
// Per query: relation() (interval filter + exact fallback) against internal::relation_double()
// (the same code on plain doubles, not exact), for a box pair (box.off with itself) and a
// pair of ~1000-face bodies (comb.off with itself), on generic random rational poses and on
// touching poses (A's extreme vertex along a face normal of B put exactly in that face plane,
// or a point of A put exactly on a point of B). Counters: fraction of queries that ran the
// exact path, fraction of exact axis tests, piece pairs per query, and the answer mix.
// Also: Body construction (convex decomposition, and the lazy construction alone), one Nef
// oracle query, and reading + decomposing closed meshes from CGAL's data (bm_cgal_mesh).
//
// Run: build-np/tests/bench/cstate_bench_kernel --benchmark_min_time=0.5
#include "cstate/kernel/internal/nef_oracle.hpp"
#include "cstate/kernel/internal/relation_builds.hpp"
#include "cstate/kernel/internal/surface_relation.hpp"
#include "cstate/kernel/non_penetration.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using cstate::Body;
using cstate::Polyhedron;
using cstate::Pose;
using cstate::Quaternion;
using cstate::Rational;
using cstate::Relation;
using cstate::Vec3;

std::string model_path(const std::string& name) {
  return std::string(CSTATE_SOURCE_DIR) + "/datasets/models/" + name + ".off";
}

struct Model {
  Polyhedron poly;
  Body body;
  Body surface;  // the same body, decided by the surface method
  explicit Model(Polyhedron p)
      : poly(std::move(p)), body(poly), surface(cstate::internal::make_body(poly, cstate::internal::Relation_method::surface)) {}
};

const Model& model(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Model>> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, std::make_unique<Model>(cstate::read_polyhedron(model_path(name)))).first;
  return *it->second;
}

Rational rational(std::mt19937_64& g, const Rational& lo, const Rational& hi) {
  long d = std::uniform_int_distribution<long>(1, 64)(g);
  Rational f(std::uniform_int_distribution<long>(0, d)(g), d);
  f.canonicalize();
  return lo + (hi - lo) * f;
}

Quaternion random_quaternion(std::mt19937_64& g) {
  std::uniform_int_distribution<long> c(-6, 6);
  for (;;) {
    long w = c(g), x = c(g), y = c(g), z = c(g);
    if (w != 0 || x != 0 || y != 0 || z != 0) return Quaternion(w, x, y, z);
  }
}

std::array<Vec3, 2> bounds(const std::vector<Vec3>& pts) {
  Vec3 lo = pts[0], hi = pts[0];
  for (const Vec3& x : pts)
    for (int i = 0; i < 3; ++i) {
      if (x[i] < lo[i]) lo[i] = x[i];
      if (x[i] > hi[i]) hi[i] = x[i];
    }
  return {lo, hi};
}

// Generic: random rotation, A's centre uniformly in B's box enlarged by `margin`.
std::vector<Pose> generic_poses(const Model& a, const Model& b, const Rational& margin, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  auto ba = bounds(a.poly.input_points());
  auto bb = bounds(b.poly.input_points());
  Vec3 ca = (ba[0] + ba[1]) / Rational(2);
  std::vector<Pose> out;
  for (int k = 0; k < 512; ++k) {
    Quaternion q = random_quaternion(g);
    Pose rot(q, Vec3());
    Vec3 target;
    for (int i = 0; i < 3; ++i) target[i] = rational(g, bb[0][i] - margin, bb[1][i] + margin);
    out.emplace_back(q, target - rot.apply(ca));
  }
  return out;
}

// Touching candidates: random rotation; either A's lowest vertex along the normal n of a
// random face of B is put in that face's plane at a random vertex of the face, or a random
// vertex of A is put on a random vertex of B. Most are touching, some penetrate.
std::vector<Pose> touching_poses(const Model& a, const Model& b, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<Pose> out;
  const auto& faces = b.poly.faces();
  for (int k = 0; k < 512; ++k) {
    Quaternion q = random_quaternion(g);
    Pose rot(q, Vec3());
    if (k % 2 == 0) {
      const auto& f = faces[std::uniform_int_distribution<std::size_t>(0, faces.size() - 1)(g)];
      Vec3 low;
      Rational m;
      bool first = true;
      for (const auto& v : a.poly.vertices()) {
        Vec3 x = rot.apply(v.point);
        Rational d = cstate::dot(f.normal, x);
        if (first || d < m) {
          m = d;
          low = x;
          first = false;
        }
      }
      const auto& loop = f.loops[0];
      const Vec3& p = b.poly.vertex(loop[std::uniform_int_distribution<std::size_t>(0, loop.size() - 1)(g)]).point;
      Vec3 t0 = p - low;
      Vec3 t = t0 + ((f.offset - m - cstate::dot(f.normal, t0)) / cstate::dot(f.normal, f.normal)) * f.normal;
      out.emplace_back(q, t);
    } else {
      const auto& va = a.poly.vertices()[std::uniform_int_distribution<std::size_t>(0, a.poly.vertices().size() - 1)(g)];
      const auto& vb = b.poly.vertices()[std::uniform_int_distribution<std::size_t>(0, b.poly.vertices().size() - 1)(g)];
      out.emplace_back(q, vb.point - rot.apply(va.point));
    }
  }
  return out;
}

struct Scenario {
  const char* a;
  const char* b;
  bool touching;
};

const std::vector<Pose>& poses(const Scenario& s) {
  static std::map<std::string, std::vector<Pose>> cache;
  std::string key = std::string(s.a) + "/" + s.b + (s.touching ? "/t" : "/g");
  auto it = cache.find(key);
  if (it == cache.end()) {
    const Model& a = model(s.a);
    const Model& b = model(s.b);
    auto bb = bounds(b.poly.input_points());
    Rational margin = (bb[1].x - bb[0].x + bb[1].y - bb[0].y + bb[1].z - bb[0].z) / Rational(6);
    if (margin > 10) margin = 10;
    it = cache.emplace(key, s.touching ? touching_poses(a, b, 7) : generic_poses(a, b, margin, 11)).first;
  }
  return it->second;
}

const Scenario scenarios[] = {
    {"box", "box", false}, {"box", "box", true}, {"comb", "comb", false}, {"comb", "comb", true}};

void mix_counters(benchmark::State& state, const std::vector<Relation>& answers) {
  double n[3] = {0, 0, 0};
  for (Relation r : answers) n[static_cast<int>(r)] += 1;
  double total = static_cast<double>(answers.size());
  state.counters["separated"] = n[0] / total;
  state.counters["touching"] = n[1] / total;
  state.counters["penetrating"] = n[2] / total;
}

void bm_relation(benchmark::State& state) {
  const Scenario& s = scenarios[state.range(0)];
  const Model& a = model(s.a);
  const Model& b = model(s.b);
  const auto& ps = poses(s);
  cstate::Relation_stats stats;
  std::vector<Relation> answers;
  for (const Pose& p : ps) answers.push_back(cstate::relation(a.body, b.body, p));
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cstate::relation(a.body, b.body, ps[k], &stats));
    if (++k == ps.size()) k = 0;
  }
  const double q = static_cast<double>(stats.queries);
  // exact: an exact stage (128-bit or GMP) ran; gmp: the GMP stage ran.
  state.counters["exact_query_frac"] = static_cast<double>(stats.queries_with_exact) / q;
  state.counters["gmp_query_frac"] = static_cast<double>(stats.queries_with_gmp) / q;
  state.counters["exact_axis_frac"] =
      stats.axis_tests ? static_cast<double>(stats.exact_axis_tests) / static_cast<double>(stats.axis_tests) : 0.0;
  state.counters["pairs_per_query"] = static_cast<double>(stats.piece_pairs_tested) / q;
  mix_counters(state, answers);
  state.SetLabel(std::string(s.a) + "/" + s.b + (s.touching ? " touching" : " generic") + " filtered-exact");
}

// The same scenarios decided by the surface method (forced on both bodies): the per-query
// cost behind the automatic choice (kernel/README.md). Answers must equal bm_relation's.
void bm_relation_surface(benchmark::State& state) {
  const Scenario& s = scenarios[state.range(0)];
  const Model& a = model(s.a);
  const Model& b = model(s.b);
  const auto& ps = poses(s);
  cstate::Relation_stats stats;
  std::vector<Relation> answers;
  std::size_t disagree = 0;
  for (const Pose& p : ps) {
    answers.push_back(cstate::relation(a.surface, b.surface, p));
    if (answers.back() != cstate::relation(a.body, b.body, p)) ++disagree;
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cstate::relation(a.surface, b.surface, ps[k], &stats));
    if (++k == ps.size()) k = 0;
  }
  state.counters["triangle_pairs_per_query"] = static_cast<double>(stats.triangle_pairs_tested) / static_cast<double>(stats.queries);
  state.counters["disagree"] = static_cast<double>(disagree);
  mix_counters(state, answers);
  state.SetLabel(std::string(s.a) + "/" + s.b + (s.touching ? " touching" : " generic") + " surface");
}

// Preparing the surface method's data (what its first query pays), against
// bm_body_construction (the convex pieces).
void bm_surface_preparation(benchmark::State& state) {
  static const char* names[] = {"box", "l_block", "slot", "plate_with_hole", "comb"};
  const char* name = names[state.range(0)];
  Polyhedron p = cstate::read_polyhedron(model_path(name));
  for (auto _ : state) benchmark::DoNotOptimize(cstate::internal::make_surface(p));
  state.SetLabel(name);
}

void bm_relation_double(benchmark::State& state) {
  const Scenario& s = scenarios[state.range(0)];
  const Model& a = model(s.a);
  const Model& b = model(s.b);
  const auto& ps = poses(s);
  std::vector<Relation> answers;
  std::size_t disagree = 0;
  for (const Pose& p : ps) {
    answers.push_back(cstate::internal::relation_double(a.body, b.body, p));
    if (answers.back() != cstate::relation(a.body, b.body, p)) ++disagree;
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cstate::internal::relation_double(a.body, b.body, ps[k]));
    if (++k == ps.size()) k = 0;
  }
  state.counters["wrong_frac"] = static_cast<double>(disagree) / static_cast<double>(ps.size());
  mix_counters(state, answers);
  state.SetLabel(std::string(s.a) + "/" + s.b + (s.touching ? " touching" : " generic") + " double");
}

void bm_body_construction(benchmark::State& state) {
  static const char* names[] = {"box", "l_block", "slot", "plate_with_hole", "comb"};
  const char* name = names[state.range(0)];
  Polyhedron p = cstate::read_polyhedron(model_path(name));
  std::size_t pieces = 0;
  for (auto _ : state) {
    Body b(p);
    pieces = b.piece_count();  // the decomposition runs here (Body is lazy)
    benchmark::DoNotOptimize(pieces);
  }
  state.counters["pieces"] = static_cast<double>(pieces);
  state.counters["faces"] = static_cast<double>(p.faces().size());
  state.SetLabel(name);
}

// Body construction alone (what inspection pays): the pieces are not computed.
void bm_body_lazy(benchmark::State& state) {
  Polyhedron p = cstate::read_polyhedron(model_path("comb"));
  for (auto _ : state) {
    Body b(p);
    benchmark::DoNotOptimize(b.pieces_ready());
  }
  state.SetLabel("comb, pieces not computed");
}

// Closed meshes that CGAL ships (Debian libcgal-demo, data.tar.gz extracted to a directory
// named by CSTATE_CGAL_MESHES, e.g. /tmp/cgaldata/data/meshes; skipped when unset): reading
// and validating the file, then the convex decomposition (first query), separately.
const char* cgal_meshes[] = {"pinion", "handle", "hand", "knot", "fandisk", "armadillo", "bunny00", "elephant"};

// Read and validate, then the first relation() queries of the mesh against itself (two
// bodies) at three exact poses: touching (A's lowest vertex in (z, x, y) onto B's highest:
// A ⊂ {z ≥ c}, B ⊂ {z ≤ c}, a common point), penetrating (B's vertex 0 onto A's vertex 0 after
// a quarter turn about z: the copies share a point and cross there, generically), separated
// (translated by 2 h + 1 along z). These meshes are non-convex and beyond the thresholds, so
// relation() uses the surface method (no convex decomposition); the first query pays its
// preparation. Answers as counters (0 separated, 1 touching, 2 penetrating).
void bm_cgal_mesh(benchmark::State& state) {
  const char* dir = std::getenv("CSTATE_CGAL_MESHES");
  const char* name = cgal_meshes[state.range(0)];
  if (!dir) {
    state.SkipWithError("CSTATE_CGAL_MESHES not set");
    for (auto _ : state) {
    }
    return;
  }
  const std::string path = std::string(dir) + "/" + name + ".off";
  double read_s = 0, first_s = 0, pen_s = 0, sep_s = 0;
  std::size_t faces = 0, concave = 0;
  int answers[3] = {0, 0, 0};
  auto lap = [](std::chrono::steady_clock::time_point& t) {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - t).count();
    t = now;
    return s;
  };
  for (auto _ : state) {
    auto t = std::chrono::steady_clock::now();
    Polyhedron p = cstate::read_polyhedron(path);
    read_s += lap(t);
    Body a(p), b(p);
    const auto& vs = p.vertices();
    auto key = [](const Vec3& x) { return std::array<Rational, 3>{x.z, x.x, x.y}; };
    Vec3 lo = vs[0].point, hi = vs[0].point;
    for (const auto& v : vs) {
      if (key(v.point) < key(lo)) lo = v.point;
      if (key(hi) < key(v.point)) hi = v.point;
    }
    try {
      answers[0] = static_cast<int>(cstate::relation(a, b, Pose::translation_by(hi - lo)));
      first_s += lap(t);
      const Quaternion quarter(1, 0, 0, 1);
      const Vec3 v0 = vs[0].point;
      answers[1] = static_cast<int>(cstate::relation(a, b, Pose(quarter, v0 - Pose(quarter, Vec3()).apply(v0))));
      pen_s += lap(t);
      answers[2] = static_cast<int>(cstate::relation(a, b, Pose::translation_by(Vec3(0, 0, 2 * (hi.z - lo.z) + 1))));
      sep_s += lap(t);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
    }
    faces = p.faces().size();
    concave = p.concave_edge_count();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["read_s"] = read_s / n;
  state.counters["first_query_s"] = first_s / n;
  state.counters["query_penetrating_s"] = pen_s / n;
  state.counters["query_separated_s"] = sep_s / n;
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["concave_edges"] = static_cast<double>(concave);
  state.counters["answer_touching"] = answers[0];
  state.counters["answer_penetrating"] = answers[1];
  state.counters["answer_separated"] = answers[2];
  state.SetLabel(name);
}

void bm_nef_oracle(benchmark::State& state) {
  const Model& a = model("cube");
  const Model& b = model("box");
  cstate::Nef_body nb(b.poly);
  const auto& ps = poses(Scenario{"cube", "box", true});
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cstate::nef_relation(a.poly, nb, ps[k]));
    if (++k == ps.size()) k = 0;
  }
  state.SetLabel("cube/box touching nef_relation");
}

}  // namespace

BENCHMARK(bm_relation)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_relation_double)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_relation_surface)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_surface_preparation)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_body_construction)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_body_lazy)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_nef_oracle)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_cgal_mesh)->DenseRange(0, 7)->Iterations(1)->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
