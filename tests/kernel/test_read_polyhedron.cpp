// OFF/OBJ reading: exact decimals and fractions, both formats give the same polyhedron.
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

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

// ---- OFF variants (kernel/README.md, "Reading OFF") ----

namespace {

std::string message_of(const std::string& text, const std::string& name = "t.off") {
  try {
    cstate::parse_off(text, name);
  } catch (const cstate::Input_error& e) {
    return e.what();
  }
  return "accepted";
}

// The 0.1 x 0.2 x 1/3 box of box_off with `vertex_extra` after each vertex's coordinates,
// `face_extra` after each face's index list, and `header` instead of "OFF".
std::string box_variant(const std::string& header, const std::string& vertex_extra, const std::string& face_extra) {
  const char* v[] = {"0 0 0", "0.1 0 0", "0.1 0.2 0", "0 0.2 0", "0 0 1/3", "0.1 0 1/3", "0.1 0.2 1/3", "0 0.2 1/3"};
  const char* f[] = {"4 0 3 2 1", "4 4 5 6 7", "4 0 1 5 4", "4 1 2 6 5", "4 2 3 7 6", "4 3 0 4 7"};
  std::string s = header + "\n8 6 0\n";
  for (const char* p : v) s += std::string(p) + (vertex_extra.empty() ? "" : " " + vertex_extra) + "\n";
  for (const char* q : f) s += std::string(q) + (face_extra.empty() ? "" : " " + face_extra) + "\n";
  return s;
}

}  // namespace

TEST(ReadOff, VariantsWithIgnoredVertexValues) {
  // Each variant declares what follows x y z; the geometry is the box (volume 1/150).
  EXPECT_EQ(cstate::parse_off(box_variant("COFF", "0.5 0.5 0.5", "")).volume(), Rational(1, 150));      // RGB
  EXPECT_EQ(cstate::parse_off(box_variant("COFF", "192 192 192 255", "")).volume(), Rational(1, 150));  // RGBA
  EXPECT_EQ(cstate::parse_off(box_variant("NOFF", "0 0 -1", "")).volume(), Rational(1, 150));
  EXPECT_EQ(cstate::parse_off(box_variant("CNOFF", "0 0 1 1 0 0", "")).volume(), Rational(1, 150));
  EXPECT_EQ(cstate::parse_off(box_variant("CNOFF", "0 0 1 1 0 0 1", "")).volume(), Rational(1, 150));
  EXPECT_EQ(cstate::parse_off(box_variant("STOFF", "0.25 0.75", "")).volume(), Rational(1, 150));
  EXPECT_EQ(cstate::parse_off(box_variant("STCNOFF", "0 0 1 1 0 0 0.25 0.75", "")).volume(), Rational(1, 150));
  // nOFF: the dimension (3) comes before the counts, on the header line or the next.
  std::string s = box_variant("nOFF", "", "");
  EXPECT_EQ(cstate::parse_off("nOFF\n3\n" + s.substr(5)).volume(), Rational(1, 150));
  EXPECT_EQ(cstate::parse_off("nOFF 3\n" + s.substr(5)).volume(), Rational(1, 150));
  EXPECT_EQ(cstate::parse_off("nOFF 3 8 6 0\n" + s.substr(s.find("0 0 0\n"))).volume(), Rational(1, 150));
}

TEST(ReadOff, VariantsRejectWhatTheyDoNotDeclare) {
  // Plain OFF: exactly 3 numbers per vertex (unchanged).
  EXPECT_NE(message_of(box_variant("OFF", "0.5 0.5 0.5", "")).find("vertex 0 needs 3 coordinates, found 6 tokens"),
            std::string::npos);
  // COFF: the colour has 3 or 4 values, not 2 or 5.
  EXPECT_NE(message_of(box_variant("COFF", "1 1", "")).find("t.off:3: vertex 0 needs 3 coordinates, a colour (3 or 4 "
                                                             "values) (COFF), found 5 tokens"),
            std::string::npos)
      << message_of(box_variant("COFF", "1 1", ""));
  EXPECT_NE(message_of(box_variant("COFF", "1 1 1 1 1", "")).find("found 8 tokens"), std::string::npos);
  // NOFF needs its normal.
  EXPECT_NE(message_of(box_variant("NOFF", "", "")).find("vertex 0 needs 3 coordinates, a normal (3 values) (NOFF), "
                                                         "found 3 tokens"),
            std::string::npos);
  // Ignored values must still be numbers.
  EXPECT_NE(message_of(box_variant("COFF", "1 nan 1", "")).find("t.off:3: bad vertex attribute: 'nan' is not an exact number"),
            std::string::npos);
  EXPECT_NE(message_of(box_variant("OFF", "", "0.5 x 0.5")).find("t.off:11: bad face colour: 'x' is not an exact number"),
            std::string::npos);
  // Unsupported forms are named.
  EXPECT_NE(message_of(box_variant("4OFF", "1", "")).find("t.off:1: '4OFF': homogeneous coordinates (4OFF) are not supported"),
            std::string::npos);
  EXPECT_NE(message_of("nOFF\n4\n" + box_variant("OFF", "", "").substr(4))
                .find("t.off:2: dimension '4' after nOFF is not supported (cstate models are 3-dimensional)"),
            std::string::npos);
  EXPECT_NE(message_of("OFF BINARY\n").find("t.off:1: binary OFF is not supported"), std::string::npos);
  EXPECT_NE(message_of("XOFF\n8 6 0\n").find("expected 'OFF' or the counts line, found 'XOFF'"), std::string::npos);
}

