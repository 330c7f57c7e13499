// Tests of proto/request.h: the v1 request decodes exactly, from descending wire order to the
// ascending core types, with the documented defaults.
#include "proto/request.h"
#include "proto/wire_pointer.h"

#include <atomic>
#include <chrono>
#include <memory>

#include <gtest/gtest.h>

#include <tuple>

#include "tests/test_files.h"

#include <fstream>
#include <sstream>
#include <string>

namespace dob {
namespace {

using testing::ReadExample;

GLowerRequest MustDecode(const std::string& body) {
  StatusOr<GLowerRequest> r = DecodeGLowerRequest(body);
  EXPECT_TRUE(r.ok()) << r.status().message() << " at " << r.status().field();
  return r.ok() ? r.value() : GLowerRequest{};
}

Rational Q(long p, long q = 1) { return MakeRational(p, q); }

Polynomial Ascending(std::vector<Rational> c) { return Polynomial(std::move(c)); }

// A request body with the paper's plant and nominal model and the given controller/extra fields.
std::string Body(const std::string& controller, const std::string& extra = "") {
  return R"({"plant": {"numerator": [1, 9], "denominator": [[0.2, 8], [3, 15], [12, 32]]},
             "nominal": {"numerator": [1, 9], "denominator": [1, 8, 20]},
             "controller": )" +
         controller + extra + "}";
}

const char* kPid = R"({"pid": {"kp": 10, "ki": 30, "kd": 0.5}})";

// The paper example (eq. 3.1/3.2): descending wire lists become ascending exact coefficients.
TEST(RequestTest, PaperExampleDecodesExactly) {
  GLowerRequest r = MustDecode(ReadExample("paper-interval.json"));
  const DobProblem& p = r.problem;

  // N = s + 9, exact.
  ASSERT_EQ(p.plant.numerator.degree(), 1);
  EXPECT_EQ(p.plant.numerator.ascending[0].lo, Q(9));
  EXPECT_TRUE(p.plant.numerator.ascending[0].is_exact());
  EXPECT_EQ(p.plant.numerator.ascending[1].lo, Q(1));

  // D = [0.2, 8] s^2 + [3, 15] s + [12, 32]; 0.2 is exactly 1/5.
  ASSERT_EQ(p.plant.denominator.degree(), 2);
  EXPECT_EQ(p.plant.denominator.ascending[0].lo, Q(12));
  EXPECT_EQ(p.plant.denominator.ascending[0].hi, Q(32));
  EXPECT_EQ(p.plant.denominator.ascending[1].lo, Q(3));
  EXPECT_EQ(p.plant.denominator.ascending[1].hi, Q(15));
  EXPECT_EQ(p.plant.denominator.ascending[2].lo, Q(1, 5));
  EXPECT_EQ(p.plant.denominator.ascending[2].hi, Q(8));
  EXPECT_FALSE(p.plant.denominator.ascending[2].is_exact());

  // Gn = (s + 9)/(s^2 + 8s + 20).
  EXPECT_EQ(p.nominal.numerator, Ascending({Q(9), Q(1)}));
  EXPECT_EQ(p.nominal.denominator, Ascending({Q(20), Q(8), Q(1)}));

  // C = 10 + 30/s + 0.5 s = (0.5 s^2 + 10 s + 30)/s.
  EXPECT_EQ(p.controller.numerator, Ascending({Q(30), Q(10), Q(1, 2)}));
  EXPECT_EQ(p.controller.denominator, Ascending({Q(0), Q(1)}));

  EXPECT_EQ(p.dob.order, 1);
  EXPECT_EQ(r.options.method, Method::kAuto);
  EXPECT_EQ(p.require, (std::vector<Loop>{Loop::kInner, Loop::kOuter}));
}

// 0.2 as a number is exactly 1/5 — not the nearest double 0.200000000000000011102...
TEST(RequestTest, DecimalIsExactNotDouble) {
  GLowerRequest r = MustDecode(Body(kPid));
  const Rational& a2 = r.problem.plant.denominator.ascending[2].lo;
  EXPECT_EQ(a2, Q(1, 5));
  EXPECT_NE(a2, Rational(0.2));  // mpq from the double 0.2 is 3602879701896397/18014398509481984
}

// Numbers, fractions and decimal strings all decode to the value written.
TEST(RequestTest, StringCoefficients) {
  GLowerRequest r = MustDecode(R"({"plant": {"numerator": ["1/5", "-3e-2"], "denominator": ["0.2", "1.5E+3", [" 1/3 ", "2/3"]]},
      "nominal": {"numerator": [1, 9], "denominator": [1, 8, 20]}, "controller": {"pid": {"kp": "7/2"}}})");
  const DobProblem& p = r.problem;
  EXPECT_EQ(p.plant.numerator.ascending[1].lo, Q(1, 5));
  EXPECT_EQ(p.plant.numerator.ascending[0].lo, Q(-3, 100));
  EXPECT_EQ(p.plant.denominator.ascending[2].lo, Q(1, 5));
  EXPECT_EQ(p.plant.denominator.ascending[1].lo, Q(1500));
  EXPECT_EQ(p.plant.denominator.ascending[0].lo, Q(1, 3));
  EXPECT_EQ(p.plant.denominator.ascending[0].hi, Q(2, 3));
  // kp only: C = 7/2 with denominator 1.
  EXPECT_EQ(p.controller.numerator, Ascending({Q(7, 2)}));
  EXPECT_EQ(p.controller.denominator, Ascending({Q(1)}));
}

