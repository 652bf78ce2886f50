// Stress suite over the degenerate scenes (datasets/degenerate/manifest.json, written by
// datasets/tools/make_degenerate.py; datasets/README.md, "Degenerate scenes"). Every scene is
// a pair of small exact models, an exact pose of A and the answer derived by hand in the
// generator (its "why"). For every scene, one test per stage (parameterized by the scene's
// name, so ctest lists stress/Detect.AsTheManifestSays/<scene>, ...):
//
//  * Detect — `detect` gives the manifest's status and CF (near misses are separated or
//    penetrating, never touching); the CF text parses back to the same CF; and under random
//    rational rigid motions of the whole scene (B's points moved by g, A's pose g ∘ pose; and
//    A's own points moved by h as well, pose g ∘ pose ∘ h⁻¹) the answer is the same. The
//    moved models are built from the same OFF face lists with moved points, so element ids
//    are unchanged (ids depend on input order only, kernel/README.md); the test checks that
//    every element lands where the motion puts it.
//  * Relax (contact scenes) — every LCN CF of the scene's CF (`lcn_cfs`, and free space) is a
//    target; at most kTargets of them, evenly spaced in canonical order, go to `relax` with a
//    small budget. Each answer is found / proved_infeasible / not_found and never throws;
//    every found path starts at the pose, ends at `reached` with the target CF, and
//    re-certifies (`certify`). Under a random rigid motion g: `lcn_cfs` of the moved models is
//    the same list, the same targets give the same status, and each found path is the
//    original one moved by g (`moved(path, g)`), exactly.
//  * Gcr (every contact scene: the 3-PC slot's 5830 LCN hypotheses and the 4-PC peg's 104,974
//    included, since line states are pruned by intervals: 0.8 s and 4.4 s) — `grow_gcr`
//    with max_depth 1, max_states 40, max_motion_searches 40: every state's pose has its CF,
//    every edge's path re-certifies and runs from its source's pose to its target's; under a
//    random rigid motion the graph is the same graph moved by g: states (CF, pose moved by g,
//    DOF, depth, joins), edges (paths moved by g) and rejected hypotheses (same reasons).
//  * NonContact (separated and penetrating scenes): relax and grow_gcr refuse them with
//    Input_error (their documented precondition).
//
// Agreement under rigid motions is exact, budgeted searches included: relax proposes only
// covariant motions (relax.cpp, "frame covariance"), so found, not_found and the paths
// themselves are the same in every frame. (Until 2026-12-16 found against not_found could
// differ on the 12-gon scenes; stress_bugs below.)
// An exception other than Input_error anywhere fails the test with the scene's name.
//
// Measured (Release, one core of this shared machine, 2026-12-16): the executable alone
// 23 s (45 s before the relaxation's covariant proposals and caches); `ctest -R
// "stress|degenerate"` (124 tests, one process each, with the generator's determinism
// check, 1 s) about 40 s.
#include "../contact/constraint_scenes.hpp"
#include "cstate/contact/certify.hpp"
#include "cstate/contact/detect.hpp"
#include "cstate/contact/io/json.hpp"
#include "cstate/contact/neighbours.hpp"
#include "cstate/contact/path.hpp"
#include "cstate/contact/relax.hpp"
#include "cstate/contact/validity.hpp"
#include "cstate/graph/gcr.hpp"
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/number.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <string>

namespace cstate::test {
namespace {

namespace fs = std::filesystem;

const fs::path degenerate_dir = fs::path(CSTATE_SOURCE_DIR) / "datasets" / "degenerate";

constexpr std::size_t kTargets = 12;  // relax targets per scene (and per moved scene)

const nlohmann::json& manifest() {
  static const nlohmann::json j = [] {
    std::ifstream in(degenerate_dir / "manifest.json");
    if (!in) throw std::runtime_error("cannot open datasets/degenerate/manifest.json");
    return nlohmann::json::parse(in);
  }();
  return j;
}

const nlohmann::json& scene(const std::string& name) {
  for (const auto& s : manifest().at("scenes"))
    if (s.at("name") == name) return s;
  throw std::runtime_error("no scene " + name);
}

std::vector<std::string> scene_names(bool contact_only) {
  std::vector<std::string> out;
  for (const auto& s : manifest().at("scenes"))
    if (!contact_only || s.at("status") == "contact") out.push_back(s.at("name"));
  return out;
}

// The generated OFF files: plain "OFF", '#' comments, "nv nf 0", one vertex or face a line.
// Read here into points and face lists so the same faces can be given moved points.
Mesh read_mesh(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file.string());
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (auto h = line.find('#'); h != std::string::npos) line.erase(h);
    if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
  }
  std::size_t k = 0;
  if (lines.at(k++) != "OFF") throw std::runtime_error(file.string() + ": expected OFF");
  std::istringstream counts(lines.at(k++));
  std::size_t nv = 0, nf = 0;
  counts >> nv >> nf;
  Mesh m;
  for (std::size_t i = 0; i < nv; ++i) {
    std::istringstream s(lines.at(k++));
    std::string x, y, z;
    s >> x >> y >> z;
    m.points.emplace_back(parse_rational(x), parse_rational(y), parse_rational(z));
  }
  for (std::size_t i = 0; i < nf; ++i) {
    std::istringstream s(lines.at(k++));
    int n = 0;
    s >> n;
    std::vector<int> f(static_cast<std::size_t>(n));
    for (auto& v : f) s >> v;
    m.faces.push_back(f);
  }
  return m;
}

