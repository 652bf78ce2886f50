// OFF/OBJ reading: exact decimals and fractions, both formats give the same polyhedron.
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <gtest/gtest.h>

using cstate::Rational;
using cstate::Vec3;

namespace {
const char* box_off =
    "OFF\n# a 0.1 x 0.2 x 1/3 box\n8 6 0\n"
    "0 0 0\n0.1 0 0\n0.1 0.2 0\n0 0.2 0\n0 0 1/3\n0.1 0 1/3\n0.1 0.2 1/3\n0 0.2 1/3\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
const char* box_obj =
    "# same box\no box\nv 0 0 0\nv 0.1 0 0\nv 0.1 0.2 0\nv 0 0.2 0\nv 0 0 1/3\nv 0.1 0 1/3\nv 0.1 0.2 1/3\n"
    "v 0 0.2 1/3\nvn 0 0 1\nf 1 4 3 2\nf 5/1 6/2 7/3 8/4\nf 1//1 2//1 6//1 5//1\nf 2 3 7 6\nf -6 -5 -1 -2\nf 4 1 5 8\n";
}  // namespace

TEST(ReadOff, ExactDecimalsAndFractions) {
  auto p = cstate::parse_off(box_off, "box.off");
  // Volume exactly (1/10)(2/10)(1/3) = 1/150; a double reading of 0.1 would not give this.
  EXPECT_EQ(p.volume(), Rational(1, 150));
  EXPECT_EQ(p.vertex(6).point, Vec3(Rational(1, 10), Rational(1, 5), Rational(1, 3)));
  EXPECT_EQ(p.faces().size(), 6u);
}

TEST(ReadObj, SameAsOff) {
  auto a = cstate::parse_off(box_off, "box.off");
  auto b = cstate::parse_obj(box_obj, "box.obj");  // "f -6 -5 -1 -2" = 3 4 8 7 (1-based)
  ASSERT_EQ(a.vertices().size(), b.vertices().size());
  for (std::size_t i = 0; i < a.vertices().size(); ++i) EXPECT_EQ(a.vertices()[i].point, b.vertices()[i].point);
  EXPECT_EQ(a.volume(), b.volume());
  EXPECT_EQ(a.edges().size(), b.edges().size());
}

TEST(ReadOff, CountsOnTheHeaderLineAndNoHeader) {
  std::string s = box_off;
  std::string same_line = "OFF 8 6 0\n" + s.substr(s.find("0 0 0\n"));
  EXPECT_EQ(cstate::parse_off(same_line).volume(), Rational(1, 150));
  std::string no_header = "8 6 0\n" + s.substr(s.find("0 0 0\n"));
  EXPECT_EQ(cstate::parse_off(no_header).volume(), Rational(1, 150));
}

TEST(ReadPolyhedron, BundledDatasetsLoad) {
  const std::string dir = std::string(CSTATE_SOURCE_DIR) + "/datasets/models/";
  for (const char* f : {"box.off", "cube.off", "l_block.off", "slot.off", "plate_with_hole.off"}) {
    EXPECT_NO_THROW(cstate::read_polyhedron(dir + f)) << f;
  }
}
