// Tests of proto/family_request.h: the POST /v1/family body decodes exactly (descending wire →
// ascending coefficients, the family layout of core/family.h), and every bad input is a Status
// with the JSON pointer of the offending field.
#include "proto/family_request.h"
#include "proto/wire_pointer.h"

#include <chrono>

#include "tests/deadline_bounds.h"

#include <gtest/gtest.h>

#include <string>

namespace dob {
namespace {

FamilyRequest MustDecodeRequest(const std::string& body) {
  StatusOr<FamilyRequest> r = DecodeFamilyRequest(body);
  EXPECT_TRUE(r.ok()) << r.status().message() << " at " << r.status().field();
  return r.ok() ? r.value() : FamilyRequest{};
}

FamilyProblem MustDecode(const std::string& body) { return MustDecodeRequest(body).problem; }

Status MustFail(const std::string& body, const FamilyDecodeLimits& limits = {}) {
  StatusOr<FamilyRequest> r = DecodeFamilyRequest(body, limits);
  EXPECT_FALSE(r.ok()) << body;
  return r.status();
}

// Variables of the decoded coefficients: 0 = s, 1 = g, 2.. = parameters in their order.
MultiPolynomial Var(int n, int i) { return MultiPolynomial::Variable(n, i); }
MultiPolynomial Const(int n, const Rational& c) { return MultiPolynomial::Constant(n, c); }

TEST(FamilyRequestTest, ReadmeExampleDecodesExactly) {
  FamilyProblem p = MustDecode(R"({"coefficients": ["1", "3 + q1 - q2 + 2*q3", [1, 2], 5],
                                   "parameters": {"q1": [0, 1], "q2": ["1/2", 2], "q3": [-1, 1]},
                                   "free": {"name": "g", "range": [0, null]}})");
  ASSERT_EQ(p.parameters.size(), 4u);
  EXPECT_EQ(p.parameters[0].name, "q1");
  EXPECT_EQ(p.parameters[1].name, "q2");
  EXPECT_EQ(p.parameters[1].lo, MakeRational(1, 2));
  EXPECT_EQ(p.parameters[1].hi, 2);
  EXPECT_EQ(p.parameters[1].origin, "parameters.q2");
  EXPECT_EQ(WirePointer(p.parameters[1].origin, WrittenDegreesOf(p)), "/parameters/q2");
  EXPECT_EQ(p.parameters[2].name, "q3");
  // The interval coefficient multiplies s^1: "c1", from /coefficients/2.
  EXPECT_EQ(p.parameters[3].name, "c1");
  EXPECT_EQ(p.parameters[3].origin, "coefficients[s^1]");
  EXPECT_EQ(WirePointer(p.parameters[3].origin, WrittenDegreesOf(p)), "/coefficients/2");
  EXPECT_EQ(p.parameters[3].lo, 1);
  EXPECT_EQ(p.parameters[3].hi, 2);
  ASSERT_TRUE(p.free.has_value());
  EXPECT_EQ(p.free->name, "g");
  ASSERT_TRUE(p.free->min.has_value());
  EXPECT_EQ(*p.free->min, 0);
  EXPECT_FALSE(p.free->max.has_value());

