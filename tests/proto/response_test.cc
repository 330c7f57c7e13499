// Tests of proto/response.h: the encoded analysis of the paper's interval case carries the
// contract's fields with the paper's closed-form values; problems follow RFC 9457.
#include "proto/response.h"

#include <gtest/gtest.h>
#include <map>

#include "tests/test_files.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "proto/request.h"

namespace dob {
namespace {

using nlohmann::json;

// Reference values, derived independently of the engine (docs/ARCHITECTURE.md §7):
//   inner loop: roots of 2g² − 31g + 9, i.e. (31 ∓ √889)/4;
//   outer loop: the two positive roots of 1647g³ − 35527g² − 96846g + 1620.
const double kInnerLow = (31.0 - std::sqrt(889.0)) / 4.0;
const double kInnerGLower = (31.0 + std::sqrt(889.0)) / 4.0;  // 15.2040257579378
const double kOuterGLowerPaper = 24.0173230361747;

// Bisection on the outer cubic in long double (a sign change is bracketed by the caller).
double OuterCubicRoot(long double lo, long double hi) {
  auto f = [](long double g) { return ((1647.0L * g - 35527.0L) * g - 96846.0L) * g + 1620.0L; };
  const bool rising = f(hi) > 0;
  for (int i = 0; i < 200; ++i) {
    long double mid = (lo + hi) / 2;
    ((f(mid) > 0) == rising ? hi : lo) = mid;
  }
  return static_cast<double>((lo + hi) / 2);
}
const double kOuterLow = OuterCubicRoot(0.0L, 0.1L);       // ≈ 0.0166262597502882
const double kOuterGLower = OuterCubicRoot(20.0L, 30.0L);  // ≈ 24.0173230361747

using testing::ReadExample;

void ExpectRelativelyNear(double actual, double expected, double rel) {
  EXPECT_LE(std::fabs(actual - expected), rel * std::fabs(expected)) << "actual " << actual << " expected " << expected;
}

// Decodes examples/paper-interval.json, analyses it and parses the encoded response.
class PaperIntervalResponse : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    StatusOr<GLowerRequest> request = DecodeGLowerRequest(ReadExample("paper-interval.json"));
    ASSERT_TRUE(request.ok()) << request.status().message();
    AnalysisOptions options;
    options.method = request->options.method;
    StatusOr<AnalysisResult> result = Analyze(request->problem, options);
    ASSERT_TRUE(result.ok()) << result.status().message();
    text_ = new std::string(EncodeAnalysis(*result, WrittenDegreesOf(request->problem)).value());
    pretty_ = new std::string(EncodeAnalysis(*result, WrittenDegreesOf(request->problem), 2).value());
    doc_ = new json(json::parse(*text_));
  }
  static void TearDownTestSuite() {
    delete text_;
    delete pretty_;
    delete doc_;
  }
  static const json& doc() { return *doc_; }

  static std::string* text_;
  static std::string* pretty_;
  static json* doc_;
};
std::string* PaperIntervalResponse::text_ = nullptr;
std::string* PaperIntervalResponse::pretty_ = nullptr;
json* PaperIntervalResponse::doc_ = nullptr;

// The independent reference for the outer loop agrees with the paper's printed value.
TEST(ReferenceValues, OuterCubicRootMatchesDesignTable) {
  ExpectRelativelyNear(kOuterGLower, kOuterGLowerPaper, 1e-14);
  ExpectRelativelyNear(kOuterLow, 0.0166262597502882, 1e-12);
}

// Every field the contract says must be there is there, with the right JSON type.
TEST_F(PaperIntervalResponse, RequiredFieldsPresent) {
  const json& d = doc();
  for (const char* key : {"g_lower", "g_lower_exact", "stable_set", "loops", "exact", "conservative", "require"}) {
    EXPECT_TRUE(d.contains(key)) << key;
  }
  EXPECT_TRUE(d["g_lower"].is_number());
  EXPECT_TRUE(d["stable_set"].is_array());
  EXPECT_TRUE(d["exact"].is_boolean());
  EXPECT_TRUE(d["conservative"].is_boolean());
  EXPECT_EQ(d["require"], json::array({"inner", "outer"}));
  for (const char* loop : {"inner", "outer"}) {
    ASSERT_TRUE(d["loops"].contains(loop)) << loop;
    const json& l = d["loops"][loop];
    for (const char* key : {"g_lower", "g_lower_exact", "stable_set", "structure", "method", "exact", "conservative"}) {
      EXPECT_TRUE(l.contains(key)) << loop << "." << key;
    }
    EXPECT_EQ(l["structure"], "interval") << loop;
    EXPECT_EQ(l["method"], "kharitonov") << loop;
    EXPECT_EQ(l["exact"], true) << loop;
    EXPECT_EQ(l["conservative"], false) << loop;
  }
  EXPECT_EQ(d["exact"], true);
  EXPECT_EQ(d["conservative"], false);
}

