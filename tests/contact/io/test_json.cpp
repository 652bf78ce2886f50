// Tests of contact/io/json.hpp: the JSON forms of PCs, CFs, poses and planes, both ways, and
// the messages for malformed values.
#include "cstate/contact/io/json.hpp"
#include "cstate/kernel/error.hpp"

#include <gtest/gtest.h>

namespace cstate {
namespace {

TEST(Json, ContactFormationBothWays) {
  const auto cf = parse_contact_formation("v-f(v3,f1) + f-f(f0,f5) + e-f(e3,f2)");
  const auto j = to_json(cf);
  // Canonical order: f-f, e-f, v-f.
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[2]["type"], "v-f");
  EXPECT_EQ(j[2]["a"], "v3");
  EXPECT_EQ(j[2]["b"], "f1");
  EXPECT_EQ(j[0], (nlohmann::json{{"type", "f-f"}, {"a", "f0"}, {"b", "f5"}}));
  EXPECT_EQ(contact_formation_from_json(j, "cf"), cf);
  EXPECT_EQ(to_json(Contact_formation()), nlohmann::json::array());
  EXPECT_TRUE(contact_formation_from_json(nlohmann::json::array(), "cf").empty());
}

TEST(Json, PoseBothWaysExactly) {
  // q = (1, 2, 0, 0) is primitive with w > 0, kept as is; t has a fraction and an integer.
  const Pose p = parse_pose("q=1,2,0,0 t=1/3,-2,5/7");
  const auto j = to_json(p);
  EXPECT_EQ(j["q"], (nlohmann::json{"1", "2", "0", "0"}));
  EXPECT_EQ(j["t"], (nlohmann::json{"1/3", "-2", "5/7"}));
  EXPECT_EQ(pose_from_json(j, "pose"), p);
  // Rational quaternion components are scaled to the canonical integer quaternion:
  // (1/2, 1, 0, 0) ~ (1, 2, 0, 0). Decimals are exact: 0.1 = 1/10.
  const auto k = nlohmann::json::parse(R"({"q": ["1/2", "1", "0", "0"], "t": ["0.1", "0", "0"]})");
  const Pose r = pose_from_json(k, "pose");
  EXPECT_EQ(r.rotation(), p.rotation());
  EXPECT_EQ(r.translation(), Vec3(Rational(1) / 10, 0, 0));
}

// A compound turn's second axis ("inner_axis", path.hpp) is written only when nonzero and
// read back exactly; a fixed-axis segment has none, and a bad one is named.
TEST(Json, PathWithACompoundTurnBothWays) {
  Contact_path p;
  p.start = parse_pose("q=1,0,0,0 t=0,0,0");
  p.start_cf = parse_contact_formation("f-f(f4,f5)");
  Path_segment seg;
  seg.axis = Vec3(0, 0, 1);
  seg.inner_axis = Vec3(0, Rational(-1, 2), 0);
  seg.length = Rational(1, 3);
  seg.t = {std::vector<Rational>{0, Rational(1, 7)}, std::vector<Rational>{0}, std::vector<Rational>{0}};
  seg.cf = parse_contact_formation("e-f(e1,f5)");
  p.segments.push_back(seg);
  seg.inner_axis = Vec3();
  p.segments.push_back(seg);
  const auto j = to_json(p);
  EXPECT_EQ(j["segments"][0]["inner_axis"], (nlohmann::json{"0", "-1/2", "0"}));
  EXPECT_FALSE(j["segments"][1].contains("inner_axis"));
  const Contact_path back = contact_path_from_json(j, "path");
  ASSERT_EQ(back.segments.size(), 2u);
  EXPECT_EQ(back.segments[0].inner_axis, Vec3(0, Rational(-1, 2), 0));
  EXPECT_EQ(back.segments[0].axis, Vec3(0, 0, 1));
  EXPECT_TRUE(back.segments[1].inner_axis.is_zero());
  EXPECT_EQ(to_json(back), j);
  auto bad = j;
  bad["segments"][0]["inner_axis"] = nlohmann::json{"0", "x"};
  try {
    contact_path_from_json(bad, "path");
    ADD_FAILURE() << "accepted a bad inner_axis";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("path.segments[0].inner_axis"), std::string::npos) << e.what();
  }
}