  const int n = 6;  // s, g, q1, q2, q3, c1
  ASSERT_EQ(p.coefficients.size(), 4u);
  EXPECT_EQ(p.coefficients[0], Const(n, 5));
  EXPECT_EQ(p.coefficients[1], Var(n, 5));
  EXPECT_EQ(p.coefficients[2], Const(n, 3) + Var(n, 2) - Var(n, 3) + Var(n, 4) * Rational(2));
  EXPECT_EQ(p.coefficients[3], Const(n, 1));
}

// "method" and "margin" are optional: "auto" and false unless given.
TEST(FamilyRequestTest, MethodAndMarginDefaultsAndValues) {
  FamilyRequest plain = MustDecodeRequest(R"({"coefficients": [1, 1]})");
  EXPECT_EQ(plain.method, Method::kAuto);
  EXPECT_FALSE(plain.margin);
  FamilyRequest numeric = MustDecodeRequest(R"({"coefficients": [1, 1], "method": "numeric", "margin": true})");
  EXPECT_EQ(numeric.method, Method::kNumeric);
  EXPECT_TRUE(numeric.margin);
  EXPECT_EQ(numeric.problem.coefficients.size(), 2u);
  FamilyRequest explicit_auto = MustDecodeRequest(R"({"coefficients": [1, 1], "method": "auto", "margin": false})");
  EXPECT_EQ(explicit_auto.method, Method::kAuto);
  EXPECT_FALSE(explicit_auto.margin);
}

TEST(FamilyRequestTest, NumbersAreExactAndTheFreeParameterIsVariableOne) {
  FamilyProblem p = MustDecode(R"({"coefficients": [0.2, "g^2 - 1e-2*g", "1/3"], "free": {"name": "g"}})");
  const int n = 2;
  ASSERT_EQ(p.coefficients.size(), 3u);
  EXPECT_EQ(p.coefficients[2], Const(n, MakeRational(1, 5)));
  EXPECT_EQ(p.coefficients[1], Var(n, 1) * Var(n, 1) - Var(n, 1) * MakeRational(1, 100));
  EXPECT_EQ(p.coefficients[0], Const(n, MakeRational(1, 3)));
  ASSERT_TRUE(p.free.has_value());
  EXPECT_FALSE(p.free->min.has_value());  // "range" omitted: the whole line
  EXPECT_FALSE(p.free->max.has_value());
}

// An interval coefficient's name never clashes: "c1" is taken, so it becomes "c1_".
TEST(FamilyRequestTest, AnonymousNamesAvoidUserNames) {
  FamilyProblem p = MustDecode(R"({"coefficients": [1, [1, 2], "c1"], "parameters": {"c1": [1, 2]},
                                   "free": {"name": "c1_", "range": [null, 1]}})");
  ASSERT_EQ(p.parameters.size(), 2u);
  EXPECT_EQ(p.parameters[0].name, "c1");
  EXPECT_EQ(p.parameters[1].name, "c1__");
  ASSERT_TRUE(p.free->max.has_value());
  EXPECT_EQ(*p.free->max, 1);
}

struct BadBody {
  const char* name;
  const char* body;
  StatusCode code;
  const char* pointer;
  const char* detail;  // a part of the message
};

