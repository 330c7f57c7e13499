// Bad requests shared by handlers_test.cc (one TEST each) and http_test.cc (all of them over a
// socket, each followed by a good request). Each case is the paper request (docs/api.md) with
// one thing broken, and the reply the contract asks for: a 4xx status and the pointer of the
// offending field.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dob::testing {

using Json = nlohmann::ordered_json;

// The paper's interval case (eq. 3.1/3.2, PID 10/30/0.5, first-order DOb).
inline const char* kPaperRequest = R"({
  "plant":      {"numerator": [1, 9], "denominator": [[0.2, 8], [3, 15], [12, 32]]},
  "nominal":    {"numerator": [1, 9], "denominator": [1, 8, 20]},
  "controller": {"pid": {"kp": 10, "ki": 30, "kd": 0.5}},
  "dob":        {"order": 1},
  "method":     "auto"
})";

// Outer-loop g_lower of the paper case: 2nd positive root of 1647g³ − 35527g² − 96846g + 1620.
inline constexpr double kPaperOuterGLower = 24.0173230361747;

// The paper request with one edit applied.
inline std::string PaperWith(const std::function<void(Json&)>& edit) {
  Json j = Json::parse(kPaperRequest);
  edit(j);
  return j.dump();
}

struct BadCase {
  std::string name;
  std::string body;
  int status;                   // expected HTTP status
  std::string pointer;          // expected "pointer"; empty: the whole document (no pointer member)
  bool pointer_is_prefix = false;  // accept any pointer below `pointer`
  std::string detail_contains;  // a word the detail must contain (case-sensitive); may be empty
};