// Each parameter names the coefficient it came from by its pointer in the request as written
// (descending): alpha_k multiplies s^k, so alpha2 = [0.2, 8] is /plant/denominator/0.
TEST_F(PaperIntervalResponse, ParameterOriginsArePointersIntoTheRequest) {
  for (const char* loop : {"inner", "outer"}) {
    const json& parameters = doc()["loops"][loop]["parameters"];
    ASSERT_EQ(parameters.size(), 3u) << loop;
    std::map<std::string, std::pair<std::string, json>> by_name;
    for (const json& p : parameters) by_name[p["name"]] = {p["origin"], p["interval"]};
    EXPECT_EQ(by_name["alpha2"], std::make_pair(std::string("/plant/denominator/0"), json::array({"1/5", "8"}))) << loop;
    EXPECT_EQ(by_name["alpha1"], std::make_pair(std::string("/plant/denominator/1"), json::array({"3", "15"}))) << loop;
    EXPECT_EQ(by_name["alpha0"], std::make_pair(std::string("/plant/denominator/2"), json::array({"12", "32"}))) << loop;
  }
}

// Inner loop: g_lower = (31 + √889)/4 (paper: 16 rad/s rounded up).
TEST_F(PaperIntervalResponse, InnerGLowerIsClosedForm) {
  const json& inner = doc()["loops"]["inner"];
  ASSERT_TRUE(inner["g_lower"].is_number());
  ExpectRelativelyNear(inner["g_lower"].get<double>(), kInnerGLower, 1e-12);
  EXPECT_EQ(std::ceil(inner["g_lower"].get<double>()), 16.0);
  EXPECT_EQ(inner["g_lower_exact"]["polynomial"], json::array({2, -31, 9}));
}

// Outer loop: g_lower is the 2nd positive root of 1647g³ − 35527g² − 96846g + 1620 (paper: 25).
TEST_F(PaperIntervalResponse, OuterGLowerIsCubicRoot) {
  const json& outer = doc()["loops"]["outer"];
  ASSERT_TRUE(outer["g_lower"].is_number());
  ExpectRelativelyNear(outer["g_lower"].get<double>(), kOuterGLowerPaper, 1e-12);
  ExpectRelativelyNear(outer["g_lower"].get<double>(), kOuterGLower, 1e-12);
  EXPECT_EQ(std::ceil(outer["g_lower"].get<double>()), 25.0);
  EXPECT_EQ(outer["g_lower_exact"]["polynomial"], json::array({1647, -35527, -96846, 1620}));
}

// The design's g_lower (both loops required) is the outer loop's, with the outer cubic.
TEST_F(PaperIntervalResponse, TopLevelGLowerIsOuter) {
  const json& d = doc();
  ExpectRelativelyNear(d["g_lower"].get<double>(), kOuterGLowerPaper, 1e-12);
  EXPECT_EQ(d["g_lower_exact"]["polynomial"], json::array({1647, -35527, -96846, 1620}));
}

// Parses a decimal string from an isolating interval exactly enough to compare with a double.
long double Decimal(const json& s) {
  EXPECT_TRUE(s.is_string()) << s;
  return s.is_string() ? std::stold(s.get<std::string>()) : 0.0L;
}

// The isolating interval strings bracket the closed-form value.
TEST_F(PaperIntervalResponse, IsolatingIntervalsBracketTheValue) {
  struct Case {
    const json* exact;
    double value;
  } cases[] = {{&doc()["loops"]["inner"]["g_lower_exact"], kInnerGLower},
               {&doc()["loops"]["outer"]["g_lower_exact"], kOuterGLower},
               {&doc()["g_lower_exact"], kOuterGLower}};
  for (const Case& c : cases) {
    const json& iv = (*c.exact)["interval"];
    ASSERT_TRUE(iv.is_array() && iv.size() == 2) << *c.exact;
    const long double lo = Decimal(iv[0]), hi = Decimal(iv[1]);
    EXPECT_LE(lo, c.value) << iv;
    EXPECT_GE(hi, c.value) << iv;
    EXPECT_LT(hi - lo, 1e-6L) << iv;  // an isolating interval, not a loose bound
  }
}

