// Google Benchmark of exact CF-compliant sampling (contact/sampling.hpp) on the 12-face pair
// cube.off ([0,1]³) over box.off ([0,2]² × [0,1], the table; B's top is z = 1):
//  * bm_sample_cf/<type>: sample_cf of one 1-PC CF of that type (A's element 0 of the kind,
//    B's top face, or B's element 0 of the kind), 256 samples per call;
//  * bm_sample_cf_all: every 1-PC CF the pair admits (convexity_allows), in turn, 16
//    samples each per call;
//  * bm_sample_cf_near_ff: sample_cf_near from the cube flat on the top (f-f), 256 samples.
// Counters: samples_per_s (exact samples, each verified by detect(), per second of CPU),
// attempts_per_sample, max_bits (bit size of the largest sample pose).
//
// Run: build/tests/bench/cstate_bench_sampling --benchmark_min_time=0.5
#include "cstate/contact/neighbours.hpp"
#include "cstate/contact/sampling.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

namespace {

using namespace cstate;

const Contact_body& model(const char* name) {
  static std::map<std::string, std::unique_ptr<Contact_body>> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache
             .emplace(name, std::make_unique<Contact_body>(
                                read_polyhedron(std::string(CSTATE_SOURCE_DIR) + "/datasets/models/" + name + ".off")))
             .first;
  return *it->second;
}

int top_face(const Polyhedron& b) {
  for (std::size_t i = 0; i < b.faces().size(); ++i)
    if (b.faces()[i].normal == Vec3(0, 0, 1)) return static_cast<int>(i);
  return 0;
}

void report(benchmark::State& state, std::size_t samples, std::size_t attempts, std::size_t bits) {
  state.counters["samples_per_s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
  state.counters["attempts_per_sample"] =
      samples ? static_cast<double>(attempts) / static_cast<double>(samples) : 0.0;
  state.counters["max_bits"] = static_cast<double>(bits);
}

void bm_sample_cf(benchmark::State& state) {
  const Contact_body& a = model("cube");
  const Contact_body& b = model("box");
  const Pc_type type = all_pc_types[state.range(0)];
  Principal_contact pc{type, 0, b_kind(type) == Element_kind::face ? top_face(b.polyhedron()) : 0};
  const Contact_formation cf({pc});
  state.SetLabel(to_string(pc));
  Sample_options o;
  o.count = 256;
  o.max_attempts = 100000;
  std::size_t samples = 0, attempts = 0, bits = 0;
  for (auto _ : state) {
    const Sample_result r = sample_cf(a, b, cf, o);
    samples += r.samples.size();
    attempts += r.stats.attempts;
    for (const auto& p : r.samples) bits = std::max(bits, p.bit_size());
    ++o.seed;
    benchmark::DoNotOptimize(r.samples.data());
  }
  report(state, samples, attempts, bits);
}

void bm_sample_cf_all(benchmark::State& state) {
  const Contact_body& a = model("cube");
  const Contact_body& b = model("box");
  std::vector<Contact_formation> cfs;
  const Polyhedron& pa = a.polyhedron();
  const Polyhedron& pb = b.polyhedron();
  auto n = [](const Polyhedron& p, Element_kind k) {
    return static_cast<int>(k == Element_kind::vertex ? p.vertices().size()
                                                      : (k == Element_kind::edge ? p.edges().size() : p.faces().size()));
  };
  for (Pc_type t : all_pc_types)
    for (int i = 0; i < n(pa, a_kind(t)); ++i)
      for (int j = 0; j < n(pb, b_kind(t)); ++j)
        if (convexity_allows(pa, pb, {t, i, j})) cfs.push_back(Contact_formation({{t, i, j}}));
  state.SetLabel(std::to_string(cfs.size()) + " CFs");
  Sample_options o;
  o.count = 16;
  o.max_attempts = 10000;
  std::size_t samples = 0, attempts = 0, bits = 0, k = 0;
  for (auto _ : state) {
    const Sample_result r = sample_cf(a, b, cfs[k++ % cfs.size()], o);
    samples += r.samples.size();
    attempts += r.stats.attempts;
    for (const auto& p : r.samples) bits = std::max(bits, p.bit_size());
    ++o.seed;
  }
  report(state, samples, attempts, bits);
}

void bm_sample_cf_near_ff(benchmark::State& state) {
  const Contact_body& a = model("cube");
  const Contact_body& b = model("box");
  const Polyhedron& pa = a.polyhedron();
  int bottom = 0;
  for (std::size_t i = 0; i < pa.faces().size(); ++i)
    if (pa.faces()[i].normal == Vec3(0, 0, -1)) bottom = static_cast<int>(i);
  const Contact_formation cf({{Pc_type::f_f, bottom, top_face(b.polyhedron())}});
  // The cube flat on the top z = 1, over [1/2, 3/2]².
  const Pose from = Pose::translation_by(Vec3(Rational(1) / 2, Rational(1) / 2, 1));
  Sample_options o;
  o.count = 256;
  o.max_attempts = 100000;
  std::size_t samples = 0, attempts = 0, bits = 0;
  for (auto _ : state) {
    const Sample_result r = sample_cf_near(a, b, cf, from, o);
    samples += r.samples.size();
    attempts += r.stats.attempts;
    for (const auto& p : r.samples) bits = std::max(bits, p.bit_size());
    ++o.seed;
  }
  report(state, samples, attempts, bits);
}

}  // namespace

BENCHMARK(bm_sample_cf)->DenseRange(0, 9)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_sample_cf_all)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_sample_cf_near_ff)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