struct Model {
  Mesh mesh;
  Polyhedron poly;
  Contact_body body;
  explicit Model(const std::string& file)
      : mesh(read_mesh(degenerate_dir / file)), poly(read_polyhedron((degenerate_dir / file).string())), body(poly) {}
};

const Model& model(const std::string& file) {
  static std::map<std::string, std::unique_ptr<Model>> models;
  auto& m = models[file];
  if (!m) m = std::make_unique<Model>(file);
  return *m;
}

// A model moved by g: the same faces, every point g(x); its elements keep their ids.
struct Moved {
  Polyhedron poly;
  Contact_body body;
  Moved(const Model& m, const Pose& g, const std::string& name) : poly(make(ct::moved(m.mesh, g), name)), body(poly) {}
};

void expect_same_elements(const Polyhedron& p, const Polyhedron& q, const Pose& g) {
  ASSERT_EQ(p.vertices().size(), q.vertices().size());
  ASSERT_EQ(p.edges().size(), q.edges().size());
  ASSERT_EQ(p.faces().size(), q.faces().size());
  for (std::size_t i = 0; i < p.vertices().size(); ++i) EXPECT_EQ(g.apply(p.vertices()[i].point), q.vertices()[i].point);
  for (std::size_t i = 0; i < p.edges().size(); ++i) {
    EXPECT_EQ(p.edges()[i].vertices, q.edges()[i].vertices);
    EXPECT_EQ(p.edges()[i].convex, q.edges()[i].convex);
  }
  for (std::size_t i = 0; i < p.faces().size(); ++i)
    EXPECT_TRUE(parallel(g.apply_to_vector(p.faces()[i].normal), q.faces()[i].normal) &&
                sgn(dot(g.apply_to_vector(p.faces()[i].normal), q.faces()[i].normal)) > 0)
        << "face " << i;
}

std::uint32_t seed_of(const std::string& name) {  // FNV-1a: the same on every platform
  std::uint32_t h = 2166136261u;
  for (unsigned char c : name) h = (h ^ c) * 16777619u;
  return h;
}

Relax_options small_budget() {
  Relax_options o;
  o.max_shortenings = 8;
  o.reconfiguration_targets = 4;
  o.max_candidates = 8;
  return o;
}

std::string cf_text(const Contact_formation& cf) { return cf.empty() ? "none" : to_string(cf); }

// Runs f; any exception but Input_error fails with the scene name (Input_error too, unless
// the caller expects it and catches it inside f).
template <class F>
void guarded(const std::string& what, F&& f) {
  try {
    f();
  } catch (const Input_error& e) {
    ADD_FAILURE() << what << ": Input_error: " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": exception: " << e.what();
  }
}

class Scenes : public ::testing::TestWithParam<std::string> {
 protected:
  const nlohmann::json& s = scene(GetParam());
  const Model& A = model(s.at("a"));
  const Model& B = model(s.at("b"));
  const Pose pose = parse_pose(s.at("pose").get<std::string>());
  std::mt19937 rng{seed_of(GetParam())};
};

class Detect : public Scenes {};
class Relax : public Scenes {};
class Gcr : public Scenes {};
class NonContact : public Scenes {};