// Stable sets: inner (0, (31−√889)/4) ∪ ((31+√889)/4, ∞); outer likewise with the cubic's roots;
// "to": null stands for +∞.
TEST_F(PaperIntervalResponse, StableSets) {
  const json& inner = doc()["loops"]["inner"]["stable_set"];
  ASSERT_EQ(inner.size(), 2u) << inner;
  EXPECT_EQ(inner[0]["from"].get<double>(), 0.0);
  ExpectRelativelyNear(inner[0]["to"].get<double>(), kInnerLow, 1e-12);
  ExpectRelativelyNear(inner[1]["from"].get<double>(), kInnerGLower, 1e-12);
  EXPECT_TRUE(inner[1]["to"].is_null());

  const json& outer = doc()["loops"]["outer"]["stable_set"];
  ASSERT_EQ(outer.size(), 2u) << outer;
  EXPECT_EQ(outer[0]["from"].get<double>(), 0.0);
  ExpectRelativelyNear(outer[0]["to"].get<double>(), kOuterLow, 1e-12);
  ExpectRelativelyNear(outer[1]["from"].get<double>(), kOuterGLower, 1e-12);
  EXPECT_TRUE(outer[1]["to"].is_null());

  // Intersection over both loops: (0, min of the small roots) ∪ (max of the large roots, ∞).
  const json& top = doc()["stable_set"];
  ASSERT_EQ(top.size(), 2u) << top;
  ExpectRelativelyNear(top[0]["to"].get<double>(), kOuterLow, 1e-12);
  ExpectRelativelyNear(top[1]["from"].get<double>(), kOuterGLower, 1e-12);
  EXPECT_TRUE(top[1]["to"].is_null());
}

// Pretty printing changes layout only.
TEST_F(PaperIntervalResponse, PrettyIsSameDocument) {
  EXPECT_EQ(text_->find('\n'), std::string::npos);
  EXPECT_NE(pretty_->find("\n  "), std::string::npos);
  json a = json::parse(*text_), b = json::parse(*pretty_);
  a.erase("elapsed_ms");
  b.erase("elapsed_ms");
  EXPECT_EQ(a, b);
}

// A problem has the RFC 9457 members, and the pointer of the field.
// The numeric path on the wire: method "numeric" with margins, cross-check and plots.
json NumericDoc() {
  StatusOr<GLowerRequest> request = DecodeGLowerRequest(ReadExample("paper-interval.json"));
  EXPECT_TRUE(request.ok());
  AnalysisOptions options;
  options.method = Method::kNumeric;
  options.margins_g0 = {1, 100};
  options.cross_check = true;
  StatusOr<AnalysisResult> result = Analyze(request->problem, options);
  EXPECT_TRUE(result.ok()) << result.status().message();
  PlotOptions plot_options;
  plot_options.point_budget = 20;
  const PlotData plots = MakePlots(*result, plot_options).value();
  return json::parse(EncodeAnalysis(*result, WrittenDegreesOf(request->problem), -1, &plots).value());
}

TEST(NumericResponseTest, NumericGLowerSaysItIsNumeric) {
  const json d = NumericDoc();
  EXPECT_FALSE(d["exact"].get<bool>());
  EXPECT_TRUE(d["g_lower_exact"].is_null());
  ExpectRelativelyNear(d["g_lower"].get<double>(), kOuterGLower, 1e-8);
  for (const char* loop : {"inner", "outer"}) {
    const json& l = d["loops"][loop];
    EXPECT_EQ(l["method"], "numeric");
    EXPECT_FALSE(l["exact"].get<bool>());
    EXPECT_GT(l["numeric"]["tolerance"].get<double>(), 0);
    EXPECT_GT(l["numeric"]["margin_evaluations"].get<int>(), 0);
    ASSERT_EQ(l["limited_by"].size(), 1u);
    EXPECT_EQ(l["limited_by"][0]["cause"], "crossing");
    EXPECT_GT(l["limited_by"][0]["omega"].get<double>(), 0);
    ASSERT_EQ(l["stable_set"].size(), 2u);
    EXPECT_TRUE(l["stable_set"][1]["to"].is_null());
    // Brent, NLopt and Ipopt, each near the exact bound.
    const json& checks = l["cross_check"]["results"];
    ASSERT_EQ(checks.size(), 3u);
    const double exact = std::string(loop) == "inner" ? kInnerGLower : kOuterGLower;
    for (const json& c : checks) ExpectRelativelyNear(c["g0"].get<double>(), exact, 1e-6);
  }
  ExpectRelativelyNear(d["loops"]["inner"]["stable_set"][0]["to"].get<double>(), kInnerLow, 1e-8);
}

// Margins at g0 = 1 (both loops unstable: ρ < 1, a crossing) and g0 = 100 (the degree-drop caps
// 41/39 and 46/39, docs/ARCHITECTURE.md §3; ω = ∞ is null on the wire).
TEST(NumericResponseTest, MarginsCarryValueCauseAndFrequency) {
  const json d = NumericDoc();
  ASSERT_EQ(d["margins"].size(), 2u);
  EXPECT_TRUE(d["margins_numeric"].get<bool>());
  const json& low = d["margins"][0];
  EXPECT_EQ(low["g0"], 1.0);
  EXPECT_LT(low["inner"].get<double>(), 1);
  EXPECT_EQ(low["causes"]["inner"], "crossing");
  EXPECT_GT(low["frequencies"]["inner"].get<double>(), 0);
  const json& high = d["margins"][1];
  EXPECT_NEAR(high["inner"].get<double>(), 41.0 / 39, 1e-12);
  EXPECT_NEAR(high["outer"].get<double>(), 46.0 / 39, 1e-12);
  EXPECT_EQ(high["causes"]["outer"], "degree_drop");
  EXPECT_TRUE(high["frequencies"]["outer"].is_null());
}