// A PID with ki = 0 is a PD in lowest terms: C = kp + kd s over 1, not (kd s^2 + kp s)/s.
TEST(RequestTest, PidWithoutIntegralIsPd) {
  GLowerRequest r = MustDecode(Body(R"({"pid": {"kp": 10, "ki": 0, "kd": 0.5}})"));
  EXPECT_EQ(r.problem.controller.numerator, Ascending({Q(10), Q(1, 2)}));
  EXPECT_EQ(r.problem.controller.denominator, Ascending({Q(1)}));

  // The same with ki omitted (missing gains are 0).
  r = MustDecode(Body(R"({"pid": {"kp": 10, "kd": 0.5}})"));
  EXPECT_EQ(r.problem.controller.numerator, Ascending({Q(10), Q(1, 2)}));
  EXPECT_EQ(r.problem.controller.denominator, Ascending({Q(1)}));
}

// A transfer-function controller keeps its numerator/denominator, converted to ascending.
TEST(RequestTest, TransferFunctionController) {
  GLowerRequest r = MustDecode(Body(R"({"numerator": [2, 0.5], "denominator": [1, 0]})"));
  EXPECT_EQ(r.problem.controller.numerator, Ascending({Q(1, 2), Q(2)}));
  EXPECT_EQ(r.problem.controller.denominator, Ascending({Q(0), Q(1)}));
}

// Method names decode to their enumerators; absent means auto.
TEST(RequestTest, MethodDecoding) {
  EXPECT_EQ(MustDecode(Body(kPid)).options.method, Method::kAuto);
  EXPECT_EQ(MustDecode(Body(kPid, R"(, "method": "auto")")).options.method, Method::kAuto);
  EXPECT_EQ(MustDecode(Body(kPid, R"(, "method": "kharitonov")")).options.method, Method::kKharitonov);
  EXPECT_EQ(MustDecode(Body(kPid, R"(, "method": "edge")")).options.method, Method::kEdge);
  StatusOr<GLowerRequest> bad = DecodeGLowerRequest(Body(kPid, R"(, "method": "Kharitonov")"));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().field(), "/method");
  bad = DecodeGLowerRequest(Body(kPid, R"(, "method": 1)"));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().field(), "/method");
}