TEST(stress, ManifestCoversTheDegenerateCases) {
  const auto& m = manifest();
  EXPECT_EQ(m.at("format"), "cstate-degenerate/1");
  std::map<std::string, int> by_category, by_status;
  std::set<std::string> names, files;
  for (const auto& s : m.at("scenes")) {
    EXPECT_TRUE(names.insert(s.at("name").get<std::string>()).second) << s.at("name");
    ++by_category[s.at("category")];
    ++by_status[s.at("status")];
    files.insert(s.at("a"));
    files.insert(s.at("b"));
    EXPECT_FALSE(s.at("why").get<std::string>().empty());
  }
  for (const char* c : {"coincident", "coplanar", "symmetric", "tight", "near_miss", "decimal"})
    EXPECT_GE(by_category[c], 3) << c;
  EXPECT_GE(by_status["separated"], 5);
  EXPECT_GE(by_status["penetrating"], 2);
  EXPECT_GE(by_status["contact"], 15);
  EXPECT_GE(names.size(), 20u);
  EXPECT_LE(names.size(), 40u);
  for (const auto& [name, md] : m.at("models").items()) {
    const std::string file = md.at("file");
    EXPECT_TRUE(files.count(file)) << file << " is in no scene";
    const Polyhedron& p = model(file).poly;
    EXPECT_EQ(p.faces().size(), md.at("faces").get<std::size_t>()) << name;
    EXPECT_LE(p.faces().size(), 20u) << name;
    EXPECT_EQ(p.vertices().size(), md.at("vertices").get<std::size_t>()) << name;
    EXPECT_EQ(p.edges().size(), md.at("edges").get<std::size_t>()) << name;
    EXPECT_EQ(p.is_convex(), md.at("convex").get<bool>()) << name;
    // The mesh read here gives the same polyhedron as the reader.
    expect_same_elements(p, make(model(file).mesh, name), Pose());
  }
  for (const auto& entry : fs::directory_iterator(degenerate_dir)) {
    if (entry.path().extension() == ".off") {
      EXPECT_TRUE(files.count(entry.path().filename().string())) << entry.path();
    }
  }
  // The near misses at 10^-k, k = 3, 6, 9, 12, 20, are in the poses as exact decimals.
  std::string poses;
  for (const auto& s : m.at("scenes")) poses += s.at("pose").get<std::string>() + " ";
  for (const char* d : {"1.001", "1.000001", "1.000000001", "1.000000000001", "2.00000000000000000001"})
    EXPECT_NE(poses.find(d), std::string::npos) << d;
}

TEST_P(Detect, AsTheManifestSays) {
  guarded(GetParam(), [&] {
    const Detect_result r = detect(A.body, B.body, pose);
    ASSERT_EQ(to_string(r.status), s.at("status").get<std::string>()) << s.at("why");
    EXPECT_EQ(cf_text(r.cf), s.at("cf").get<std::string>()) << s.at("why");
    EXPECT_EQ(r.cf.size(), s.at("pcs").get<std::size_t>());
    if (r.status == Detect_status::contact) {
      EXPECT_EQ(parse_contact_formation(s.at("cf").get<std::string>(), &A.poly, &B.poly), r.cf);
      EXPECT_TRUE(satisfies(A.body, B.body, r.cf, pose));
    }
  });
}

TEST_P(Detect, TheSameUnderRandomRigidMotions) {
  guarded(GetParam(), [&] {
    const Detect_result r = detect(A.body, B.body, pose);
    for (int trial = 0; trial < 4; ++trial) {
      const Pose g = ct::random_motion(rng), h = ct::random_motion(rng);
      SCOPED_TRACE("g = " + to_string(g) + ", h = " + to_string(h));
      const Moved Bg(B, g, "B moved"), Ah(A, h, "A moved");
      expect_same_elements(B.poly, Bg.poly, g);
      expect_same_elements(A.poly, Ah.poly, h);
      const Detect_result rg = detect(A.body, Bg.body, g.compose(pose));
      EXPECT_EQ(rg.status, r.status) << to_string(rg.status);
      EXPECT_EQ(rg.cf, r.cf) << cf_text(rg.cf);
      const Detect_result rgh = detect(Ah.body, Bg.body, g.compose(pose).compose(h.inverse()));
      EXPECT_EQ(rgh.status, r.status) << to_string(rgh.status);
      EXPECT_EQ(rgh.cf, r.cf) << cf_text(rgh.cf);
    }
  });
}

// At most n of the list, evenly spaced (always the first and the last).
std::vector<Contact_formation> spread(const std::vector<Contact_formation>& all, std::size_t n) {
  if (all.size() <= n) return all;
  std::vector<Contact_formation> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(all[i * (all.size() - 1) / (n - 1)]);
  return out;
}

