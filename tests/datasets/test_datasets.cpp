// The bundled datasets (datasets/manifest.json, written by datasets/tools/make_datasets.py):
// every model loads, is valid and has the element counts the generator derived for it
// independently; every seed pose of every pair is a contact whose CF is the one the
// generator derived by construction (each seed's "why" in the manifest says which elements
// touch and why; the generator turned them into ids by cstate's numbering, kernel/README.md).
// Each model is loaded once (the 1000-face bodies dominate the run time).
#include "cstate/contact/detect.hpp"
#include "cstate/kernel/pose.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <string>

namespace cstate::test {
namespace {

namespace fs = std::filesystem;

const fs::path datasets_dir = fs::path(CSTATE_SOURCE_DIR) / "datasets";

const nlohmann::json& manifest() {
  static const nlohmann::json j = [] {
    std::ifstream in(datasets_dir / "manifest.json");
    if (!in) throw std::runtime_error("cannot open datasets/manifest.json");
    return nlohmann::json::parse(in);
  }();
  return j;
}

// Models by manifest path ("models/cube.off"), loaded on first use.
const Contact_body& body(const std::string& file) {
  static std::map<std::string, std::unique_ptr<Polyhedron>> polyhedra;
  static std::map<std::string, std::unique_ptr<Contact_body>> bodies;
  auto it = bodies.find(file);
  if (it == bodies.end()) {
    auto& p = polyhedra[file] = std::make_unique<Polyhedron>(read_polyhedron((datasets_dir / file).string()));
    it = bodies.emplace(file, std::make_unique<Contact_body>(*p)).first;
  }
  return *it->second;
}

TEST(datasets, ManifestHasThirtyPairsWithUniqueNames) {
  const auto& m = manifest();
  EXPECT_EQ(m.at("format"), "cstate-datasets/1");
  const auto& pairs = m.at("pairs");
  EXPECT_GE(pairs.size(), 30u);
  std::set<std::string> names;
  for (const auto& p : pairs) EXPECT_TRUE(names.insert(p.at("name").get<std::string>()).second) << p.at("name");
}

// Every file named exists, every pair names listed models, and every .off file of
// datasets/models is in the manifest (nothing there that the generator did not write).
TEST(datasets, EveryFileNamedExists) {
  const auto& m = manifest();
  std::set<std::string> files;
  for (const auto& [name, model] : m.at("models").items()) {
    const std::string file = model.at("file");
    EXPECT_EQ(file, "models/" + name + ".off");
    EXPECT_TRUE(fs::is_regular_file(datasets_dir / file)) << file;
    files.insert(file);
  }
  for (const auto& p : m.at("pairs")) {
    for (const char* role : {"a", "b"}) {
      const std::string file = p.at(role);
      EXPECT_TRUE(files.count(file)) << p.at("name") << ": " << file << " is not among the models";
      EXPECT_TRUE(fs::is_regular_file(datasets_dir / file)) << file;
    }
    EXPECT_FALSE(p.at("source").get<std::string>().empty()) << p.at("name");
  }
  for (const auto& entry : fs::directory_iterator(datasets_dir / "models")) {
    if (entry.path().extension() != ".off") continue;
    EXPECT_TRUE(files.count("models/" + entry.path().filename().string())) << entry.path() << " is not in the manifest";
  }
}

// read_polyhedron validates (closed, manifold, oriented, no self-intersection); the counts of
// merged faces, corners and edges and the convexity are those the generator computed.
TEST(datasets, EveryModelLoadsWithTheCountsOfTheManifest) {
  for (const auto& [name, model] : manifest().at("models").items()) {
    SCOPED_TRACE(name);
    const Polyhedron* p = nullptr;
    ASSERT_NO_THROW(p = &body(model.at("file")).polyhedron());
    EXPECT_EQ(p->faces().size(), model.at("faces").get<std::size_t>());
    EXPECT_EQ(p->vertices().size(), model.at("vertices").get<std::size_t>());
    EXPECT_EQ(p->edges().size(), model.at("edges").get<std::size_t>());
    EXPECT_EQ(p->is_convex(), model.at("convex").get<bool>());
  }
}

// Every seed: detect says contact, with the manifest's CF text and PC count; the text parses
// against the two models back to the same CF.
TEST(datasets, EverySeedHasTheCfOfTheManifest) {
  std::size_t seeds = 0;
  for (const auto& p : manifest().at("pairs")) {
    const Contact_body& a = body(p.at("a"));
    const Contact_body& b = body(p.at("b"));
    EXPECT_FALSE(p.at("seeds").empty()) << p.at("name");
    for (const auto& s : p.at("seeds")) {
      SCOPED_TRACE(p.at("name").get<std::string>() + " / " + s.at("name").get<std::string>());
      ++seeds;
      const Pose pose = parse_pose(s.at("pose").get<std::string>());
      const Detect_result r = detect(a, b, pose);
      ASSERT_EQ(r.status, Detect_status::contact) << to_string(r.status);
      EXPECT_EQ(to_string(r.cf), s.at("cf").get<std::string>());
      EXPECT_EQ(r.cf.size(), s.at("pcs").get<std::size_t>());
      EXPECT_EQ(parse_contact_formation(s.at("cf").get<std::string>(), &a.polyhedron(), &b.polyhedron()), r.cf);
      EXPECT_FALSE(s.at("why").get<std::string>().empty());
    }
  }
  EXPECT_GE(seeds, 90u);
}

// The seeds cover 1-, 2- and 3-PC CFs: a 1-PC seed for 30 pairs, 2-PC for 20, 3-PC for 10.
TEST(datasets, SeedsCoverOneTwoAndThreePcs) {
  std::map<std::size_t, std::set<std::string>> pairs_with;
  for (const auto& p : manifest().at("pairs"))
    for (const auto& s : p.at("seeds")) pairs_with[s.at("pcs").get<std::size_t>()].insert(p.at("name"));
  EXPECT_GE(pairs_with[1].size(), 30u);
  EXPECT_GE(pairs_with[2].size(), 20u);
  EXPECT_GE(pairs_with[3].size(), 10u);
}

}  // namespace
}  // namespace cstate::test