inline BadCase MalformedJson() {
  return {"malformed JSON", R"({"plant": {"numerator": [1, 9,]}})", 400, "", false, "byte"};
}
inline BadCase PlantIsString() {
  return {"plant is a string", PaperWith([](Json& j) { j["plant"] = "(s+9)/(s^2+8s+20)"; }), 400, "/plant", false, "object"};
}
inline BadCase NumeratorIsObject() {
  return {"numerator is an object", PaperWith([](Json& j) { j["plant"]["numerator"] = Json{{"s", 1}}; }), 400,
          "/plant/numerator", false, "array"};
}
inline BadCase UnknownTopLevelField() {
  return {"unknown top-level field", PaperWith([](Json& j) { j["gain"] = 2; }), 400, "/gain", false, "gain"};
}
inline BadCase UnknownNestedField() {
  return {"unknown nested field", PaperWith([](Json& j) { j["plant"]["delay"] = 0.1; }), 400, "/plant/delay", false,
          "delay"};
}
inline BadCase UnknownPidGain() {
  return {"unknown PID gain", PaperWith([](Json& j) { j["controller"]["pid"]["kx"] = 1; }), 400, "/controller/pid/kx",
          false, "kx"};
}
inline BadCase MissingPlant() {
  return {"missing plant", PaperWith([](Json& j) { j.erase("plant"); }), 400, "/plant", false, "plant"};
}
inline BadCase MissingNominal() {
  return {"missing nominal", PaperWith([](Json& j) { j.erase("nominal"); }), 400, "/nominal", false, "nominal"};
}
inline BadCase MissingController() {
  return {"missing controller", PaperWith([](Json& j) { j.erase("controller"); }), 400, "/controller", false,
          "controller"};
}
inline BadCase EmptyCoefficientList() {
  return {"empty coefficient list", PaperWith([](Json& j) { j["plant"]["numerator"] = Json::array(); }), 400,
          "/plant/numerator", false, "empty"};
}
inline BadCase NonNumericString() {
  return {"non-numeric string", PaperWith([](Json& j) { j["plant"]["denominator"][1] = "abc"; }), 400,
          "/plant/denominator/1", false, "abc"};
}
inline BadCase IntervalMinAboveMax() {
  return {"interval min > max", PaperWith([](Json& j) { j["plant"]["denominator"][0] = Json::array({8, 0.2}); }), 400,
          "/plant/denominator/0", false, "max"};
}
inline BadCase IntervalWithOneEntry() {
  return {"interval with 1 entry", PaperWith([](Json& j) { j["plant"]["denominator"][1] = Json::array({3}); }), 400,
          "/plant/denominator/1", false, "two"};
}
inline BadCase IntervalWithThreeEntries() {
  return {"interval with 3 entries", PaperWith([](Json& j) { j["plant"]["denominator"][1] = Json::array({3, 9, 15}); }),
          400, "/plant/denominator/1", false, "two"};
}
inline BadCase ExponentBeyondCapString() {
  return {"exponent beyond the cap (string)", PaperWith([](Json& j) { j["plant"]["denominator"][2] = "1e999"; }), 422,
          "/plant/denominator/2", false, "exponent"};
}
// The same number written as a JSON number: the cap, not the double range, must decide.
inline BadCase ExponentBeyondCapNumber() {
  return {"exponent beyond the cap (number)",
          R"({"plant": {"numerator": [1, 9], "denominator": [[0.2, 8], [3, 15], 1e999]},
              "nominal": {"numerator": [1, 9], "denominator": [1, 8, 20]},
              "controller": {"pid": {"kp": 10, "ki": 30, "kd": 0.5}}})",
          422, "/plant/denominator/2", false, "exponent"};
}
inline BadCase NominalDenominatorLeadingZero() {
  return {"nominal denominator with zero leading coefficient",
          PaperWith([](Json& j) { j["nominal"]["denominator"] = Json::array({0, 1, 8, 20}); }), 400,
          "/nominal/denominator/0", false, "leading"};
}
inline BadCase NominalNumeratorLeadingZero() {
  return {"nominal numerator with zero leading coefficient",
          PaperWith([](Json& j) { j["nominal"]["numerator"] = Json::array({0, 1, 9}); }), 400, "/nominal/numerator/0",
          false, "leading"};
}
inline BadCase ControllerDenominatorZero() {
  return {"controller denominator [0]",
          PaperWith([](Json& j) { j["controller"] = Json{{"numerator", {1, 2}}, {"denominator", {0}}}; }), 400,
          "/controller/denominator", false, "zero"};
}
// A degree-45 plant denominator gives characteristic polynomials of degree 47 > 40: the plant
// denominator is what made it too large.
inline BadCase DegreeAboveLimit() {
  return {"characteristic degree above the limit", PaperWith([](Json& j) {
            Json den = Json::array();
            for (int k = 0; k <= 45; ++k) den.push_back(k == 0 || k == 45 ? 1 : 0);
            j["plant"]["denominator"] = den;
          }),
          422, "/plant", true, "degree"};
}
// A valid request padded with blanks to 1 MiB + 1 byte (the default limit is 1 MiB).
inline BadCase BodyTooLarge() {
  std::string body = kPaperRequest;
  body.resize((1u << 20) + 1, ' ');
  return {"body above the size limit", body, 413, "", false, "limit"};
}
inline BadCase DobOrder(const Json& order) {
  return {"DOb order " + order.dump(), PaperWith([&](Json& j) { j["dob"]["order"] = order; }), 400, "/dob/order", false,
          "order"};
}
inline BadCase IntervalInNominal() {
  return {"interval inside the nominal model",
          PaperWith([](Json& j) { j["nominal"]["denominator"][1] = Json::array({7, 9}); }), 400,
          "/nominal/denominator/1", false, "interval"};
}
// Nn = s + 2 and Dn = s² + 3s + 2 = (s + 1)(s + 2) share s + 2.
inline BadCase NominalCommonFactor() {
  return {"nominal model with a common factor", PaperWith([](Json& j) {
            j["nominal"]["numerator"] = Json::array({1, 2});
            j["nominal"]["denominator"] = Json::array({1, 3, 2});
          }),
          400, "/nominal", false, "factor"};
}
// 13 interval coefficients with the default limit of 12.
inline BadCase TooManyParameters() {
  return {"13 uncertain parameters", PaperWith([](Json& j) {
            Json den = Json::array();
            for (int k = 0; k < 13; ++k) den.push_back(Json::array({1, 2}));
            j["plant"]["denominator"] = den;
          }),
          422, "/plant", false, "12"};
}
inline BadCase RequireUnknownLoop() {
  return {"require with an unknown loop", PaperWith([](Json& j) { j["require"] = Json::array({"inner", "middle"}); }), 400,
          "/require/1", false, "outer"};
}
inline BadCase MethodBogus() {
  return {"method bogus", PaperWith([](Json& j) { j["method"] = "bogus"; }), 400, "/method", false, "bogus"};
}

