// The command-line contract: --help everywhere, JSON keys, one-line errors on stderr with
// exit status 1 (bad input) or 2 (bad usage), nothing on stdout when failing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

struct Result {
  int status;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string models() { return std::string(CSTATE_SOURCE_DIR) + "/datasets/models/"; }

Result run(const std::string& args) {
  const std::string base = std::string(::testing::TempDir()) + "cli_" + std::to_string(::getpid());
  const std::string cmd = std::string(CSTATE_EXE) + " " + args + " >" + base + ".out 2>" + base + ".err";
  int raw = std::system(cmd.c_str());
  Result r{WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw), slurp(base + ".out"), slurp(base + ".err")};
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

void expect_one_line_error(const Result& r, int status, const std::string& needle) {
  EXPECT_EQ(r.status, status) << r.err;
  EXPECT_TRUE(r.out.empty()) << "stdout must stay empty on error: " << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line expected: " << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

}  // namespace

TEST(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"", "inspect ", "penetrates ", "detect ", "lcn ", "mcn ", "dof ", "certify ", "events ", "relax ",
                          "sample ", "connect ", "gcr ", "grow ", "merge ", "plan "}) {
    Result r = run(std::string(sub) + "--help");
    EXPECT_EQ(r.status, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
}

TEST(Cli, InspectJsonKeys) {
  // The L-block (datasets/README.md): 12 vertices, 18 edges, 8 faces, 1 concave edge.
  Result r = run("inspect " + models() + "l_block.off --json --pieces");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"], 12);
  EXPECT_EQ(j["edges"], 18);
  EXPECT_EQ(j["faces"], 8);
  EXPECT_EQ(j["convex_edges"], 17);
  EXPECT_EQ(j["concave_edges"], 1);
  EXPECT_GE(j["convex_pieces"].get<int>(), 2);  // non-convex: at least two pieces
  EXPECT_EQ(j["volume"], "3");
  // Without --pieces no convex decomposition is computed or reported.
  Result q = run("inspect " + models() + "l_block.off --json");
  ASSERT_EQ(q.status, 0) << q.err;
  EXPECT_FALSE(nlohmann::json::parse(q.out).contains("convex_pieces"));
}

TEST(Cli, InspectElementsListsIds) {
  Result r = run("inspect " + models() + "cube.off --json --elements");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["face_list"].size(), 6u);
  EXPECT_EQ(j["edge_list"][0]["id"], "e0");
  EXPECT_EQ(j["vertex_list"][0]["kind"], "convex");
}

TEST(Cli, PenetratesJson) {
  // The cube is [0,1]^3 (datasets/README.md). Against itself: identity penetrates; shifted by
  // exactly 1 along x the two cubes share the face x = 1: touching; by 1 + 1/10^9: separated.
  const std::string c = models() + "cube.off";
  auto rel = [&](const std::string& pose) {
    Result r = run("penetrates " + c + " " + c + " --pose \"" + pose + "\" --json");
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(r.out)["relation"].get<std::string>();
  };
  EXPECT_EQ(rel("q=1,0,0,0 t=0,0,0"), "penetrating");
  EXPECT_EQ(rel("q=1,0,0,0 t=1,0,0"), "touching");
  EXPECT_EQ(rel("q=1,0,0,0 t=1.000000001,0,0"), "separated");
  EXPECT_EQ(rel("q=1,0,0,0 t=0.999999999,0,0"), "penetrating");
}

TEST(Cli, ErrorsAreOneLineWithStatus) {
  const std::string c = models() + "cube.off";
  expect_one_line_error(run("inspect /nonexistent/model.off"), 1, "cannot open '/nonexistent/model.off'");
  expect_one_line_error(run("inspect " + std::string(CSTATE_SOURCE_DIR) + "/tests/kernel/malformed/open.off"), 1,
                        "the mesh is not closed");
  expect_one_line_error(run("penetrates " + c + " " + c + " --pose \"q=0,0,0,0 t=0,0,0\""), 1, "not a rotation");
  expect_one_line_error(run("penetrates " + c + " " + c + " --pose \"q=1,0,0 t=0,0,0\""), 1, "needs 4");
  expect_one_line_error(run("penetrates " + c + " " + c), 2, "--pose");
  expect_one_line_error(run("inspect"), 2, "MODEL");
  expect_one_line_error(run("frobnicate"), 2, "frobnicate");
  expect_one_line_error(run(""), 2, "subcommand");
}

