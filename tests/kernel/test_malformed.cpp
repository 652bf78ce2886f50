// The malformed-model corpus: every file in tests/kernel/malformed/ listed in EXPECTED.tsv
// is rejected with Input_error whose one-line message contains the expected text; and a
// parser fuzz: random token-level mutations of a valid model either load or are rejected
// with Input_error — never another exception, never a crash.
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

namespace {

const std::string dir = std::string(CSTATE_SOURCE_DIR) + "/tests/kernel/malformed/";

struct Expected {
  std::string file, message, note;
};

std::vector<Expected> corpus() {
  std::ifstream in(dir + "EXPECTED.tsv");
  std::vector<Expected> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    Expected e;
    std::getline(ls, e.file, '\t');
    std::getline(ls, e.message, '\t');
    std::getline(ls, e.note, '\t');
    out.push_back(e);
  }
  return out;
}

}  // namespace

TEST(MalformedCorpus, HasAtLeastFortyCases) { EXPECT_GE(corpus().size(), 43u); }

TEST(MalformedCorpus, EachRejectedWithItsMessage) {
  for (const auto& e : corpus()) {
    try {
      cstate::read_polyhedron(dir + e.file);
      ADD_FAILURE() << e.file << " (" << e.note << ") was accepted";
    } catch (const cstate::Input_error& err) {
      const std::string what = err.what();
      EXPECT_NE(what.find(e.message), std::string::npos) << e.file << ": got \"" << what << "\"";
      EXPECT_EQ(what.find('\n'), std::string::npos) << "message must be one line: " << what;
      // The message names the file it is about.
      EXPECT_NE(what.find(e.file), std::string::npos) << what;
      // ... and stays short whatever the file holds (tokens are quoted by an excerpt of at
      // most 60 characters): the path plus at most 200 characters.
      EXPECT_LE(what.size(), dir.size() + e.file.size() + 200) << e.file << ": " << what.substr(0, 300);
    }
  }
}

TEST(ReadPolyhedron, FileLevelErrors) {
  auto message = [](const std::string& path) {
    try {
      cstate::read_polyhedron(path);
    } catch (const cstate::Input_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(dir + "does_not_exist.off").find("cannot open"), std::string::npos);
  EXPECT_NE(message(dir + "EXPECTED.tsv").find("unknown model format"), std::string::npos);
  EXPECT_NE(message(dir).find("unknown model format"), std::string::npos);
}

// One token-level mutation of a model text: 1–3 tokens erased, replaced by junk or with junk
// inserted, then laid out again per_line tokens a line (the rest on the last line).
std::string mutated(const std::string& model, const std::vector<std::string>& junk, const std::vector<int>& per_line,
                    std::mt19937_64& rng) {
  std::vector<std::string> t;
  {
    std::istringstream in(model);
    for (std::string w; in >> w;) t.push_back(w);
  }
  const int edits = 1 + static_cast<int>(rng() % 3);
  for (int k = 0; k < edits; ++k) {
    std::size_t i = rng() % t.size();
    switch (rng() % 3) {
      case 0: t.erase(t.begin() + static_cast<std::ptrdiff_t>(i)); break;
      case 1: t[i] = junk[rng() % junk.size()]; break;
      default: t.insert(t.begin() + static_cast<std::ptrdiff_t>(i), junk[rng() % junk.size()]); break;
    }
  }
  std::string text;
  std::size_t pos = 0;
  for (int n : per_line) {
    for (int j = 0; j < n && pos < t.size(); ++j) text += t[pos++] + " ";
    text += "\n";
  }
  while (pos < t.size()) text += t[pos++] + " ";
  return text;
}

TEST(ReadPolyhedron, FuzzedOffIsAcceptedOrRejectedCleanly) {
  const std::string box =
      "OFF\n8 6 0\n0 0 0\n2 0 0\n2 2 0\n0 2 0\n0 0 1\n2 0 1\n2 2 1\n0 2 1\n"
      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  const std::vector<std::string> junk = {"-1", "9",  "1/0", "nan", "0.5", "1e3",         "#", "x",
                                        "",   "4",  "3",   "OFF", "99999999999", "-0", "1/3"};
  std::mt19937_64 rng(2024);
  int accepted = 0, rejected = 0;
  for (int round = 0; round < 3000; ++round) {
    // Keep the line structure of the original: header, counts, 8 vertices, 6 faces.
    const std::string text = mutated(box, junk, {1, 3, 3, 3, 3, 3, 3, 3, 3, 3, 5, 5, 5, 5, 5, 5}, rng);
    try {
      cstate::parse_off(text, "fuzz.off");
      ++accepted;
    } catch (const cstate::Input_error& e) {
      ++rejected;
      EXPECT_EQ(std::string(e.what()).rfind("fuzz.off", 0), 0u) << e.what();
    }
  }
  EXPECT_GT(rejected, 2000);  // nearly every mutation breaks the model
  RecordProperty("accepted", accepted);
}

TEST(ReadPolyhedron, FuzzedVariantsAreAcceptedOrRejectedCleanly) {
  // The same token-level mutations on the OFF variants: a CNOFF box whose vertices carry a
  // normal and an RGB colour and whose faces carry RGBA colours. Junk includes other
  // keywords, colour-like numbers and huge or long tokens. Every outcome is a load or an
  // Input_error naming the file (never another exception, never a crash), and every
  // message stays short (tokens are quoted by excerpts).
  const std::string box =
      "CNOFF\n8 6 0\n0 0 0 0 0 -1 1 0 0\n2 0 0 0 0 -1 1 0 0\n2 2 0 0 0 -1 1 0 0\n0 2 0 0 0 -1 1 0 0\n"
      "0 0 1 0 0 1 0 1 0\n2 0 1 0 0 1 0 1 0\n2 2 1 0 0 1 0 1 0\n0 2 1 0 0 1 0 1 0\n"
      "4 0 3 2 1 .5 .5 .5 1\n4 4 5 6 7 .5 .5 .5 1\n4 0 1 5 4 .5 .5 .5 1\n4 1 2 6 5 .5 .5 .5 1\n"
      "4 2 3 7 6 .5 .5 .5 1\n4 3 0 4 7 .5 .5 .5 1\n";
  const std::string long_token(5000, '9');
  const std::vector<std::string> junk = {"COFF", "NOFF", "OFF", "nOFF", "4OFF",    "3",      "255",     "0.5", "1e999999",
                                        "1e-1000", "#",  "nan", "-1",   "4",    "999999999", "BINARY", long_token};
  std::mt19937_64 rng(77);
  int accepted = 0, rejected = 0;
  for (int round = 0; round < 2000; ++round) {
    const std::string text = mutated(box, junk, {1, 3, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9}, rng);
    try {
      cstate::parse_off(text, "fuzz.off");
      ++accepted;
    } catch (const cstate::Input_error& e) {
      ++rejected;
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("fuzz.off", 0), 0u) << what;
      EXPECT_LT(what.size(), 250u) << what.substr(0, 300);
    }
  }
  EXPECT_GT(rejected, 1500);
  EXPECT_GT(accepted, 0);  // some mutations keep a valid file (e.g. a colour value replaced by "0.5")
  RecordProperty("accepted", accepted);
}
