// PC / CF model: names, canonical order, text and JSON forms, and bad input messages.
#include "cstate/contact/principal_contact.hpp"
#include "cstate/kernel/error.hpp"
#include "../kernel/test_models.hpp"

#include <gtest/gtest.h>

using namespace cstate;

TEST(PcType, TenNamesRoundTrip) {
  const char* names[] = {"f-f", "f-e", "e-f", "f-v", "v-f", "e-e-cross", "e-v", "v-e", "v-v", "e-e-touch"};
  int k = 0;
  for (Pc_type t : all_pc_types) {
    EXPECT_STREQ(to_string(t), names[k++]);
    EXPECT_EQ(parse_pc_type(to_string(t)), t);
  }
  EXPECT_EQ(mirrored(Pc_type::f_e), Pc_type::e_f);
  EXPECT_EQ(mirrored(Pc_type::v_f), Pc_type::f_v);
  EXPECT_EQ(mirrored(Pc_type::e_e_touch), Pc_type::e_e_touch);
  EXPECT_TRUE(is_degenerate(Pc_type::v_v));
  EXPECT_FALSE(is_degenerate(Pc_type::e_e_cross));
}

TEST(ContactFormation, CanonicalText) {
  // Listed out of order with extra spaces: canonical order is by type (f-f first), then A's
  // element, then B's.
  auto cf = parse_contact_formation("  v-f(v3,f1) +f-f(f0,f5)+ e-f(e3,f2) ");
  EXPECT_EQ(to_string(cf), "f-f(f0,f5) + e-f(e3,f2) + v-f(v3,f1)");
  EXPECT_EQ(parse_contact_formation(to_string(cf)), cf);
  EXPECT_EQ(to_string(parse_contact_formation("none")), "none");
  EXPECT_EQ(to_string(mirrored(cf)), "f-f(f5,f0) + f-e(f2,e3) + f-v(f1,v3)");
}

TEST(ContactFormation, BadTextNamesThePart) {
  struct Case {
    const char* text;
    const char* message;
  } cases[] = {
      {"", "empty contact formation"},
      {"v-f(v3)", "'v-f(v3)' is not a principal contact"},
      {"v-f v3,f1", "is not a principal contact"},
      {"x-y(v3,f1)", "'x-y' is not a PC type"},
      {"v-f(e3,f1)", "a v-f contact relates a vertex of A and a face of B"},
      {"v-f(v3,f1) + ", "has an empty part"},
      {"v-f(v3,f1) + v-f(v3,f1)", "lists a principal contact twice"},
      {"v-f(v03,f1)", "'v03' is not an element id"},
  };
  for (const auto& c : cases) {
    try {
      parse_contact_formation(c.text);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const Input_error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.text << " -> " << e.what();
    }
  }
  Polyhedron box = test::make(test::box(0, 0, 0, 1, 1, 1), "box.off");
  try {
    parse_contact_formation("v-f(v8,f1)", &box, &box);
    FAIL();
  } catch (const Input_error& e) {
    EXPECT_STREQ(e.what(), "model 'box.off' has no element v8 (it has 8 vertices)");
  }
}

#include "cstate/contact/contact_plane.hpp"

TEST(ContactPlane, PerType) {
  // Unit cube A tilted on its edge e0 by q = (2,1,0,0) (cos 3/5, sin 4/5 about x) on the
  // table box [−10,10]² × [−1,0] (B's top f1: normal (0,0,1), offset 0).
  Polyhedron a = test::make(test::box(0, 0, 0, 1, 1, 1), "A"), b = test::make(test::box(-10, -10, -1, 10, 10, 0), "B");
  const Pose tilt(Quaternion(2, 1, 0, 0), Vec3());
  auto p = contact_plane(a, b, parse_principal_contact("e-f(e0,f1)"), tilt);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->normal, Vec3(0, 0, 1));
  EXPECT_EQ(p->offset, Rational(0));
  // f-v with A's bottom f0 (outward normal (0,0,−1)) moved by (0,0,1/2): the plane z = 1/2
  // with A's normal reversed, (0,0,1)·x = 1/2.
  auto q = contact_plane(a, b, parse_principal_contact("f-v(f0,v4)"), Pose::translation_by(Vec3(0, 0, Rational(1) / 2)));
  ASSERT_TRUE(q);
  EXPECT_EQ(q->normal, Vec3(0, 0, 1));
  EXPECT_EQ(q->offset, Rational(1, 2));
  // e-e-cross of A's e0 (along x) and B's e3 (v1-v2, along y at x = 10, z = −1): plane
  // normal (1,0,0) × (0,1,0) = (0,0,1) through (10,−10,−1): z = −1.
  auto c = contact_plane(a, b, parse_principal_contact("e-e-cross(e0,e3)"), Pose());
  ASSERT_TRUE(c);
  EXPECT_EQ(c->normal, Vec3(0, 0, 1));
  EXPECT_EQ(c->offset, Rational(-1));
  // Degenerate PCs have none; parallel "crossing" edges are a precondition error.
  EXPECT_FALSE(contact_plane(a, b, parse_principal_contact("v-v(v0,v1)"), Pose()));
  EXPECT_FALSE(contact_plane(a, b, parse_principal_contact("e-e-touch(e0,e0)"), Pose()));
  EXPECT_THROW(contact_plane(a, b, parse_principal_contact("e-e-cross(e0,e0)"), Pose()), Precondition_error);
}