// require decodes to the listed loops in order; absent means both (eq. 3.25).
TEST(RequestTest, NumericPathFields) {
  EXPECT_EQ(MustDecode(Body(kPid, R"(, "method": "numeric")")).options.method, Method::kNumeric);
  GLowerRequest r = MustDecode(Body(kPid, R"(, "margins": {"g0": [1, "0.5", 100]}, "cross_check": true, "plots": true)"));
  EXPECT_EQ(r.options.margins_g0, (std::vector<Rational>{1, Q(1, 2), 100}));
  EXPECT_TRUE(r.options.cross_check);
  ASSERT_TRUE(r.plots.has_value());
  EXPECT_EQ(*r.plots, 160);  // the default point budget
  EXPECT_EQ(MustDecode(Body(kPid, R"(, "plots": {"points": 50})")).plots, std::optional<int>(50));
  EXPECT_EQ(MustDecode(Body(kPid, R"(, "plots": {})")).plots, std::optional<int>(160));
  EXPECT_FALSE(MustDecode(Body(kPid, R"(, "plots": false)")).plots.has_value());
  EXPECT_FALSE(MustDecode(Body(kPid)).options.cross_check);
  EXPECT_TRUE(MustDecode(Body(kPid)).options.margins_g0.empty());
}

TEST(RequestTest, NumericPathFieldErrorsPointAtTheField) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"(, "margins": [1, 2])", "/margins"},
      {R"(, "margins": {})", "/margins/g0"},              // missing: the pointer of the field wanted
      {R"(, "margins": {"g0": [1], "at": 2})", "/margins/at"},  // unknown: the pointer of the field
      {R"(, "margins": {"g0": "1"})", "/margins/g0"},
      {R"(, "cross_check": 1)", "/cross_check"},
      {R"(, "plots": "yes")", "/plots"},
      {R"(, "plots": {"points": 4})", "/plots/points"},
      {R"(, "plots": {"points": 2001})", "/plots/points"},
      {R"(, "plots": {"points": 10.5})", "/plots/points"},
      {R"(, "plots": {"budget": 10})", "/plots/budget"},
  };
  for (const auto& [extra, pointer] : cases) {
    StatusOr<GLowerRequest> r = DecodeGLowerRequest(Body(kPid, extra));
    ASSERT_FALSE(r.ok()) << extra;
    EXPECT_EQ(r.status().field(), pointer) << extra << ": " << r.status().message();
    EXPECT_FALSE(r.status().message().empty());
  }
}

// What the bandwidths mean — each > 0, at most 100 — is checked once, by Analyze
// (AnalysisOptions::Validate); the decoder reads them as they are and the refusal still names the
// field: by domain path, which proto/wire_pointer.h maps to the pointer.
TEST(RequestTest, BandwidthMeaningIsAnalyzesWithTheField) {
  std::string many = R"(, "margins": {"g0": [1)";
  for (int i = 0; i < 100; ++i) many += ", 1";
  const std::vector<std::tuple<std::string, StatusCode, std::string, std::string>> cases = {
      {R"(, "margins": {"g0": [0]})", StatusCode::kInvalidArgument, "margins.g0[0]", "/margins/g0/0"},
      {R"(, "margins": {"g0": [1, -2]})", StatusCode::kInvalidArgument, "margins.g0[1]", "/margins/g0/1"},
      {R"(, "at_g0": [3, 0])", StatusCode::kInvalidArgument, "at_g0[1]", "/at_g0/1"},
      {many + "]}", StatusCode::kLimitExceeded, "margins.g0", "/margins/g0"},
  };
  for (const auto& [extra, code, path, pointer] : cases) {
    const GLowerRequest r = MustDecode(Body(kPid, extra));
    const Status s = Analyze(r.problem, r.options).status();
    EXPECT_EQ(s.code(), code) << extra << ": " << s.message();
    EXPECT_EQ(s.field(), path) << extra << ": " << s.message();
    EXPECT_EQ(WireStatus(s, WrittenDegreesOf(r.problem)).field(), pointer) << extra;
  }
}

TEST(RequestTest, RequireDecoding) {
  EXPECT_EQ(MustDecode(Body(kPid)).problem.require, (std::vector<Loop>{Loop::kInner, Loop::kOuter}));
  EXPECT_EQ(MustDecode(Body(kPid, R"(, "require": ["outer"])")).problem.require, (std::vector<Loop>{Loop::kOuter}));
  EXPECT_EQ(MustDecode(Body(kPid, R"(, "require": ["outer", "inner"])")).problem.require,
            (std::vector<Loop>{Loop::kOuter, Loop::kInner}));
  for (const char* bad : {R"([])", R"(["outer", "outer"])", R"(["closed"])", R"("outer")", R"([1])"}) {
    StatusOr<GLowerRequest> r = DecodeGLowerRequest(Body(kPid, std::string(R"(, "require": )") + bad));
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument) << bad;
    EXPECT_EQ(r.status().field().rfind("/require", 0), 0u) << bad << " → " << r.status().field();
  }
}

