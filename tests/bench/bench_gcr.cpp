// Google Benchmark of GCR growth (graph/gcr.hpp): time per node for 1-, 2- and 3-PC seeds,
// split into hypothesis pruning, motion search (relax, certification included) and identity
// checks (connect, certified), from Graph_stats.
//  * bm_gcr_1pc: cube.off flat on table.off (f-f seed), the whole GCR graph;
//  * bm_gcr_2pc: cube.off against the floor and one wall of corner.off (2 f-f), the seed and
//    the states it discovers, expanded up to a budget of 40 states;
//  * bm_gcr_3pc: cube.off in the corner of corner.off (3 f-f), the seed's expansion.
// Counters: ms_per_node (total CPU per state of the graph), nodes, hypotheses,
// motion_searches (and their answers: found, proved_infeasible, not_found), joins (identity
// checks tried), certifications, and the shares of pruning, motion search, joining and
// (inside the last two) certification.
//
// Run: build/tests/bench/cstate_bench_gcr --benchmark_min_time=1
#include "cstate/graph/gcr.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

using namespace cstate;

Contact_body model(const char* name) {
  return Contact_body(read_polyhedron(std::string(CSTATE_SOURCE_DIR) + "/datasets/models/" + name + ".off"));
}

void run(benchmark::State& state, const char* b_name, const Pose& seed, std::size_t max_expanded) {
  const Contact_body A = model("cube"), B = model(b_name);
  Gcr_options opt;
  opt.max_expanded = max_expanded;
  Graph_stats total;
  std::size_t nodes = 0, runs = 0;
  for (auto _ : state) {
    Gcr_graph g;
    grow_gcr(A, B, seed, g, opt);
    nodes += boost::num_vertices(g.g);
    ++runs;
    total.seconds += g.stats.seconds;
    total.seconds_pruning += g.stats.seconds_pruning;
    total.seconds_motion += g.stats.seconds_motion;
    total.seconds_joining += g.stats.seconds_joining;
    total.seconds_certifying += g.stats.seconds_certifying;
    total.certifications += g.stats.certifications;
    total.hypotheses += g.stats.hypotheses;
    total.motion_searches += g.stats.motion_searches;
    total.found += g.stats.found;
    total.proved_infeasible += g.stats.proved_infeasible;
    total.not_found += g.stats.not_found;
    total.joins_tried += g.stats.joins_tried;
  }
  state.counters["nodes"] = static_cast<double>(nodes) / static_cast<double>(runs);
  state.counters["ms_per_node"] = 1000.0 * total.seconds / static_cast<double>(nodes);
  state.counters["hypotheses"] = static_cast<double>(total.hypotheses) / static_cast<double>(runs);
  state.counters["motion_searches"] = static_cast<double>(total.motion_searches) / static_cast<double>(runs);
  state.counters["share_pruning"] = total.seconds_pruning / total.seconds;
  state.counters["share_motion"] = total.seconds_motion / total.seconds;
  state.counters["share_joining"] = total.seconds_joining / total.seconds;
  // Of motion search and joining, the time inside certify().
  state.counters["share_certify"] = total.seconds_certifying / total.seconds;
  state.counters["certifications"] = static_cast<double>(total.certifications) / static_cast<double>(runs);
  // The motion searches by answer, and the identity checks (connect between same-CF poses).
  state.counters["found"] = static_cast<double>(total.found) / static_cast<double>(runs);
  state.counters["proved_infeasible"] = static_cast<double>(total.proved_infeasible) / static_cast<double>(runs);
  state.counters["not_found"] = static_cast<double>(total.not_found) / static_cast<double>(runs);
  state.counters["joins"] = static_cast<double>(total.joins_tried) / static_cast<double>(runs);
}

void bm_gcr_1pc(benchmark::State& s) { run(s, "table", Pose(), 1000000); }
// The cube at y ∈ [1/2, 3/2] touches corner.off's floor z = 0 and wall x = 0 only.
void bm_gcr_2pc(benchmark::State& s) { run(s, "corner", Pose(Quaternion(), Vec3(0, Rational(1, 2), 0)), 40); }
void bm_gcr_3pc(benchmark::State& s) { run(s, "corner", Pose(), 1); }

BENCHMARK(bm_gcr_1pc)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(bm_gcr_2pc)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(bm_gcr_3pc)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