inline std::vector<BadCase> AllBadCases() {
  return {MalformedJson(),
          PlantIsString(),
          NumeratorIsObject(),
          UnknownTopLevelField(),
          UnknownNestedField(),
          UnknownPidGain(),
          MissingPlant(),
          MissingNominal(),
          MissingController(),
          EmptyCoefficientList(),
          NonNumericString(),
          IntervalMinAboveMax(),
          IntervalWithOneEntry(),
          IntervalWithThreeEntries(),
          ExponentBeyondCapString(),
          ExponentBeyondCapNumber(),
          NominalDenominatorLeadingZero(),
          NominalNumeratorLeadingZero(),
          ControllerDenominatorZero(),
          DegreeAboveLimit(),
          BodyTooLarge(),
          DobOrder(0),
          DobOrder(-1),
          DobOrder(1.5),
          DobOrder("1"),
          IntervalInNominal(),
          NominalCommonFactor(),
          TooManyParameters(),
          RequireUnknownLoop(),
          MethodBogus()};
}

// Checks a problem reply against a case; returns "" when it matches, else what differs.
inline std::string MismatchWithCase(const BadCase& c, int status, const std::string& content_type, const std::string& body) {
  std::string why;
  if (status != c.status) why += "status " + std::to_string(status) + " (want " + std::to_string(c.status) + "); ";
  if (content_type.rfind("application/problem+json", 0) != 0) why += "content type \"" + content_type + "\"; ";
  Json p = Json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (!p.is_object()) return why + "body is not a JSON object: " + body.substr(0, 200);
  for (const char* key : {"type", "title", "detail"}) {
    if (!p.contains(key) || !p[key].is_string() || p[key].get<std::string>().empty()) why += std::string("no ") + key + "; ";
  }
  if (!p.contains("status") || p["status"] != status) why += "problem status differs from HTTP status; ";
  const std::string pointer = p.contains("pointer") && p["pointer"].is_string() ? p["pointer"].get<std::string>() : "";
  if (p.contains("pointer") && !p["pointer"].is_string()) why += "pointer is not a string; ";
  const bool pointer_ok = c.pointer_is_prefix ? !pointer.empty() && pointer.rfind(c.pointer, 0) == 0 : pointer == c.pointer;
  if (!pointer_ok) {
    why += "pointer \"" + pointer + "\" (want " + (c.pointer_is_prefix ? "under " : "") + "\"" + c.pointer + "\"); ";
  }
  const std::string detail = p.contains("detail") && p["detail"].is_string() ? p["detail"].get<std::string>() : "";
  // Human-readable: a sentence, not a library's exception tag.
  if (detail.size() < 15 || detail.find(' ') == std::string::npos) why += "detail too terse: \"" + detail + "\"; ";
  if (detail.find("json.exception") != std::string::npos) why += "detail leaks a library exception tag: \"" + detail + "\"; ";
  if (!c.detail_contains.empty() && detail.find(c.detail_contains) == std::string::npos) {
    why += "detail \"" + detail + "\" lacks \"" + c.detail_contains + "\"; ";
  }
  return why;
}

}  // namespace dob::testing
