// proto/wire_pointer.h: domain paths (core/domain_path.h) become the JSON pointers of the fields
// as written. Expected pointers are RFC 6901's, worked out by hand from the descending lists.
#include "proto/wire_pointer.h"

#include <gtest/gtest.h>

#include "core/domain_path.h"
#include "proto/request.h"

namespace dob {
namespace {

TEST(WirePointerTest, CoefficientsCountFromTheWrittenDegree) {
  const WrittenDegrees written{{{"plant.denominator", 2}, {"plant.numerator", 0}}};
  EXPECT_EQ(WirePointer("plant.denominator[s^2]", written), "/plant/denominator/0");  // leading, written first
  EXPECT_EQ(WirePointer("plant.denominator[s^0]", written), "/plant/denominator/2");
  EXPECT_EQ(WirePointer("plant.numerator[s^0]", written), "/plant/numerator/0");
  EXPECT_EQ(WirePointer(CoefficientPath("plant.denominator", 1), written), "/plant/denominator/1");
}

TEST(WirePointerTest, NamesItemsAndMembers) {
  const WrittenDegrees none;
  EXPECT_EQ(WirePointer("dob.order", none), "/dob/order");
  EXPECT_EQ(WirePointer(ItemPath("at_g0", 3), none), "/at_g0/3");
  EXPECT_EQ(WirePointer(ItemPath("margins.g0", 12), none), "/margins/g0/12");
  EXPECT_EQ(WirePointer(MemberPath("parameters", "q1"), none), "/parameters/q1");
  EXPECT_EQ(WirePointer("plant", none), "/plant");
}

// Never a wrong index: a list whose degree is unknown, or a power above it, names the list.
TEST(WirePointerTest, AnUnknownDegreeNamesTheList) {
  const WrittenDegrees written{{{"coefficients", 1}}};
  EXPECT_EQ(WirePointer("coefficients[s^2]", written), "/coefficients");
  EXPECT_EQ(WirePointer("nominal.numerator[s^0]", written), "/nominal/numerator");
}

// "" is the whole document; a pointer (it starts with "/") is already the wire's.
TEST(WirePointerTest, PointersAndTheRootPassThrough) {
  EXPECT_EQ(WirePointer("", {}), "");
  EXPECT_EQ(WirePointer("/plant/numerator/0", {}), "/plant/numerator/0");
}

// RFC 6901 §3: "~" is written "~0" and "/" is written "~1" inside a token.
TEST(WirePointerTest, EscapesTokens) { EXPECT_EQ(WirePointer("a/b.m~n", {}), "/a~1b/m~0n"); }

TEST(WirePointerTest, WireStatusMapsAndPrefixes) {
  const WrittenDegrees written{{{"plant.denominator", 2}}};
  const Status s = WireStatus(InvalidArgument("bad", "plant.denominator[s^2]"), written, "/base");
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(), "bad");
  EXPECT_EQ(s.field(), "/base/plant/denominator/0");
  EXPECT_EQ(WireStatus(InvalidArgument("no field"), written, "/base").field(), "");
}

// A decoded problem's degrees are the written ones: the nominal numerator [2, 4] (2s + 4) is
// degree 1 as written; the controller written as a PID is kd·s^2 + kp·s + ki over s.
TEST(WirePointerTest, WrittenDegreesOfADecodedProblem) {
  StatusOr<GLowerRequest> r = DecodeGLowerRequest(R"({"plant": {"numerator": [[1, 2], 9], "denominator": [1, 8, 20]},
      "nominal": {"numerator": [2, 4], "denominator": [1, 8, 20]}, "controller": {"pid": {"kp": 1, "ki": 2, "kd": 3}}})");
  ASSERT_TRUE(r.ok()) << r.status().message();
  const WrittenDegrees written = WrittenDegreesOf(r->problem);
  ASSERT_NE(written.Of("plant.numerator"), nullptr);
  EXPECT_EQ(*written.Of("plant.numerator"), 1);
  EXPECT_EQ(*written.Of("plant.denominator"), 2);
  EXPECT_EQ(*written.Of("nominal.numerator"), 1);
  EXPECT_EQ(*written.Of("controller.numerator"), 2);
  EXPECT_EQ(written.Of("dob.denominator"), nullptr);
  EXPECT_EQ(WirePointer("plant.numerator[s^1]", written), "/plant/numerator/0");
}

}  // namespace
}  // namespace dob