TEST(FamilyRequestTest, BadInputNamesTheField) {
  const BadBody cases[] = {
      {"not an object", R"([1, 2])", StatusCode::kInvalidArgument, "", "JSON object"},
      {"unknown top-level field", R"({"coefficients": [1, 1], "margins": {"g0": [1]}})", StatusCode::kInvalidArgument,
       "/margins", "unknown field \"margins\""},
      {"unknown method", R"({"coefficients": [1, 1], "method": "edge"})", StatusCode::kInvalidArgument, "/method",
       "allowed: \"auto\", \"numeric\""},
      {"method not a string", R"({"coefficients": [1, 1], "method": 1})", StatusCode::kInvalidArgument, "/method",
       "allowed: \"auto\", \"numeric\""},
      {"margin not a boolean", R"({"coefficients": [1, 1], "margin": "yes"})", StatusCode::kInvalidArgument,
       "/margin", "true or false"},
      {"margin as an object", R"({"coefficients": [1, 1], "margin": {"g0": [1]}})", StatusCode::kInvalidArgument,
       "/margin", "true or false"},
      {"missing coefficients", R"({"parameters": {}})", StatusCode::kInvalidArgument, "/coefficients", "missing"},
      {"coefficients not an array", R"({"coefficients": "1"})", StatusCode::kInvalidArgument, "/coefficients",
       "array"},
      {"empty coefficients", R"({"coefficients": []})", StatusCode::kInvalidArgument, "/coefficients", "empty"},
      {"unknown name in an expression", R"({"coefficients": [1, "q1 + q4", 1], "parameters": {"q1": [0, 1]}})",
       StatusCode::kInvalidArgument, "/coefficients/1", "unknown name \"q4\""},
      {"free name used without free", R"({"coefficients": [1, "g", 1]})", StatusCode::kInvalidArgument,
       "/coefficients/1", "unknown name \"g\""},
      {"an interval coefficient's name is not referable", R"({"coefficients": [1, [1, 2], "c1"]})",
       StatusCode::kInvalidArgument, "/coefficients/2", "unknown name \"c1\""},
      {"malformed expression", R"({"coefficients": [1, "2q1"], "parameters": {"q1": [0, 1]}})",
       StatusCode::kInvalidArgument, "/coefficients/1", "implicit multiplication"},
      {"parameter interval min > max", R"({"coefficients": [1, "q1"], "parameters": {"q1": [2, 1]}})",
       StatusCode::kInvalidArgument, "/parameters/q1", "exceeds"},
      {"coefficient interval min > max", R"({"coefficients": [1, [3, "1/2"]]})", StatusCode::kInvalidArgument,
       "/coefficients/1", "exceeds"},
      {"interval with three entries", R"({"coefficients": [1, [1, 2, 3]]})", StatusCode::kInvalidArgument,
       "/coefficients/1", "exactly two"},
      {"interval entry not numeric", R"({"coefficients": [1, [1, "q1"]]})", StatusCode::kInvalidArgument,
       "/coefficients/1/1", "q1"},
      {"parameter not an interval", R"({"coefficients": [1, "q1"], "parameters": {"q1": 1}})",
       StatusCode::kInvalidArgument, "/parameters/q1", "interval"},
      {"parameters not an object", R"({"coefficients": [1, 1], "parameters": [[0, 1]]})",
       StatusCode::kInvalidArgument, "/parameters", "object"},
      {"parameter name not an identifier", R"({"coefficients": [1, 1], "parameters": {"1q": [0, 1]}})",
       StatusCode::kInvalidArgument, "/parameters/1q", "not a name"},
      {"free name clashes with a parameter", R"({"coefficients": [1, "q1"], "parameters": {"q1": [0, 1]},
                                               "free": {"name": "q1"}})",
       StatusCode::kInvalidArgument, "/free/name", "box parameter"},
      {"free not an object", R"({"coefficients": [1, 1], "free": "g"})", StatusCode::kInvalidArgument, "/free",
       "object"},
      {"free without a name", R"({"coefficients": [1, 1], "free": {"range": [0, 1]}})",
       StatusCode::kInvalidArgument, "/free/name", "missing"},
      {"free name not a string", R"({"coefficients": [1, 1], "free": {"name": 7}})", StatusCode::kInvalidArgument,
       "/free/name", "string"},
      {"unknown field in free", R"({"coefficients": [1, 1], "free": {"name": "g", "box": [0, 1]}})",
       StatusCode::kInvalidArgument, "/free/box", "unknown field \"box\""},
      {"free range min > max", R"({"coefficients": [1, "g"], "free": {"name": "g", "range": [2, 1]}})",
       StatusCode::kInvalidArgument, "/free/range", "exceeds"},
      {"free range with one entry", R"({"coefficients": [1, "g"], "free": {"name": "g", "range": [2]}})",
       StatusCode::kInvalidArgument, "/free/range", "null"},
      {"free range entry not numeric", R"({"coefficients": [1, "g"], "free": {"name": "g", "range": ["x", 1]}})",
       StatusCode::kInvalidArgument, "/free/range/0", "x"},
      {"boolean coefficient", R"({"coefficients": [true, 1]})", StatusCode::kInvalidArgument, "/coefficients/0",
       "got boolean"},
      {"null coefficient", R"({"coefficients": [1, null]})", StatusCode::kInvalidArgument, "/coefficients/1",
       "got null"},
      {"object coefficient", R"({"coefficients": [1, {"q": 1}]})", StatusCode::kInvalidArgument, "/coefficients/1",
       "got object"},
      {"number exponent above the cap", R"({"coefficients": [1, 1e999]})", StatusCode::kLimitExceeded,
       "/coefficients/1", "exponent"},
  };
  for (const BadBody& c : cases) {
    Status s = MustFail(c.body);
    EXPECT_EQ(s.code(), c.code) << c.name << ": " << s.message();
    EXPECT_EQ(s.field(), c.pointer) << c.name << ": " << s.message();
    EXPECT_NE(s.message().find(c.detail), std::string::npos) << c.name << ": " << s.message();
  }
}