TEST(NumericResponseTest, PlotsAreColumns) {
  const json d = NumericDoc();
  const json& p = d["plots"];
  EXPECT_TRUE(p["numeric"].get<bool>());
  for (const char* kind : {"mikhailov", "z", "margin"}) {
    ASSERT_FALSE(p[kind].empty()) << kind;
    for (const json& c : p[kind]) {
      EXPECT_EQ(c["t"].size(), c["x"].size());
      EXPECT_EQ(c["t"].size(), c["y"].size());
      EXPECT_LE(c["t"].size(), 20u);
      EXPECT_TRUE(c["loop"] == "inner" || c["loop"] == "outer");
    }
  }
  ASSERT_EQ(p["stable_set"]["design"].size(), 2u);
  ExpectRelativelyNear(p["stable_set"]["design"][1][0].get<double>(), kOuterGLower, 1e-8);
  EXPECT_TRUE(p["stable_set"]["design"][1][1].is_null());
}

// The document's shape, for any kind the transport gives (server/problem.h decides the kind).
TEST(ProblemDocumentTest, ShapeOfTheDocument) {
  const ProblemType kind{"invalid-argument", "Invalid request", 400};
  json p = json::parse(EncodeProblemDocument(InvalidArgument("interval minimum 8 exceeds its maximum 1/5",
                                                             "/plant/denominator/0"), kind));
  EXPECT_EQ(p["type"], "urn:dob-robust:problem:invalid-argument");
  EXPECT_EQ(p["title"], "Invalid request");
  EXPECT_EQ(p["status"], 400);
  EXPECT_EQ(p["detail"], "interval minimum 8 exceeds its maximum 1/5");
  EXPECT_EQ(p["pointer"], "/plant/denominator/0");
  EXPECT_FALSE(json::parse(EncodeProblemDocument(InvalidArgument("x"), kind)).contains("pointer"));
  // Invalid UTF-8 echoed from a request still yields a parseable problem.
  EXPECT_TRUE(json::accept(EncodeProblemDocument(InvalidArgument("unknown field \"\xff\xfe\"", "/\xc3"), kind)));
}

// Media types of the two reply shapes.
TEST(ProblemTest, ContentTypes) {
  EXPECT_STREQ(kProblemContentType, "application/problem+json");
  EXPECT_STREQ(kJsonContentType, "application/json");
}

// Encoding refines every endpoint to 1e-32 under the request's deadline (the plots too): one
// that has passed, or a client that went away, is DeadlineExceeded — the handler's 504 — and no
// partial body.
TEST(EncodeAnalysisTest, EncodingKeepsTheDeadline) {
  StatusOr<GLowerRequest> request = DecodeGLowerRequest(ReadExample("paper-interval.json"));
  ASSERT_TRUE(request.ok());
  StatusOr<AnalysisResult> result = Analyze(request->problem, AnalysisOptions{});
  ASSERT_TRUE(result.ok());
  StatusOr<std::string> passed = EncodeAnalysis(*result, WrittenDegreesOf(request->problem), -1, nullptr, Deadline::In(std::chrono::milliseconds(0)));
  EXPECT_EQ(passed.status().code(), StatusCode::kDeadlineExceeded);
  auto flag = std::make_shared<std::atomic<bool>>(true);
  StatusOr<std::string> cancelled =
      EncodeAnalysis(*result, WrittenDegreesOf(request->problem), -1, nullptr, Deadline::At(Deadline::Clock::now() + std::chrono::hours(1), flag));
  EXPECT_EQ(cancelled.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_NE(cancelled.status().message().find("client went away"), std::string::npos);
  EXPECT_EQ(MakePlots(*result, PlotOptions{}, Deadline::In(std::chrono::milliseconds(0))).status().code(),
            StatusCode::kDeadlineExceeded);
  StatusOr<std::string> in_time = EncodeAnalysis(*result, WrittenDegreesOf(request->problem), -1, nullptr, Deadline::In(std::chrono::hours(1)));
  ASSERT_TRUE(in_time.ok());
  EXPECT_EQ(*in_time, EncodeAnalysis(*result, WrittenDegreesOf(request->problem)).value());
}

}  // namespace
}  // namespace dob