void expect_certified_relaxation(const Contact_body& a, const Contact_body& b, const Pose& from,
                                 const Contact_formation& target, const Relax_result& r) {
  EXPECT_EQ(r.path.start, from);
  const auto poses = segment_start_poses(r.path);
  ASSERT_FALSE(poses.empty());
  EXPECT_EQ(poses.back(), r.reached);
  EXPECT_EQ(r.reached_cf, target);
  EXPECT_EQ(detect(a, b, r.reached).cf, target);
  const Certify_result c = certify(a, b, r.path);
  EXPECT_TRUE(c.certified) << (c.violation ? c.violation->message : std::string());
}

TEST_P(Relax, EveryAnswerCertifiesAndAgreesUnderARigidMotion) {
  const Contact_formation cf = parse_contact_formation(s.at("cf").get<std::string>(), &A.poly, &B.poly);
  std::vector<Contact_formation> all;
  guarded(GetParam() + ": lcn_cfs", [&] { all = lcn_cfs(A.poly, B.poly, cf); });
  all.push_back(Contact_formation());
  const auto targets = spread(all, kTargets);
  std::vector<Relax_result> answers;
  std::map<std::string, int> count;
  for (const auto& target : targets) {
    SCOPED_TRACE(GetParam() + " -> " + cf_text(target));
    Relax_result r;
    guarded(GetParam() + " relax to " + cf_text(target), [&] { r = relax(A.body, B.body, pose, target, small_budget()); });
    ++count[to_string(r.status)];
    if (r.status == Relax_status::found) expect_certified_relaxation(A.body, B.body, pose, target, r);
    else EXPECT_FALSE(r.reason.empty());
    answers.push_back(std::move(r));
  }
  RecordProperty("targets", std::to_string(targets.size()) + " of " + std::to_string(all.size()));
  RecordProperty("found", count["found"]);
  RecordProperty("proved_infeasible", count["proved_infeasible"]);
  RecordProperty("not_found", count["not_found"]);
  if (cf.size() == 1) {
    EXPECT_EQ(answers.back().status, Relax_status::found) << "one PC: lifting off is always possible";
  }

  const Pose g = ct::random_motion(rng);
  SCOPED_TRACE("g = " + to_string(g));
  const Moved Bg(B, g, "B moved");
  const Pose pg = g.compose(pose);
  std::vector<Contact_formation> all_g;
  guarded(GetParam() + ": lcn_cfs moved", [&] { all_g = lcn_cfs(A.poly, Bg.poly, cf); });
  all_g.push_back(Contact_formation());
  EXPECT_EQ(all_g, all) << "the LCN CFs depend on the topology and convexity only";
  for (std::size_t i = 0; i < targets.size(); ++i) {
    SCOPED_TRACE(GetParam() + " -> " + cf_text(targets[i]) + " (moved scene)");
    Relax_result r;
    guarded(GetParam() + " relax moved", [&] { r = relax(A.body, Bg.body, pg, targets[i], small_budget()); });
    // The search is covariant (relax.cpp, "frame covariance"): the same answer, and a found
    // path is the original one moved by g, exactly.
    EXPECT_EQ(std::string(to_string(r.status)), std::string(to_string(answers[i].status)))
        << "moved: " << r.reason << " / original: " << answers[i].reason;
    if (r.status == Relax_status::found) expect_certified_relaxation(A.body, Bg.body, pg, targets[i], r);
    if (answers[i].status == Relax_status::found && r.status == Relax_status::found) {
      EXPECT_EQ(to_json(r.path).dump(), to_json(moved(answers[i].path, g)).dump()) << "the path is not the original moved by g";
    }
  }
}

void expect_certified_graph(const Contact_body& a, const Contact_body& b, const Gcr_graph& graph) {
  const auto& g = graph.g;
  for (auto v : boost::make_iterator_range(boost::vertices(g)))
    EXPECT_EQ(detect(a, b, g[v].pose).cf, g[v].cf) << "state " << v << " " << cf_text(g[v].cf);
  for (auto e : boost::make_iterator_range(boost::edges(g))) {
    const auto u = boost::source(e, g), v = boost::target(e, g);
    SCOPED_TRACE("edge " + std::to_string(u) + " -> " + std::to_string(v) + ": " + cf_text(g[u].cf) + " -> " +
                 cf_text(g[v].cf));
    const Contact_path& p = g[e].path;
    EXPECT_EQ(p.start, g[u].pose);
    EXPECT_EQ(segment_start_poses(p).back(), g[v].pose);
    EXPECT_EQ(p.start_cf, g[u].cf);
    ASSERT_FALSE(p.segments.empty());
    EXPECT_EQ(p.segments.back().final_cf(), g[v].cf);
    const Certify_result c = certify(a, b, p);
    EXPECT_TRUE(c.certified) << (c.violation ? c.violation->message : std::string());
  }
}