// Without "dob" the order is 1; "dob": {} is the same; an explicit order is kept.
TEST(RequestTest, DobOrderDefaultsAndValues) {
  EXPECT_EQ(MustDecode(Body(kPid)).problem.dob.order, 1);
  EXPECT_EQ(MustDecode(Body(kPid, R"(, "dob": {})")).problem.dob.order, 1);
  EXPECT_EQ(MustDecode(Body(kPid, R"(, "dob": {"order": 3})")).problem.dob.order, 3);
}

// The decoder leaves whole-problem checks to Analyze(): a coprimality violation still decodes.
// A zero controller denominator is refused with its own words, the written-degree rule's (core).
TEST(RequestTest, ZeroControllerDenominator) {
  StatusOr<GLowerRequest> r = DecodeGLowerRequest(R"({"plant": {"numerator": [1, 9], "denominator": [1, 8, 20]},
      "nominal": {"numerator": [1, 9], "denominator": [1, 8, 20]}, "controller": {"numerator": [1], "denominator": [0, 0]}})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().field(), "/controller/denominator");
  EXPECT_NE(r.status().message().find("C(s) would be undefined"), std::string::npos) << r.status().message();
}

TEST(RequestTest, SemanticChecksAreLeftToAnalyze) {
  StatusOr<GLowerRequest> r = DecodeGLowerRequest(R"({"plant": {"numerator": [1, 2], "denominator": [1, 3, 2]},
      "nominal": {"numerator": [1, 2], "denominator": [1, 3, 2]}, "controller": {"pid": {"kp": 1}}})");
  EXPECT_TRUE(r.ok()) << r.status().message();
}

// The number limits of DecodeLimits apply to coefficients, with the coefficient's pointer.
TEST(RequestTest, NumberLimitsApply) {
  DecodeLimits limits;
  limits.number.max_length = 8;
  StatusOr<GLowerRequest> r = DecodeGLowerRequest(R"({"plant": {"numerator": ["1.23456789", 9], "denominator": [1, 8, 20]},
      "nominal": {"numerator": [1, 9], "denominator": [1, 8, 20]}, "controller": {"pid": {"kp": 1}}})",
                                                   limits);  // 10 characters > 8
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kLimitExceeded);
  EXPECT_EQ(r.status().field(), "/plant/numerator/0");
}

// The parsed-tree overload gives the same answer as the text overload.
TEST(RequestTest, TreeOverload) {
  StatusOr<JsonNode> root = ParseJson(ReadExample("paper-interval.json"));
  ASSERT_TRUE(root.ok());
  StatusOr<GLowerRequest> r = DecodeGLowerRequest(*root);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->problem.nominal.denominator, Ascending({Q(20), Q(8), Q(1)}));
}

// Decoding looks at the request's deadline: one already passed (or a client that went away) is
// DeadlineExceeded, not a request.
TEST(RequestTest, DecodingKeepsTheDeadline) {
  const std::string body = ReadExample("paper-interval.json");
  StatusOr<GLowerRequest> passed = DecodeGLowerRequest(body, {}, Deadline::In(std::chrono::milliseconds(0)));
  EXPECT_EQ(passed.status().code(), StatusCode::kDeadlineExceeded);
  auto flag = std::make_shared<std::atomic<bool>>(true);
  StatusOr<GLowerRequest> cancelled =
      DecodeGLowerRequest(body, {}, Deadline::At(Deadline::Clock::now() + std::chrono::hours(1), flag));
  EXPECT_EQ(cancelled.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_NE(cancelled.status().message().find("client went away"), std::string::npos);
  EXPECT_TRUE(DecodeGLowerRequest(body, {}, Deadline::In(std::chrono::hours(1))).ok());
}

}  // namespace
}  // namespace dob