// Limits are checked before the work they bound: the degree (41 coefficients is degree 40,
// 42 is over), the number of parameters (named + interval coefficients), the expression text.
TEST(FamilyRequestTest, LimitsAreCheckedEarly) {
  std::string ok = R"({"coefficients": [1)", over = ok;
  for (int i = 0; i < 40; ++i) ok += ", 1";
  over = ok + ", 1]}";
  ok += "]}";
  EXPECT_TRUE(DecodeFamilyRequest(ok).ok());
  Status degree = MustFail(over);
  EXPECT_EQ(degree.code(), StatusCode::kLimitExceeded);
  EXPECT_EQ(degree.field(), "/coefficients");

  std::string parameters = R"({"coefficients": [1, [0, 1], [0, 1]], "parameters": {)";
  for (int j = 0; j < 11; ++j) parameters += std::string(j ? ", " : "") + "\"q" + std::to_string(j) + "\": [0, 1]";
  parameters += "}}";  // 11 named + 2 interval coefficients = 13 > 12
  Status many = MustFail(parameters);
  EXPECT_EQ(many.code(), StatusCode::kLimitExceeded);
  EXPECT_EQ(many.field(), "/parameters");

  FamilyDecodeLimits small;
  small.decode.number.max_length = 10;
  Status text = MustFail(R"({"coefficients": [1, "1 + 2 + 3 + 4 + 5"]})", small);
  EXPECT_EQ(text.code(), StatusCode::kLimitExceeded);
  EXPECT_EQ(text.field(), "/coefficients/1");

  Status power = MustFail(R"({"coefficients": [1, "(q + 1)^65"], "parameters": {"q": [0, 1]}})");
  EXPECT_EQ(power.code(), StatusCode::kLimitExceeded);
  EXPECT_EQ(power.field(), "/coefficients/1");
}

// The expressions of one request share one work budget (ExpressionLimits::max_work), so forty
// costly coefficients cannot add up to seconds of expansion before the deadline starts.
// (q1+q2+q3)^3 costs 46 units (polynomial/expression_test.cc): one fits in 60, two do not.
TEST(FamilyRequestTest, ExpressionsShareOneWorkBudget) {
  FamilyDecodeLimits tight;
  tight.expression.max_work = 60;
  const std::string params = R"("parameters": {"q1": [0, 1], "q2": [0, 1], "q3": [0, 1]})";
  EXPECT_TRUE(DecodeFamilyRequest(R"({"coefficients": [1, "(q1+q2+q3)^3", 1], )" + params + "}", tight).ok());
  Status shared = MustFail(R"({"coefficients": [1, "(q1+q2+q3)^3", "(q1+q2+q3)^3"], )" + params + "}", tight);
  EXPECT_EQ(shared.code(), StatusCode::kLimitExceeded);
  EXPECT_EQ(shared.field(), "/coefficients/2");
  EXPECT_NE(shared.message().find("work limit of 60 units shared with earlier expressions (46 spent before this one)"),
            std::string::npos)
      << shared.message();
}

// Decoding looks at the deadline between coefficients and inside each expansion: six
// (q0+…+q4+1)^13 (8,568 terms each, most of the default work budget: a third of a second or more)
// stop within the slack of a 20 ms deadline; a passed one stops before parsing.
TEST(FamilyRequestTest, DecodingKeepsTheDeadline) {
  std::string coefficients = "1";
  for (int k = 0; k < 6; ++k) coefficients += ", \"(q0+q1+q2+q3+q4+1)^13\"";
  const std::string body = R"({"coefficients": [)" + coefficients +
                           R"(], "parameters": {"q0": [0, 1], "q1": [0, 1], "q2": [0, 1], "q3": [0, 1], "q4": [0, 1]}})";
  ASSERT_TRUE(DecodeFamilyRequest(body).ok());
  const auto start = std::chrono::steady_clock::now();
  StatusOr<FamilyRequest> cut = DecodeFamilyRequest(body, {}, Deadline::In(std::chrono::milliseconds(20)));
  EXPECT_EQ(cut.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_EQ(cut.status().field(), "");  // a deadline is no fault of the coefficient it fell in
  EXPECT_LT(testing::MillisecondsSince(start), 20.0 + static_cast<double>(testing::kDeadlineSlack.count()));
  EXPECT_EQ(DecodeFamilyRequest(body, {}, Deadline::In(std::chrono::milliseconds(0))).status().code(),
            StatusCode::kDeadlineExceeded);
}

}  // namespace
}  // namespace dob