Gcr_options tiny_growth() {
  Gcr_options o;
  o.max_depth = 1;
  o.max_states = 40;
  o.max_motion_searches = 40;
  o.relax = small_budget();
  return o;
}

// The growth hypothesizes every LCN CF of the seed and prunes each with exact tests (LPs for
// CFs with DOF > 0): scenes with more than this many are left to the Relax test. The 3-PC
// slot has 5830, the 4-PC peg 104,974 (box_fills_slot took 182 s with max_states 40 before
// the interval filter of line states; now 0.8 s), so every scene runs.
constexpr std::size_t kMaxGrowthHypotheses = 200000;

TEST_P(Gcr, EveryEdgeCertifiesAndTheGraphIsCovariantUnderARigidMotion) {
  const Contact_formation cf = parse_contact_formation(s.at("cf").get<std::string>(), &A.poly, &B.poly);
  const std::size_t hypotheses = lcn_cfs(A.poly, B.poly, cf).size() + 1;
  if (hypotheses > kMaxGrowthHypotheses) GTEST_SKIP() << hypotheses << " LCN hypotheses: beyond the suite's time budget";
  Gcr_graph graph;
  guarded(GetParam() + ": grow_gcr", [&] { grow_gcr(A.body, B.body, pose, graph, tiny_growth()); });
  ASSERT_GE(boost::num_vertices(graph.g), 1u);
  EXPECT_EQ(graph.g[0].cf, cf);
  EXPECT_LE(boost::num_vertices(graph.g), 40u);
  expect_certified_graph(A.body, B.body, graph);
  RecordProperty("states", static_cast<int>(boost::num_vertices(graph.g)));
  RecordProperty("edges", static_cast<int>(boost::num_edges(graph.g)));

  const Pose g = ct::random_motion(rng);
  SCOPED_TRACE("g = " + to_string(g));
  const Moved Bg(B, g, "B moved");
  Gcr_graph moved_graph;
  guarded(GetParam() + ": grow_gcr moved", [&] { grow_gcr(A.body, Bg.body, g.compose(pose), moved_graph, tiny_growth()); });
  expect_certified_graph(A.body, Bg.body, moved_graph);
  // Growth is covariant (relax.cpp, "frame covariance"; the filters are exact): the moved
  // scene's graph is this graph moved by g, state by state and edge by edge, exactly.
  ASSERT_EQ(boost::num_vertices(moved_graph.g), boost::num_vertices(graph.g));
  for (std::size_t v = 0; v < boost::num_vertices(graph.g); ++v) {
    const Contact_state &x = graph.g[v], &y = moved_graph.g[v];
    EXPECT_EQ(y.cf, x.cf) << "state " << v;
    EXPECT_EQ(y.pose, g.compose(x.pose)) << "state " << v;
    EXPECT_EQ(y.dof, x.dof) << "state " << v;
    EXPECT_EQ(y.depth, x.depth) << "state " << v;
    EXPECT_EQ(y.expanded, x.expanded) << "state " << v;
    EXPECT_EQ(y.not_joined, x.not_joined) << "state " << v;
    EXPECT_EQ(y.distinct, x.distinct) << "state " << v;
  }
  ASSERT_EQ(boost::num_edges(moved_graph.g), boost::num_edges(graph.g));
  auto e1 = boost::edges(moved_graph.g).first;
  for (auto [e, end] = boost::edges(graph.g); e != end; ++e, ++e1) {
    EXPECT_EQ(boost::source(*e1, moved_graph.g), boost::source(*e, graph.g));
    EXPECT_EQ(boost::target(*e1, moved_graph.g), boost::target(*e, graph.g));
    EXPECT_EQ(to_json(moved_graph.g[*e1].path).dump(), to_json(moved(graph.g[*e].path, g)).dump());
  }
  ASSERT_EQ(moved_graph.rejected.size(), graph.rejected.size());
  for (std::size_t i = 0; i < graph.rejected.size(); ++i) {
    EXPECT_EQ(moved_graph.rejected[i].from, graph.rejected[i].from);
    EXPECT_EQ(moved_graph.rejected[i].cf, graph.rejected[i].cf);
    EXPECT_EQ(std::string(to_string(moved_graph.rejected[i].reason)), std::string(to_string(graph.rejected[i].reason)))
        << cf_text(graph.rejected[i].cf);
  }
}