// A translation denominator ("t_denominator", path.hpp) is written only when the segment has
// one and read back exactly. E = 1 − σ + σ² = (σ − 1/2)² + 3/4 is positive everywhere;
// E = 1 − 2σ vanishes at σ = 1/2 inside [0, 1] (refused, naming the member), while on a
// segment of end 1/4 it stays ≥ 1/2 (accepted).
TEST(Json, PathWithATranslationDenominatorBothWays) {
  Contact_path p;
  p.start = parse_pose("q=1,0,0,0 t=0,0,0");
  p.start_cf = parse_contact_formation("f-f(f4,f5)");
  Path_segment seg;
  seg.axis = Vec3(0, 0, Rational(1, 2));
  seg.t = {std::vector<Rational>{0, 1}, std::vector<Rational>{0}, std::vector<Rational>{0}};
  seg.t_den = {1, -1, 1};
  seg.cf = parse_contact_formation("f-f(f4,f5)");
  p.segments.push_back(seg);
  seg.t_den.clear();
  p.segments.push_back(seg);
  const auto j = to_json(p);
  EXPECT_EQ(j["segments"][0]["t_denominator"], (nlohmann::json{"1", "-1", "1"}));
  EXPECT_FALSE(j["segments"][1].contains("t_denominator"));
  const Contact_path back = contact_path_from_json(j, "path");
  EXPECT_EQ(back.segments[0].t_den, (std::vector<Rational>{1, -1, 1}));
  EXPECT_TRUE(back.segments[1].t_den.empty());
  EXPECT_EQ(to_json(back), j);
  auto bad = j;
  bad["segments"][0]["t_denominator"] = nlohmann::json{"1", "-2"};
  try {
    contact_path_from_json(bad, "path");
    ADD_FAILURE() << "accepted a denominator with a root in [0, 1]";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("path.segments[0].t_denominator"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("must be positive on [0, 1]"), std::string::npos) << e.what();
  }
  bad["segments"][0]["end"] = "1/4";
  EXPECT_EQ(contact_path_from_json(bad, "path").segments[0].t_den, (std::vector<Rational>{1, -2}));
  bad["segments"][0]["t_denominator"] = nlohmann::json::array();
  EXPECT_THROW(contact_path_from_json(bad, "path"), Input_error);
}

TEST(Json, PlaneIsExactStrings) {
  const Plane pl{Vec3(0, 0, -1), Rational(3) / 2};
  EXPECT_EQ(to_json(pl), nlohmann::json::parse(R"({"normal": ["0", "0", "-1"], "offset": "3/2"})"));
}

TEST(Json, BadValuesNameWhere) {
  struct Case {
    const char* json;
    const char* message;
  } pose_cases[] = {
      {R"([1, 2])", "pose: expected an object, got [1,2]"},
      {R"({"t": ["0", "0", "0"]})", "pose: missing \"q\""},
      {R"({"q": ["1", "0", "0"], "t": ["0", "0", "0"]})", "pose.q: expected an array of 4 numbers"},
      {R"({"q": [1, 0, 0, 0], "t": ["0", "0", "0"]})", "pose.q[0]: expected an exact number as a string"},
      {R"({"q": ["0", "0", "0", "0"], "t": ["0", "0", "0"]})", "pose.q: the zero quaternion is no rotation"},
      {R"({"q": ["1", "0", "0", "0"], "t": ["0", "x", "0"]})", "pose.t[1]: "},
  };
  for (const auto& c : pose_cases) {
    try {
      pose_from_json(nlohmann::json::parse(c.json), "pose");
      ADD_FAILURE() << "accepted " << c.json;
    } catch (const Input_error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
  try {
    contact_formation_from_json(nlohmann::json::parse(R"([{"type": "v-f", "a": "v3", "b": "f1"},
                                                          {"type": "v-f", "a": "v3", "b": "f1"}])"),
                                "cf");
    ADD_FAILURE();
  } catch (const Input_error& e) {
    EXPECT_STREQ(e.what(), "cf: lists a principal contact twice");
  }
  try {
    contact_formation_from_json(nlohmann::json::parse(R"([{"type": "x-y", "a": "v3", "b": "f1"}])"), "cf");
    ADD_FAILURE();
  } catch (const Input_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cf[0]: ", 0), 0u) << e.what();
  }
  // A long value is quoted shortened, never in full.
  const std::string big = "[\"" + std::string(500, 'x') + "\"]";
  try {
    pose_from_json(nlohmann::json::parse(big), "pose");
    ADD_FAILURE();
  } catch (const Input_error& e) {
    EXPECT_LT(std::string(e.what()).size(), 120u) << e.what();
  }
}

}  // namespace
}  // namespace cstate
