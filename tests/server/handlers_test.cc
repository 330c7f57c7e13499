// Tests of server/handlers.h without sockets: every bad input is a 4xx problem naming the
// offending field; the paper's cases give the documented answers.
#include "server/handlers.h"

#include <gtest/gtest.h>

#include "tests/deadline_bounds.h"
#include "tests/test_files.h"

#include <atomic>
#include <chrono>
#include <memory>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "bad_requests.h"
#include "server/config_flags.h"

namespace dob {
namespace {

using testing::BadCase;
using testing::Json;

// Inner-loop g_lower of the paper case, (31 + √889)/4 (docs/ARCHITECTURE.md §7).
const double kInnerGLower = (31.0 + std::sqrt(889.0)) / 4.0;

using testing::ReadExample;

// Posts a bad case to the handler and checks status, media type, pointer and detail.
void ExpectProblem(const BadCase& c) {
  HttpReply reply = HandleGLower(c.body, ServiceConfig{});
  EXPECT_EQ(testing::MismatchWithCase(c, reply.status, reply.content_type, reply.body), "")
      << c.name << "\n  reply " << reply.status << ": " << reply.body.substr(0, 400);
}

// --- bad input: each a 4xx problem with the offending field's pointer ---

// Malformed JSON is 400; the detail gives the byte offset (the body has no field to point at).
TEST(HandleGLowerBadInput, MalformedJson) { ExpectProblem(testing::MalformedJson()); }
// A plant given as a string is 400 at /plant.
TEST(HandleGLowerBadInput, PlantIsString) { ExpectProblem(testing::PlantIsString()); }
// A numerator given as an object is 400 at /plant/numerator.
TEST(HandleGLowerBadInput, NumeratorIsObject) { ExpectProblem(testing::NumeratorIsObject()); }
// An unknown top-level field is named in the detail and the pointer.
TEST(HandleGLowerBadInput, UnknownTopLevelField) { ExpectProblem(testing::UnknownTopLevelField()); }
// An unknown field inside "plant" is named with its nested pointer.
TEST(HandleGLowerBadInput, UnknownNestedField) { ExpectProblem(testing::UnknownNestedField()); }
// An unknown PID gain is named with its pointer.
TEST(HandleGLowerBadInput, UnknownPidGain) { ExpectProblem(testing::UnknownPidGain()); }
// A missing plant is 400 at /plant.
TEST(HandleGLowerBadInput, MissingPlant) { ExpectProblem(testing::MissingPlant()); }
// A missing nominal model is 400 at /nominal.
TEST(HandleGLowerBadInput, MissingNominal) { ExpectProblem(testing::MissingNominal()); }
// A missing controller is 400 at /controller.
TEST(HandleGLowerBadInput, MissingController) { ExpectProblem(testing::MissingController()); }
// An empty coefficient list is 400 at that list.
TEST(HandleGLowerBadInput, EmptyCoefficientList) { ExpectProblem(testing::EmptyCoefficientList()); }
// "abc" as a coefficient is 400 at that coefficient, quoting it.
TEST(HandleGLowerBadInput, NonNumericString) { ExpectProblem(testing::NonNumericString()); }
// An interval [8, 0.2] is 400 at that coefficient.
TEST(HandleGLowerBadInput, IntervalMinAboveMax) { ExpectProblem(testing::IntervalMinAboveMax()); }
// A one-entry interval is 400 at that coefficient.
TEST(HandleGLowerBadInput, IntervalWithOneEntry) { ExpectProblem(testing::IntervalWithOneEntry()); }
// A three-entry interval is 400 at that coefficient.
TEST(HandleGLowerBadInput, IntervalWithThreeEntries) { ExpectProblem(testing::IntervalWithThreeEntries()); }
// "1e999" as a string exceeds the exponent cap: 422 at that coefficient.
TEST(HandleGLowerBadInput, ExponentBeyondCapString) { ExpectProblem(testing::ExponentBeyondCapString()); }
// 1e999 as a JSON number is the same limit violation, at the same pointer.
TEST(HandleGLowerBadInput, ExponentBeyondCapNumber) { ExpectProblem(testing::ExponentBeyondCapNumber()); }
// A nominal denominator [0, 1, 8, 20] is 400 at its leading coefficient.
TEST(HandleGLowerBadInput, NominalDenominatorLeadingZero) { ExpectProblem(testing::NominalDenominatorLeadingZero()); }
// A nominal numerator [0, 1, 9] is 400 at its leading coefficient.
TEST(HandleGLowerBadInput, NominalNumeratorLeadingZero) { ExpectProblem(testing::NominalNumeratorLeadingZero()); }
// A controller denominator [0] is 400 at /controller/denominator.
TEST(HandleGLowerBadInput, ControllerDenominatorZero) { ExpectProblem(testing::ControllerDenominatorZero()); }
// A degree-45 plant denominator exceeds the degree limit of 40: 422 pointing into /plant.
TEST(HandleGLowerBadInput, DegreeAboveLimit) { ExpectProblem(testing::DegreeAboveLimit()); }
// A body of 1 MiB + 1 byte is 413.
TEST(HandleGLowerBadInput, BodyTooLarge) { ExpectProblem(testing::BodyTooLarge()); }
// DOb order 0 is 400 at /dob/order.
TEST(HandleGLowerBadInput, DobOrderZero) { ExpectProblem(testing::DobOrder(0)); }
// DOb order -1 is 400 at /dob/order.
TEST(HandleGLowerBadInput, DobOrderNegative) { ExpectProblem(testing::DobOrder(-1)); }
// DOb order 1.5 is 400 at /dob/order.
TEST(HandleGLowerBadInput, DobOrderFraction) { ExpectProblem(testing::DobOrder(1.5)); }
// DOb order "1" (a string) is 400 at /dob/order.
TEST(HandleGLowerBadInput, DobOrderString) { ExpectProblem(testing::DobOrder("1")); }
// An interval in the nominal model is 400 at that coefficient.
TEST(HandleGLowerBadInput, IntervalInNominal) { ExpectProblem(testing::IntervalInNominal()); }
// Nn = s + 2, Dn = (s + 1)(s + 2) share a factor: 400 at /nominal.
TEST(HandleGLowerBadInput, NominalCommonFactor) { ExpectProblem(testing::NominalCommonFactor()); }
// 13 interval coefficients exceed the default limit of 12: 422 at /plant.
TEST(HandleGLowerBadInput, TooManyParameters) { ExpectProblem(testing::TooManyParameters()); }
// require ["inner", "middle"] is 400 at /require/1.
TEST(HandleGLowerBadInput, RequireUnknownLoop) { ExpectProblem(testing::RequireUnknownLoop()); }
// method "bogus" is 400 at /method, quoting it.
TEST(HandleGLowerBadInput, MethodBogus) { ExpectProblem(testing::MethodBogus()); }

// --- further bad input (handler only) ---

BadCase Case(std::string name, std::string body, int status, std::string pointer, std::string detail_word) {
  return {std::move(name), std::move(body), status, std::move(pointer), false, std::move(detail_word)};
}

// A body that is JSON but not an object is 400 (the whole document is the offending value).
TEST(HandleGLowerBadInput, TopLevelNotObject) { ExpectProblem(Case("top-level array", "[1, 2]", 400, "", "object")); }
// An unknown field whose name holds "/" gets an RFC 6901-escaped pointer.
TEST(HandleGLowerBadInput, UnknownFieldPointerIsEscaped) {
  ExpectProblem(Case("field a/b", testing::PaperWith([](Json& j) { j["a/b"] = 1; }), 400, "/a~1b", "a/b"));
}
// A duplicate key is 400 with its pointer, never "last one wins".
TEST(HandleGLowerBadInput, DuplicateKey) {
  std::string body = testing::kPaperRequest;
  body.insert(body.rfind('}'), R"(, "method": "kharitonov")");
  ExpectProblem(Case("duplicate method", body, 400, "/method", "duplicate"));
}
// The paper's request with `count` unknown top-level fields "x0", "x1", … and then `extra`.
std::string PaperWithManyKeys(int count, const std::string& extra) {
  std::string body = testing::kPaperRequest;
  std::string keys;
  for (int i = 0; i < count; ++i) keys += ",\"x" + std::to_string(i) + "\":0";
  body.insert(body.rfind('}'), keys + extra);
  return body;
}

// An 80,000-key body (under 1 MiB) is refused 400 within 100 ms (the issue's bound, 10× under
// the sanitizers; the quadratic duplicate check took 13 s): at the first unknown field, or at
// the duplicate when a key repeats at the end.
TEST(HandleGLowerBadInput, EightyThousandKeysAreRefusedFast) {
  for (const std::string& extra : {std::string(), std::string(",\"x41234\":1")}) {
    const std::string body = PaperWithManyKeys(80000, extra);
    ASSERT_LT(body.size(), ServiceConfig{}.decode.json.max_bytes);
    const auto start = std::chrono::steady_clock::now();
    const HttpReply reply = HandleGLower(body, ServiceConfig{});
    const double ms = testing::MillisecondsSince(start);
    EXPECT_EQ(reply.status, 400) << reply.body.substr(0, 300);
    const Json problem = Json::parse(reply.body, nullptr, false);
    EXPECT_EQ(problem.value("pointer", ""), extra.empty() ? "/x0" : "/x41234") << reply.body.substr(0, 300);
    EXPECT_LT(ms, 100.0 * testing::kSlowdown);
  }
}

// A request whose deadline has passed, or whose client went away, is 504 before any work:
// decoding looks at the deadline too.
TEST(HandleGLowerDeadline, PassedOrCancelledDeadlineIs504) {
  const std::string body = ReadExample("paper-interval.json");
  HttpReply passed = HandleGLower(body, ServiceConfig{}, Deadline::In(std::chrono::milliseconds(0)));
  EXPECT_EQ(passed.status, 504);
  EXPECT_NE(passed.body.find("decoding"), std::string::npos) << passed.body;
  auto flag = std::make_shared<std::atomic<bool>>(true);
  HttpReply cancelled = HandleGLower(body, ServiceConfig{}, Deadline::At(Deadline::Clock::now() + std::chrono::hours(1), flag));
  EXPECT_EQ(cancelled.status, 504);
  EXPECT_NE(cancelled.body.find("client went away"), std::string::npos) << cancelled.body;
}

// Invalid UTF-8 in a key is 400 and the problem is still valid JSON.
TEST(HandleGLowerBadInput, InvalidUtf8) {
  ExpectProblem(Case("invalid UTF-8", "{\"\xff\xfe\": 1}", 400, "", "byte"));
}
// A controller with both "pid" and a transfer function is ambiguous: 400 at /controller.
TEST(HandleGLowerBadInput, ControllerBothForms) {
  ExpectProblem(Case("pid and numerator", testing::PaperWith([](Json& j) { j["controller"]["numerator"] = Json::array({1}); }), 400,
                     "/controller", "pid"));
}
// An interval PID gain is 400 at that gain (the controller is designed, not uncertain).
TEST(HandleGLowerBadInput, IntervalPidGain) {
  ExpectProblem(Case("interval kp", testing::PaperWith([](Json& j) { j["controller"]["pid"]["kp"] = Json::array({9, 11}); }), 400,
                     "/controller/pid/kp", "interval"));
}
// A PID with every gain zero is C = 0: 400 at /controller.
TEST(HandleGLowerBadInput, ZeroController) {
  ExpectProblem(Case("zero PID", testing::PaperWith([](Json& j) { j["controller"]["pid"] = {{"kp", 0}, {"ki", 0}}; }), 400,
                     "/controller", "zero"));
}
// A DOb order above the limit of 6 is 400 at /dob/order.
TEST(HandleGLowerBadInput, DobOrderAboveLimit) {
  ExpectProblem(Case("DOb order 7", testing::PaperWith([](Json& j) { j["dob"]["order"] = 7; }), 400, "/dob/order", "order"));
}
// An exactly zero plant leading coefficient is 400 at that coefficient.
TEST(HandleGLowerBadInput, PlantDenominatorLeadingZero) {
  ExpectProblem(Case("plant leading [0, 0]",
                     testing::PaperWith([](Json& j) { j["plant"]["denominator"][0] = Json::array({0, 0}); }), 400,
                     "/plant/denominator/0", "leading"));
}
// A string that is too long for a number is 422 at that coefficient.
TEST(HandleGLowerBadInput, NumberTextTooLong) {
  ExpectProblem(Case("20001-character number",
                     testing::PaperWith([](Json& j) { j["plant"]["numerator"][0] = "1" + std::string(20000, '0'); }), 422,
                     "/plant/numerator/0", "10000"));
}
// An empty require list is 400 at /require.
TEST(HandleGLowerBadInput, EmptyRequire) {
  ExpectProblem(Case("require []", testing::PaperWith([](Json& j) { j["require"] = Json::array(); }), 400, "/require",
                     "loop"));
}

// The shared list holds every case above (so the HTTP test covers them all too).
TEST(HandleGLowerBadInput, SharedListIsComplete) { EXPECT_EQ(testing::AllBadCases().size(), 30u); }

// --- good input ---

Json MustAnswer(const std::string& body, const ServiceConfig& config = {}) {
  HttpReply reply = HandleGLower(body, config);
  EXPECT_EQ(reply.status, 200) << reply.body.substr(0, 400);
  EXPECT_EQ(reply.content_type, "application/json");
  Json j = Json::parse(reply.body, nullptr, false);
  EXPECT_TRUE(j.is_object()) << reply.body.substr(0, 400);
  return j;
}

void ExpectRelativelyNear(const Json& actual, double expected, double rel) {
  ASSERT_TRUE(actual.is_number()) << actual;
  EXPECT_LE(std::fabs(actual.get<double>() - expected), rel * expected) << actual << " vs " << expected;
}

// The paper's interval case: 200 with g_lower 24.0173230361747 (outer) and inner (31+√889)/4.
TEST(HandleGLowerGood, PaperIntervalCase) {
  Json j = MustAnswer(ReadExample("paper-interval.json"));
  ExpectRelativelyNear(j["g_lower"], testing::kPaperOuterGLower, 1e-12);
  ExpectRelativelyNear(j["loops"]["outer"]["g_lower"], testing::kPaperOuterGLower, 1e-12);
  ExpectRelativelyNear(j["loops"]["inner"]["g_lower"], kInnerGLower, 1e-12);
  EXPECT_EQ(j["exact"], true);
  EXPECT_EQ(j["conservative"], false);
}

// The same request with "method": "kharitonov" gives the same exact answer (interval family).
TEST(HandleGLowerGood, PaperIntervalCaseKharitonov) {
  Json j = MustAnswer(testing::PaperWith([](Json& r) { r["method"] = "kharitonov"; }));
  ExpectRelativelyNear(j["g_lower"], testing::kPaperOuterGLower, 1e-12);
  EXPECT_EQ(j["conservative"], false);
}

// "pretty" indents the same document.
TEST(HandleGLowerGood, Pretty) {
  HttpReply reply = HandleGLower(testing::kPaperRequest, ServiceConfig{}, /*pretty=*/true);
  EXPECT_EQ(reply.status, 200);
  EXPECT_NE(reply.body.find("\n  \""), std::string::npos);
}

// The affine example asks for "edge", which is not available yet: 422 "not supported" at /method.
// The affine example (uncertain numerator) through the Edge theorem: docs/ARCHITECTURE.md §7 gives the
// outer bound as the only positive root of 397842g⁴ − 47612693g³ − 2923512497g² − 10987626990g
// − 9301059900 = 165.181709412870 (the paper prints 166) and the inner as 58.5942147996668.
TEST(HandleGLowerGood, AffineEdgeAnswersThePaper) {
  Json j = MustAnswer(ReadExample("paper-affine.json"));
  EXPECT_NEAR(j["g_lower"].get<double>(), 165.181709412870, 1e-9);
  EXPECT_NEAR(j["loops"]["inner"]["g_lower"].get<double>(), 58.5942147996668, 1e-9);
  EXPECT_EQ(j["loops"]["outer"]["method"], "edge");
  EXPECT_EQ(j["loops"]["outer"]["structure"], "affine");
  EXPECT_EQ(j["exact"], true);
  EXPECT_EQ(j["conservative"], false);
  EXPECT_EQ(j["g_lower_exact"]["polynomial"],
            Json::parse("[397842, -47612693, -2923512497, -10987626990, -9301059900]"));
}

// Kharitonov on the hull of the affine family: 200, conservative, and no finite g_lower
// (docs/ARCHITECTURE.md §7: at the (+,−) Kharitonov vertex a₂a₁ < a₃a₀ as g0 → ∞).
TEST(HandleGLowerGood, AffineKharitonovIsConservativeWithoutBound) {
  Json request = Json::parse(ReadExample("paper-affine.json"));
  request["method"] = "kharitonov";
  Json j = MustAnswer(request.dump());
  EXPECT_EQ(j["conservative"], true);
  EXPECT_TRUE(j["g_lower"].is_null()) << j["g_lower"];
  EXPECT_EQ(j["loops"]["inner"]["structure"], "affine");
  EXPECT_EQ(j["loops"]["outer"]["structure"], "affine");
  EXPECT_EQ(j["loops"]["outer"]["conservative"], true);
  // No unbounded interval in the design's set.
  for (const auto& iv : j["stable_set"]) EXPECT_FALSE(iv["to"].is_null()) << iv;
}

// A leading plant coefficient whose range reaches 0 is an answer, not an error: the inner loop's
// leading coefficient is that of D (Qd − Qn = s), so the degree drops and the inner loop has no
// bound; with both loops required the design has none either.
TEST(HandleGLowerGood, DegreeDropIsAnAnswer) {
  Json j = MustAnswer(testing::PaperWith([](Json& r) { r["plant"]["denominator"][0] = Json::array({0, 8}); }));
  EXPECT_TRUE(j["loops"]["inner"]["g_lower"].is_null()) << j["loops"]["inner"];
  EXPECT_TRUE(j["g_lower"].is_null());
}

// "require": ["outer"] makes the design's g_lower the outer loop's alone (still 24.0173…).
TEST(HandleGLowerGood, RequireOuterOnly) {
  Json j = MustAnswer(testing::PaperWith([](Json& r) { r["require"] = Json::array({"outer"}); }));
  EXPECT_EQ(j["require"], Json::array({"outer"}));
  ExpectRelativelyNear(j["g_lower"], testing::kPaperOuterGLower, 1e-12);
}

// "require": ["inner"] makes it the inner loop's, (31 + √889)/4.
TEST(HandleGLowerGood, RequireInnerOnly) {
  Json j = MustAnswer(testing::PaperWith([](Json& r) { r["require"] = Json::array({"inner"}); }));
  ExpectRelativelyNear(j["g_lower"], kInnerGLower, 1e-12);
  EXPECT_EQ(j["g_lower_exact"]["polynomial"], Json::array({2, -31, 9}));
}

// Exact strings give the same answer as numbers: "1/5" for 0.2.
TEST(HandleGLowerGood, FractionStringsSameAnswer) {
  Json j = MustAnswer(testing::PaperWith([](Json& r) { r["plant"]["denominator"][0] = Json::array({"1/5", "8"}); }));
  ExpectRelativelyNear(j["g_lower"], testing::kPaperOuterGLower, 1e-12);
}

// The configured degree limit is enforced: the paper case needs degree 5 (bound of deg P_o).
TEST(HandleGLowerGood, ConfiguredDegreeLimit) {
  ServiceConfig tight;
  tight.analysis.limits.max_degree = 4;
  HttpReply reply = HandleGLower(testing::kPaperRequest, tight);
  EXPECT_EQ(reply.status, 422) << reply.body;
  // The first of the largest parts (degree 2; the controller's numerator ties) is named in words
  // and by pointer.
  const Json problem = Json::parse(reply.body);
  EXPECT_EQ(problem["pointer"], "/plant/denominator");
  EXPECT_NE(problem["detail"].get<std::string>().find("the largest contribution: the plant's denominator, degree 2"),
            std::string::npos)
      << problem["detail"];
  ServiceConfig enough;
  enough.analysis.limits.max_degree = 5;
  EXPECT_EQ(HandleGLower(testing::kPaperRequest, enough).status, 200);
}

// The configured body limit is enforced with 413.
TEST(HandleGLowerGood, ConfiguredBodyLimit) {
  ServiceConfig config;
  config.decode.json.max_bytes = 64;
  HttpReply reply = HandleGLower(testing::kPaperRequest, config);
  EXPECT_EQ(reply.status, 413);
  EXPECT_EQ(reply.content_type, "application/problem+json");
}

// GET /healthz answers 200 {"status": "ok"}.
TEST(HandlersTest, Health) {
  HttpReply reply = HandleHealth();
  EXPECT_EQ(reply.status, 200);
  EXPECT_EQ(reply.content_type, "application/json");
  EXPECT_EQ(Json::parse(reply.body)["status"], "ok");
}

// ProblemReply uses the problem media type and the given status.
TEST(HandlersTest, ProblemReply) {
  HttpReply reply = ProblemReply(InvalidArgument("no route GET /x", ""), 404);
  EXPECT_EQ(reply.status, 404);
  EXPECT_EQ(reply.content_type, "application/problem+json");
  EXPECT_EQ(Json::parse(reply.body)["status"], 404);
  EXPECT_EQ(ProblemReply(Unsupported("x")).status, 422);
}

// The CLI exit table: 0 answer, 2 invalid/unsupported, 3 limit/deadline, 1 internal.
TEST(HandlersTest, ExitCodeFor) {
  EXPECT_EQ(ExitCodeFor(Status::Ok()), 0);
  EXPECT_EQ(ExitCodeFor(InvalidArgument("x")), 2);
  EXPECT_EQ(ExitCodeFor(Unsupported("x")), 2);
  EXPECT_EQ(ExitCodeFor(LimitExceeded("x")), 3);
  EXPECT_EQ(ExitCodeFor(Status(StatusCode::kDeadlineExceeded, "x")), 3);
  EXPECT_EQ(ExitCodeFor(InternalError("x")), 1);
}

// Defaults validate; nonsense limits do not.
TEST(HandlersTest, ServiceConfigValidate) {
  EXPECT_TRUE(ServiceConfig{}.Validate().ok());
  ServiceConfig c;
  c.decode.json.max_bytes = 10;
  EXPECT_FALSE(c.Validate().ok());
  c = ServiceConfig{};
  c.time_limit = std::chrono::milliseconds(0);
  EXPECT_FALSE(c.Validate().ok());
}

// Limit flags are consumed in both spellings; other arguments stay in order.
TEST(ConfigFlagsTest, ConsumesLimitFlags) {
  std::vector<std::string> args = {"--pretty", "--max-degree", "12", "request.json", "--max-parameters=3",
                                   "--max-body-bytes=4096", "--deadline-ms", "250"};
  ServiceConfig config;
  ASSERT_TRUE(ApplyLimitFlags(args, config).ok());
  EXPECT_EQ(args, (std::vector<std::string>{"--pretty", "request.json"}));
  EXPECT_EQ(config.analysis.limits.max_degree, 12);
  EXPECT_EQ(config.analysis.limits.max_parameters, 3);
  EXPECT_EQ(config.decode.json.max_bytes, 4096u);
  EXPECT_EQ(config.time_limit, std::chrono::milliseconds(250));
}

// A bad flag value is InvalidArgument naming the flag.
TEST(ConfigFlagsTest, RejectsBadValues) {
  for (std::vector<std::string> args : {std::vector<std::string>{"--max-degree", "abc"},
                                        std::vector<std::string>{"--max-degree=0"},
                                        std::vector<std::string>{"--max-degree"},
                                        std::vector<std::string>{"--max-parameters=12x"}}) {
    ServiceConfig config;
    Status s = ApplyLimitFlags(args, config);
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << args[0];
    EXPECT_NE(s.message().find("--max-"), std::string::npos) << s.message();
  }
}

// The environment sets defaults; a flag wins over it.
TEST(ConfigFlagsTest, EnvironmentThenFlags) {
  ASSERT_EQ(setenv("DOB_MAX_DEGREE", "7", 1), 0);
  std::vector<std::string> none;
  ServiceConfig a;
  Status sa = ApplyLimitFlags(none, a);
  std::vector<std::string> flag = {"--max-degree=9"};
  ServiceConfig b;
  Status sb = ApplyLimitFlags(flag, b);
  unsetenv("DOB_MAX_DEGREE");
  ASSERT_TRUE(sa.ok()) << sa.message();
  ASSERT_TRUE(sb.ok()) << sb.message();
  EXPECT_EQ(a.analysis.limits.max_degree, 7);
  EXPECT_EQ(b.analysis.limits.max_degree, 9);
}

}  // namespace
}  // namespace dob
