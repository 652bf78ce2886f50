// Google Benchmark of GCR growth (graph/gcr.hpp): time per node for 1-, 2- and 3-PC seeds,
// split into hypothesis pruning, motion search (relax, certification included) and identity
// checks (connect, certified), from Graph_stats.
//  * bm_gcr_1pc: cube.off flat on table.off (f-f seed), the whole GCR graph;
//  * bm_gcr_2pc: cube.off against the floor and one wall of corner.off (2 f-f), the seed and
//    the states it discovers, expanded up to a budget of 40 states;
//  * bm_gcr_3pc: cube.off in the corner of corner.off (3 f-f), the seed's expansion.
// Counters: ms_per_node (total CPU per state of the graph), nodes, certifications_per_node, hypotheses,
// motion_searches (and their answers: found, proved_infeasible, not_found), joins (identity
// checks tried), certifications, and the shares of pruning, motion search, joining and
// (inside the last two) certification.
//
// Run: build/tests/bench/cstate_bench_gcr --benchmark_min_time=1
#include "cstate/contact/certify.hpp"
#include "cstate/graph/gcr.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>
#include <vector>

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
    total += g.stats;
  }
  state.counters["nodes"] = static_cast<double>(nodes) / static_cast<double>(runs);
  state.counters["ms_per_node"] = 1000.0 * total.seconds / static_cast<double>(nodes);
  state.counters["hypotheses"] = static_cast<double>(total.hypotheses) / static_cast<double>(runs);
  state.counters["motion_searches"] = static_cast<double>(total.motion_searches) / static_cast<double>(runs);
  state.counters["pruned"] = static_cast<double>(total.pruned_convexity + total.pruned_isolated +
                                                 total.pruned_unreachable + total.pruned_orientation) /
                             static_cast<double>(runs);
  state.counters["pruned_by_height"] = static_cast<double>(total.pruned_by_height) / static_cast<double>(runs);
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
  // certify() calls per state: with us_per_segment of bm_certify_graph_segments, the part of
  // ms_per_node no search can remove (items 2 and 3 of issue 8 require each of them).
  state.counters["certifications_per_node"] = static_cast<double>(total.certifications) / static_cast<double>(nodes);
}

void bm_gcr_1pc(benchmark::State& s) { run(s, "table", Pose(), 1000000); }

// The certification workload of a growth on its own: every segment of every edge of the
// cube/table graph (transitions and the joins appended to them), each certified as a path of
// one segment from where it starts. Arg 0: all segments; 1: translations only; 2: rotations
// (the segment's axis nonzero) only; 3: the rotations that stay in one one-PC CF (the turns of
// the identity checks). Counters: segments, us_per_segment, exact_pair_tests
// and candidate_pairs per segment.
void bm_certify_graph_segments(benchmark::State& state) {
  const Contact_body A = model("cube"), B = model("table");
  Gcr_graph g;
  grow_gcr(A, B, Pose(), g, Gcr_options{});
  std::vector<Contact_path> one;
  for (auto e : boost::make_iterator_range(boost::edges(g.g))) {
    const Contact_path& p = g.g[e].path;
    const std::vector<Pose> starts = segment_start_poses(p);
    for (std::size_t k = 0; k < p.segments.size(); ++k) {
      const bool rotation = !p.segments[k].axis.is_zero();
      if ((state.range(0) == 1 && rotation) || (state.range(0) >= 2 && !rotation)) continue;
      const Contact_formation& cf = k == 0 ? p.start_cf : p.segments[k - 1].final_cf();
      // Arg 3: the turns within a one-PC CF (the identity checks' anchored turns).
      if (state.range(0) == 3 && (cf.size() != 1 || p.segments[k].cf != cf || p.segments[k].final_cf() != cf)) continue;
      one.push_back(Contact_path{starts[k], cf, {p.segments[k]}});
    }
  }
  Certify_stats st;
  st.time_phases = true;
  for (auto _ : state)
    for (const auto& p : one)
      if (!certify(A, B, p, &st).certified) throw std::logic_error("a segment of the graph does not certify");
  const double n = static_cast<double>(one.size()), runs = static_cast<double>(state.iterations());
  state.counters["segments"] = n;
  state.counters["us_per_segment"] = 1e6 * st.seconds / (n * runs);
  state.counters["exact_pair_tests"] = static_cast<double>(st.exact_pair_tests) / (n * runs);
  state.counters["candidate_pairs"] = static_cast<double>(st.candidate_pairs) / (n * runs);
  state.counters["polynomials"] = static_cast<double>(st.polynomials) / (n * runs);
  state.counters["with_roots"] = static_cast<double>(st.polynomials_with_roots) / (n * runs);
  state.counters["filtered_pair_tests"] = static_cast<double>(st.filtered_pair_tests) / (n * runs);
  // Per segment: the candidate pairs the filters decided at once and those that needed exact
  // polynomials (in contact or incident at an end or all along: a quantity exactly zero),
  // and the split of the time (Certify_stats::time_phases): set-up, the two kinds of pairs,
  // the cells (detect at each cell's sample, the instants).
  state.counters["pairs_by_filter"] = static_cast<double>(st.pairs_by_filter) / (n * runs);
  state.counters["pairs_exact"] = static_cast<double>(st.pairs_exact) / (n * runs);
  state.counters["us_setup"] = 1e6 * st.seconds_setup / (n * runs);
  state.counters["us_filter_pairs"] = 1e6 * st.seconds_filter_pairs / (n * runs);
  state.counters["us_exact_pairs"] = 1e6 * st.seconds_exact_pairs / (n * runs);
  state.counters["us_cells"] = 1e6 * st.seconds_cells / (n * runs);
}
// The cube at y ∈ [1/2, 3/2] touches corner.off's floor z = 0 and wall x = 0 only.
void bm_gcr_2pc(benchmark::State& s) { run(s, "corner", Pose(Quaternion(), Vec3(0, Rational(1, 2), 0)), 40); }
void bm_gcr_3pc(benchmark::State& s) { run(s, "corner", Pose(), 1); }

BENCHMARK(bm_gcr_1pc)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(bm_gcr_2pc)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(bm_gcr_3pc)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(bm_certify_graph_segments)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