// Found while building this suite: relax's answer was not invariant under a rigid motion of
// the whole scene. The 12-gon prism stacked exactly on its twin (gon12_on_twin, f-f(f0,f1),
// every corner of A on a corner of B), target f-v(f0,v14): B's top corner v14 inside A's
// open bottom face, which needs a slide first (reconfiguration) and then a tilt. In the file
// frame relax gave not_found; with the scene moved by g = (q=4,2,1,-2 t=17/3,11/2,-20) it
// gave found. The cause: relax's candidate rotation axes included the world's x, y, z axes.
// They are now made of the elements only (normals, edges, their cross products), and this
// case agrees. The search then still depended on the frame in smaller ways — the lengths of
// the primitive integer directions (how far σ = 1 turns), the Gauss–Jordan basis and point of
// the translation sets bounding its LP, quaternions' canonical signs — so found against
// not_found still differed on three Gcr hypotheses of the 12-gon scenes. Every proposal is
// now covariant, and the Relax and Gcr tests require exact agreement. The twelve corners of the 12-gon are not one case: its corners are rational
// points on a circle, not a regular polygon, so they are not exactly symmetric.
TEST(stress_bugs, RelaxAnswerIsTheSameUnderARigidMotion) {
  const Model& A = model("gon12.off");
  const Model& B = model("gon12.off");
  const Pose pose = parse_pose("q=1,0,0,0 t=0,0,2");
  const Pose g = parse_pose("q=4,2,1,-2 t=17/3,11/2,-20");
  const Contact_formation target = parse_contact_formation("f-v(f0,v14)", &A.poly, &B.poly);
  const Moved Bg(B, g, "B moved");
  const Relax_result r0 = relax(A.body, B.body, pose, target, small_budget());
  const Relax_result r1 = relax(A.body, Bg.body, g.compose(pose), target, small_budget());
  EXPECT_EQ(std::string(to_string(r0.status)), std::string(to_string(r1.status))) << r0.reason << " / " << r1.reason;
  // With relax's default budget too.
  const Relax_result d0 = relax(A.body, B.body, pose, target);
  const Relax_result d1 = relax(A.body, Bg.body, g.compose(pose), target);
  EXPECT_EQ(std::string(to_string(d0.status)), std::string(to_string(d1.status))) << d0.reason << " / " << d1.reason;
}

// Separated and penetrating scenes: relax and grow_gcr refuse them with Input_error (their
// documented precondition: A in contact at the pose).
TEST_P(NonContact, RelaxAndGrowthRefuseWithInputError) {
  try {
    relax(A.body, B.body, pose, Contact_formation(), small_budget());
    ADD_FAILURE() << "relax accepted a pose without contact";
  } catch (const Input_error&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << GetParam() << ": relax: " << e.what();
  }
  try {
    Gcr_graph graph;
    grow_gcr(A.body, B.body, pose, graph, tiny_growth());
    ADD_FAILURE() << "grow_gcr accepted a pose without contact";
  } catch (const Input_error&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << GetParam() << ": grow_gcr: " << e.what();
  }
}

std::vector<std::string> non_contact_names() {
  std::vector<std::string> out;
  for (const auto& s : manifest().at("scenes"))
    if (s.at("status") != "contact") out.push_back(s.at("name"));
  return out;
}

// gtest names allow letters, digits and '_' only ("near_vertex_vertex_1e-3" -> "..._1e_3").
std::string param_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(stress, Detect, ::testing::ValuesIn(scene_names(false)), param_name);
INSTANTIATE_TEST_SUITE_P(stress, Relax, ::testing::ValuesIn(scene_names(true)), param_name);
INSTANTIATE_TEST_SUITE_P(stress, Gcr, ::testing::ValuesIn(scene_names(true)), param_name);
INSTANTIATE_TEST_SUITE_P(stress, NonContact, ::testing::ValuesIn(non_contact_names()), param_name);

}  // namespace
}  // namespace cstate::test