TEST(Cli, DetectJson) {
  // box.off [0,2]x[0,2]x[0,1] at t = (1,0,1) fills the slot of slot.off exactly
  // (datasets/README.md): three f-f contacts (walls x = 1, x = 3, floor z = 1), and the box
  // can only slide along the slot (y): DOF 1.
  const std::string m = models();
  Result r = run("detect " + m + "box.off " + m + "slot.off --pose \"q=1,0,0,0 t=1,0,1\" --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "contact");
  EXPECT_EQ(j["cf"].size(), 3u);
  for (const auto& pc : j["cf"]) {
    EXPECT_EQ(pc["type"], "f-f");
    ASSERT_TRUE(pc.contains("plane"));  // B's face plane: x = 1, x = 3 or z = 1
    EXPECT_EQ(pc["plane"]["normal"].size(), 3u);
  }
  EXPECT_EQ(j["dof"], 1);
  // The text form printed without --json is accepted back by --cf.
  Result t = run("detect " + m + "box.off " + m + "slot.off --pose \"q=1,0,0,0 t=1,0,1\"");
  ASSERT_EQ(t.status, 0);
  std::string text = t.out.substr(0, t.out.size() - 1);
  EXPECT_EQ(text, j["text"]);
  Result d = run("dof " + m + "box.off " + m + "slot.off --pose \"q=1,0,0,0 t=1,0,1\" --cf \"" + text + "\" --json");
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(nlohmann::json::parse(d.out)["dof"], 1);
  // Lifted by 1/10^9 and pushed 1/10^9 down: separated, penetrating.
  Result s = run("detect " + m + "cube.off " + m + "box.off --pose \"q=1,0,0,0 t=0,0,1.000000001\" --json");
  EXPECT_EQ(nlohmann::json::parse(s.out)["status"], "separated");
  Result p = run("detect " + m + "cube.off " + m + "box.off --pose \"q=1,0,0,0 t=0,0,0.999999999\" --json");
  EXPECT_EQ(nlohmann::json::parse(p.out)["status"], "penetrating");
  EXPECT_FALSE(nlohmann::json::parse(p.out).contains("cf"));
}

TEST(Cli, LcnJson) {
  // The cube on the box top by its bottom face: the LCN CFs of one f-f are its 16 LCN PCs
  // (4 e-f, 4 v-f with the bottom's edges/vertices; 4 f-e, 4 f-v with the top's — the box
  // top and the cube bottom each have 4 edges and 4 vertices), each alone.
  const std::string m = models();
  Result d = run("detect " + m + "cube.off " + m + "box.off --pose \"q=1,0,0,0 t=0,0,1\"");
  ASSERT_EQ(d.status, 0) << d.err;
  const std::string cf = d.out.substr(0, d.out.size() - 1);
  Result r = run("lcn " + m + "cube.off " + m + "box.off --cf \"" + cf + "\" --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["lcn"].size(), 16u);
  EXPECT_EQ(j["count"], 16);
  for (const auto& c : j["lcn"]) {
    EXPECT_EQ(c["cf"].size(), 1u);
    EXPECT_FALSE(c["text"].get<std::string>().empty());
  }
}

TEST(Cli, ContactErrors) {
  const std::string m = models(), c = m + "cube.off", b = m + "box.off";
  expect_one_line_error(run("lcn " + c + " " + b + " --cf \"v-f(v3)\""), 1, "is not a principal contact");
  expect_one_line_error(run("lcn " + c + " " + b + " --cf \"e-f(e99,f1)\""), 1, "has no element e99 (it has 12 edges)");
  expect_one_line_error(run("lcn " + c + " " + b + " --cf none"), 1, "has no LCN CFs");
  expect_one_line_error(run("dof " + c + " " + b + " --cf \"f-f(f0,f1)\" --pose \"q=1,0,0,0 t=0,0,0.5\""), 1,
                        "A penetrates B (their interiors intersect)");
  expect_one_line_error(run("dof " + c + " " + b + " --cf \"f-f(f0,f1)\" --pose \"q=1,0,0,0 t=0,0,7\""), 1,
                        "A and B are separated");
  expect_one_line_error(run("detect " + c + " " + b + " --pose \"q=1,0,0,0 t=0,0,x\""), 1, "'x' is not an exact number");
  expect_one_line_error(run("lcn " + c + " " + b), 2, "--cf");
  // A CF with a PC outside the vocabulary (an e-e-touch with the L-block's one concave edge,
  // contact/README.md) is refused with the rule it breaks.
  const std::string l = m + "l_block.off";
  Result in = run("inspect " + l + " --json --elements");
  ASSERT_EQ(in.status, 0);
  std::string concave;
  const auto elements = nlohmann::json::parse(in.out);
  for (const auto& e : elements["edge_list"])
    if (!e["convex"].get<bool>()) concave = e["id"].get<std::string>();
  ASSERT_FALSE(concave.empty());
  expect_one_line_error(run("lcn " + c + " " + l + " --cf \"e-e-touch(e0," + concave + ")\""), 1,
                        "e-e-touch(e0," + concave + ") cannot be a principal contact");
}

TEST(Cli, McnJson) {
  // Every MCN CF must have the given CF as an LCN CF: run lcn on each result and find it.
  const std::string m = models(), c = m + "cube.off", b = m + "box.off";
  Result r = run("mcn " + c + " " + b + " --cf \"e-f(e0,f1)\" --candidates f0:f1,e0:e8 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_GT(j["mcn"].size(), 0u);
  for (const auto& x : j["mcn"]) {
    Result l = run("lcn " + c + " " + b + " --cf \"" + x["text"].get<std::string>() + "\"");
    ASSERT_EQ(l.status, 0) << l.err;
    EXPECT_NE(("\n" + l.out).find("\ne-f(e0,f1)\n"), std::string::npos) << x["text"];
  }
  expect_one_line_error(run("mcn " + c + " " + b + " --cf none --candidates v0f1"), 1, "is not a pair A:B");
  expect_one_line_error(run("mcn " + c + " " + b + " --cf none --candidates " + std::string(300, 'v')), 1,
                        "is not a pair A:B");
  // From free space the MCN CFs are the single PCs of the candidates: f-f(f0,f1), v-f(v0,f1),
  // and e-e-cross and e-e-touch of the two convex edges e0, e8.
  Result n = run("mcn " + c + " " + b + " --cf none --candidates f0:f1,v0:f1,e0:e8");
  ASSERT_EQ(n.status, 0) << n.err;
  EXPECT_EQ(n.out, "f-f(f0,f1)\nv-f(v0,f1)\ne-e-cross(e0,e8)\ne-e-touch(e0,e8)\n");
  expect_one_line_error(run("mcn " + c + " " + b + " --cf none --candidates v0:f9"), 1, "has no element f9");
}

namespace {

// The unit cube flat on the top face z = 1 of box.off ([0,2]² × [0,1]) at t = (1/2, 1/2, 1):
// f-f(f4, f5) (cube.off's f4 is its face z = 0, box.off's f5 its face z = 1).
const char* kFlat = "q=1,0,0,0 t=1/2,1/2,1";

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = std::string(::testing::TempDir()) + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(Cli, RelaxThenCertifyAndEvents) {
  const std::string m = models();
  // Tilting about the cube's bottom edge e9 (x = 1 in the cube's frame): e-f(e9, f5).
  Result r = run("relax " + m + "cube.off " + m + "box.off --pose \"" + kFlat + "\" --to \"e-f(e9,f5)\" --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["result"], "found");
  EXPECT_EQ(j["path"]["format"], "cstate-path/1");
  EXPECT_EQ(j["reached"]["cf"][0]["type"], "e-f");
  for (const char* key : {"lps", "candidates", "certifications", "certify"}) EXPECT_TRUE(j["stats"].contains(key)) << key;
  // The relax answer holds a path under "path": certify accepts it as it is.
  const std::string answer = write_temp("relax_answer.json", r.out);
  Result c = run("certify " + m + "cube.off " + m + "box.off " + answer + " --json");
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(nlohmann::json::parse(c.out)["certified"], true);
  // Events: f-f at the start, then e-f on the open segment and at its end.
  Result e = run("events " + m + "cube.off " + m + "box.off " + answer + " --json");
  ASSERT_EQ(e.status, 0) << e.err;
  const auto ev = nlohmann::json::parse(e.out)["events"];
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0]["text"], "f-f(f4,f5)");
  EXPECT_EQ(ev[1]["text"], "e-f(e9,f5)");
  // The same path pushed past a quarter turn (tan(θ/2) = σ|a| ≥ 1 needs a longer segment)
  // rotates the cube into the box: exit 4, and the JSON says where.
  auto bad = j["path"];
  bad["segments"][0]["end"] = "100";
  const std::string badfile = write_temp("bad_path.json", bad.dump());
  Result v = run("certify " + m + "cube.off " + m + "box.off " + badfile + " --json");
  ASSERT_EQ(v.status, 4) << v.err;
  const auto vj = nlohmann::json::parse(v.out);
  EXPECT_EQ(vj["certified"], false);
  for (const char* key : {"segment", "kind", "sigma", "claimed", "found", "gained", "lost", "message"})
    EXPECT_TRUE(vj["violation"].contains(key)) << key;
}

TEST(Cli, SampleAndConnect) {
  const std::string m = models();
  Result s = run("sample " + m + "cube.off " + m + "box.off --cf \"v-f(v0,f5)\" -n 3 --json --seed 7");
  ASSERT_EQ(s.status, 0) << s.err;
  const auto sj = nlohmann::json::parse(s.out);
  EXPECT_EQ(sj["status"], "found");
  ASSERT_EQ(sj["samples"].size(), 3u);
  // Every sample is in the CF: detect it again.
  for (const auto& p : sj["samples"]) {
    std::string pose = "q=";
    for (int i = 0; i < 4; ++i) {
      if (i) pose += ",";
      pose += p["q"][i].get<std::string>();
    }
    pose += " t=";
    for (int i = 0; i < 3; ++i) {
      if (i) pose += ",";
      pose += p["t"][i].get<std::string>();
    }
    Result d = run("detect " + m + "cube.off " + m + "box.off --pose \"" + pose + "\"");
    EXPECT_EQ(d.out, "v-f(v0,f5)\n") << pose;
  }
  // The same seed gives the same bytes.
  EXPECT_EQ(run("sample " + m + "cube.off " + m + "box.off --cf \"v-f(v0,f5)\" -n 3 --json --seed 7").out, s.out);
  // A quarter turn about the box's normal and a slide: one certified segment.
  Result c = run("connect " + m + "cube.off " + m + "box.off --from \"" + kFlat + "\" --to \"q=1,0,0,1 t=1,1/2,1\" --json");
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(nlohmann::json::parse(c.out)["result"], "found");
}

TEST(Cli, MotionErrors) {
  const std::string m = models();
  expect_one_line_error(run("relax " + m + "cube.off " + m + "box.off --pose \"q=1,0,0,0 t=0,0,5\" --to none"), 1,
                        "separated");
  expect_one_line_error(run("relax " + m + "cube.off " + m + "box.off --pose \"" + kFlat + "\" --to \"e-f(e9,e5)\""), 1,
                        "e-f");
  expect_one_line_error(run("relax " + m + "cube.off " + m + "box.off --pose \"" + kFlat + "\""), 2, "--to");
  const std::string nofmt = write_temp("nofmt.json", R"({"start": {}})");
  expect_one_line_error(run("certify " + m + "cube.off " + m + "box.off " + nofmt), 1, "missing \"format\"");
  const std::string badS = write_temp(
      "bad_s.json",
      R"({"format": "cstate-path/1", "start": {"pose": {"q": ["1","0","0","0"], "t": ["1/2","1/2","1"]}, "cf": []},
          "segments": [{"axis": ["0","0","0"], "end": "0", "t": [["0"],["0"],["1"]], "cf": []}]})");
  expect_one_line_error(run("certify " + m + "cube.off " + m + "box.off " + badS), 1, "segments[0].end");
  const std::string badT = write_temp(
      "bad_t.json",
      R"({"format": "cstate-path/1", "start": {"pose": {"q": ["1","0","0","0"], "t": ["0","0","5"]}, "cf": []},
          "segments": [{"axis": ["0","0","0"], "end": "1", "t": [["0"],["0"]], "cf": []}]})");
  expect_one_line_error(run("certify " + m + "cube.off " + m + "box.off " + badT), 1, "3 coefficient arrays");
  const std::string notjson = write_temp("not.json", "{");
  expect_one_line_error(run("events " + m + "cube.off " + m + "box.off " + notjson), 1, "not valid JSON");
  expect_one_line_error(run("certify " + m + "cube.off " + m + "box.off /nonexistent.json"), 1, "cannot open");
  expect_one_line_error(run("sample " + m + "cube.off " + m + "box.off --cf none"), 1, "none");
  expect_one_line_error(
      run("connect " + m + "cube.off " + m + "box.off --from \"" + kFlat + "\" --to \"q=1,0,0,0 t=0,0,5\""), 1,
      "different states");
}

TEST(Cli, GcrPlanMergeGrow) {
  const std::string m = models();
  const std::string dir = std::string(::testing::TempDir());
  const std::string g = dir + "cli_gcr.json", gml = dir + "cli_gcr.graphml", svg = dir + "cli_gcr.svg";
  // The cube flat on the table's top (table.off, seed f-f): the main job's graph.
  Result r = run("gcr " + m + "cube.off " + m + "table.off --seed \"q=1,0,0,0 t=0,0,0\" -o " + g + " --graphml " + gml +
                 " --svg " + svg);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("states "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("hypotheses "), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(g));
  EXPECT_EQ(j["format"], "cstate-graph/1");
  EXPECT_EQ(j["nodes"][0]["text"], "f-f(f4,f5)");
  EXPECT_TRUE(j["nodes"][0]["seed"].get<bool>());
  EXPECT_NE(slurp(gml).find("<graphml"), std::string::npos);
  EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
  // Plan from the seed to free space: certified end to end, the motion written as a path.
  std::size_t free_id = 0;
  for (const auto& n : j["nodes"])
    if (n["cf"].empty()) free_id = n["id"].get<std::size_t>();
  ASSERT_NE(free_id, 0u);
  const std::string path = dir + "cli_plan.json";
  Result p = run("plan " + m + "cube.off " + m + "table.off " + g + " --from 0 --to " + std::to_string(free_id) + " -o " +
                 path + " --json");
  ASSERT_EQ(p.status, 0) << p.err;
  const auto pj = nlohmann::json::parse(p.out);
  EXPECT_EQ(pj["result"], "found");
  EXPECT_TRUE(pj["certified"].get<bool>());
  EXPECT_EQ(run("certify " + m + "cube.off " + m + "table.off " + path).status, 0);
  // Merging the graph with itself joins every state to itself: the same states.
  const std::string merged = dir + "cli_merged.json";
  Result mg = run("merge " + m + "cube.off " + m + "table.off " + g + " " + g + " -o " + merged + " -q");
  ASSERT_EQ(mg.status, 0) << mg.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(merged))["nodes"].size(), j["nodes"].size());
  // Growing the seed again into the graph adds nothing (it joins the expanded seed state).
  const std::string grown = dir + "cli_grown.json";
  Result gr = run("grow " + m + "cube.off " + m + "table.off " + g + " --seed \"q=1,0,0,0 t=1,1,0\" -o " + grown + " -q");
  ASSERT_EQ(gr.status, 0) << gr.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(grown))["nodes"].size(), j["nodes"].size());
  // Bad input: a seed not in contact, a graph of other models, unknown ids, another format;
  // no partial output file is left behind.
  const std::string none = dir + "cli_none.json";
  expect_one_line_error(run("gcr " + m + "cube.off " + m + "table.off --seed \"q=1,0,0,0 t=0,0,3\" -o " + none), 1,
                        "not a contact state");
  std::ifstream left(none);
  EXPECT_FALSE(left.good()) << "no output file on failure";
  expect_one_line_error(run("plan " + m + "cube.off " + m + "box.off " + g + " --from 0 --to 1"), 1, "other models");
  expect_one_line_error(run("plan " + m + "cube.off " + m + "table.off " + g + " --from 0 --to 99999"), 1, "no state 99999");
  expect_one_line_error(run("merge " + m + "cube.off " + m + "table.off " + g + " " + path + " -o " + merged), 1,
                        "cstate-graph/1");
  // The identity checks' roadmap budget: a negative one is bad usage, named; on the
  // cube/table graph every check is joined without it, so the graph is the same with it.
  expect_one_line_error(run("gcr " + m + "cube.off " + m + "table.off --seed \"q=1,0,0,0 t=0,0,0\" -o " + none +
                            " --join-roadmap-edges -1"),
                        2, "--join-roadmap-edges");
  const std::string roadmap = dir + "cli_gcr_roadmap.json";
  Result rm = run("gcr " + m + "cube.off " + m + "table.off --seed \"q=1,0,0,0 t=0,0,0\" -o " + roadmap +
                  " --join-roadmap-edges 16 -q");
  ASSERT_EQ(rm.status, 0) << rm.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(roadmap))["nodes"].size(), j["nodes"].size());
}