TEST(ReadOff, FaceColours) {
  // RGB and RGBA face colours after the index list are ignored, in any variant, when one of
  // them is not a plain integer (an index list never holds one)...
  EXPECT_EQ(cstate::parse_off(box_variant("OFF", "", ".7 0 0")).volume(), Rational(1, 150));
  EXPECT_EQ(cstate::parse_off(box_variant("OFF", "", "0.5 0.5 0.5 1")).volume(), Rational(1, 150));
  // ...or, in a file that declares colours (COFF), also when all are integers (0..255).
  EXPECT_EQ(cstate::parse_off(box_variant("COFF", "255 0 0", "255 0 0")).volume(), Rational(1, 150));
  // Three or four integers after the list of a plain OFF: a miscounted face, still an error
  // (face 0 is "4 0 3 2 1" followed by "5 6 7": it lists 7 values).
  EXPECT_NE(message_of(box_variant("OFF", "", "5 6 7")).find("t.off:11: face 0 announces 4 vertices but lists 7"),
            std::string::npos);
  // One or two extra values are never a colour, and fewer than announced is always an error.
  EXPECT_NE(message_of(box_variant("COFF", "1 1 1", "0.5")).find("face 0 announces 4 vertices but lists 5"), std::string::npos);
  EXPECT_NE(message_of(box_variant("COFF", "1 1 1", "0.5 0.5")).find("face 0 announces 4 vertices but lists 6"),
            std::string::npos);
  EXPECT_NE(message_of(box_variant("COFF", "1 1 1", "0.5 0.5 0.5 0.5 0.5")).find("announces 4 vertices but lists 9"),
            std::string::npos);
}

TEST(ReadOff, LookAlikeFilesLoad) {
  // tests/kernel/lookalike/: files written the way real ones are (CGAL's COFF files carry
  // RGBA integer vertex colours; hand-edited files have comments everywhere). Both are the
  // 2 x 2 x 1 box: volume 4, 6 faces, 12 edges, 8 vertices.
  const std::string dir = std::string(CSTATE_SOURCE_DIR) + "/tests/kernel/lookalike/";
  for (const char* f : {"coff_box.off", "commented.off"}) {
    const auto p = cstate::read_polyhedron(dir + f);
    EXPECT_EQ(p.volume(), Rational(4)) << f;
    EXPECT_EQ(p.faces().size(), 6u) << f;
    EXPECT_EQ(p.edges().size(), 12u) << f;
    EXPECT_EQ(p.vertices().size(), 8u) << f;
  }
}

TEST(ReadOff, HugeCountsAreCheckedAgainstTheFile) {
  // The header announces 999,999,999 vertices but the file holds 2: a clear error, no
  // allocation for a billion vertices (this threw std::bad_alloc before).
  EXPECT_NE(message_of("OFF\n999999999 6 0\n0 0 0\n1 0 0\n").find("t.off: the file ends after 2 of 999999999 vertices"),
            std::string::npos);
  EXPECT_NE(message_of("OFF\n3 999999999 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
                .find("t.off: the file ends after 1 of 999999999 faces"),
            std::string::npos);
  // A face announcing a billion vertices.
  EXPECT_NE(message_of("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n999999999 0 1 2\n")
                .find("t.off:6: face 0 announces 999999999 vertices but lists 3"),
            std::string::npos);
}

TEST(ReadOff, LongTokensAreQuotedShort) {
  const std::string junk(200000, '7');
  // A 200,000-digit count, a 200,000-character header word, a long coordinate: every message
  // quotes at most 57 characters and the length.
  for (const std::string& text : {"OFF\n" + junk + " 6 0\n", "X" + junk + "\n8 6 0\n",
                                  "OFF\n1 1 0\n" + junk + "x 0 0\n3 0 0 0\n", box_variant("OFF", "", "").replace(
                                      box_variant("OFF", "", "").find("0.1 0 0"), 3, "0.1" + junk)}) {
    const std::string m = message_of(text);
    EXPECT_LT(m.size(), 240u) << m.substr(0, 300);
    EXPECT_NE(m.find("...(2000"), std::string::npos) << m.substr(0, 300);
  }
}

// ---- Real meshes: a sample of the OFF files CGAL ships (Debian libcgal-demo puts them in
// /usr/share/doc/libcgal-dev/data.tar.gz). Never copied into the repository: the test
// extracts them into a temporary directory and is skipped when the package is missing. ----

TEST(CgalData, SampleLoadsOrIsRefusedClearly) {
  const std::string tarball = "/usr/share/doc/libcgal-dev/data.tar.gz";
  if (!std::filesystem::exists(tarball)) GTEST_SKIP() << "libcgal-demo is not installed (" << tarball << ")";
  const auto dir = std::filesystem::temp_directory_path() / ("cstate_cgal_data_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  struct Case {
    const char* member;
    const char* outcome;  // "load" or a substring of the refusal
    std::size_t faces;    // merged faces when it loads
  };
  const Case cases[] = {
      // A triangulated cube [-1,1]³: 12 triangles merge into 6 faces, volume 2³ = 8.
      {"data/meshes/cube.off", "load", 6},
      // COFF with RGBA integer vertex colours (refused as "expected 'OFF'" before).
      {"data/meshes/cactus.off", "load", 1236},
      // Plain OFF with an RGB face colour ".7 0 0" after each triangle: 20 triangles, 11 faces.
      {"data/meshes/quint_tris.off", "load", 11},
      {"data/meshes/pinion.off", "load", 1210},
      {"data/meshes/knot.off", "load", 4160},
      // COFF with comments, blank lines, vertex and face colours: parsed, then open.
      {"data/meshes/mesh_with_colors.off", "the mesh is not closed", 0},
      // Comments between the data of a mesh whose faces disagree in orientation.
      {"data/meshes/blobby-shuffled.off", "are inconsistently oriented", 0},
      // 7 faces announced, 8 given.
      {"data/meshes/prim.off", "unexpected data after the last face (the counts say 11 vertices and 7 faces)", 0},
      // The unit corner tetrahedron, every face clockwise: signed volume −1/6.
      {"data/meshes/tetrahedron.off", "the faces are oriented inward (the signed volume -1/6 is negative)", 0},
      {"data/meshes/boeing.off", "have the same coordinates", 0},
      {"data/meshes/3torus.off", "is not planar", 0},
      {"data/meshes/bull.off", "intersect each other (self-intersection)", 0},
      {"data/points_3/kitten.off", "the mesh has no faces", 0},
  };
  std::string members;
  for (const auto& c : cases) members += std::string(" ") + c.member;
  const std::string cmd = "tar -xzf " + tarball + " -C " + dir.string() + members;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const auto& c : cases) {
    const std::string path = (dir / c.member).string();
    try {
      const auto p = cstate::read_polyhedron(path);
      EXPECT_EQ(std::string(c.outcome), "load") << c.member << " loaded";
      EXPECT_EQ(p.faces().size(), c.faces) << c.member;
      if (std::string(c.member) == "data/meshes/cube.off") {
        EXPECT_EQ(p.volume(), Rational(8));
      }
    } catch (const cstate::Input_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.outcome), std::string::npos) << c.member << ": " << what;
      EXPECT_EQ(what.rfind(path, 0), 0u) << what;  // names the file
      EXPECT_EQ(what.find('\n'), std::string::npos);
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(ReadOff, NumbersBeyondTheDoubleRange) {
  // A box 10^400 x 10^400 x 10^-400 (doubles overflow and underflow; the filters of the
  // face and self-intersection tests must fall back to exact answers, never to wrong
  // ones). Volume 10^400 · 10^400 · 10^-400 = 10^400.
  const std::string text =
      "OFF\n8 6 0\n0 0 0\n1e400 0 0\n1e400 1e400 0\n0 1e400 0\n"
      "0 0 1e-400\n1e400 0 1e-400\n1e400 1e400 1e-400\n0 1e400 1e-400\n"
      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  const auto p = cstate::parse_off(text);
  Rational big(1);
  for (int i = 0; i < 400; ++i) big *= 10;
  EXPECT_EQ(p.volume(), big);
  EXPECT_EQ(p.faces().size(), 6u);
  EXPECT_TRUE(p.is_convex());
  // The same box with its top vertex 6 pushed below the bottom (z = -10^-400): the top
  // quad 4 5 6 7 is no longer planar. Its Newell normal (the sum of p_k × p_{k+1}) is tilted
  // by vertex 6, so the plane through vertex 4 misses vertex 5, the first one checked.
  std::string bad = text;
  bad.replace(bad.find("1e400 1e400 1e-400"), 18, "1e400 1e400 -1e-400");
  EXPECT_NE(message_of(bad).find("t.off: face 1 is not planar: vertex 5 is off the plane of the face"),
            std::string::npos)
      << message_of(bad);
}
