// Tests of server/static_handler.h without sockets, and of the OpenAPI document against the code:
// - the dashboard is one self-contained page (no external resource), small, with the ids the
//   headless test reads, and the paper examples inlined at build time;
// - proto/schema/openapi.json describes exactly the routes server/src/http_server.cc registers, its
//   request schemas name exactly the fields the decoders accept (the OnlyKnownMembers lists in
//   proto/src/request.cc and proto/src/family_request.cc, and the decoders' own verdicts), the examples
//   validate against them, and real handler answers (paper cases with plots, margins, at_g0,
//   cross-checks, numeric and conservative results, families, problems) validate against the
//   response schemas — strictly: a field the encoder writes that the document does not declare
//   fails here, so the document cannot fall behind proto/src/response.cc.
// The JSON Schema subset checked (validator below): $ref, type, enum, const, properties,
// required, additionalProperties, propertyNames, items, prefixItems, minItems, maxItems,
// uniqueItems, minimum, maximum, pattern, oneOf, anyOf.
#include "server/static_handler.h"
#include "server/http_routes.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cctype>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "server/batch_handler.h"
#include "server/family_handler.h"
#include "server/handlers.h"
#include "server/operations.h"
#include "server/sweep_handler.h"
#include "tests/test_files.h"

namespace dob {
namespace {

using json = nlohmann::json;
using testing::ReadExample;

std::string ReadSource(const std::string& path) {
  std::ifstream in(std::string(DOB_SOURCE_DIR) + "/" + path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const json& Doc() {
  static const json doc = json::parse(HandleOpenApi().body);
  return doc;
}

// --- a minimal JSON Schema (2020-12) validator over the subset the document uses ---

class Validator {
 public:
  // strict: an object schema with "properties" rejects undeclared keys unless it has an
  // "additionalProperties" schema (the document itself leaves response objects open).
  Validator(const json& root, bool strict) : root_(root), strict_(strict) {}

  std::vector<std::string> Check(const json& schema, const json& v, const std::string& at = "") const {
    std::vector<std::string> errors;
    Validate(schema, v, at, errors);
    return errors;
  }

  const json& Resolve(const json& schema) const {
    if (schema.is_object() && schema.contains("$ref")) {
      const std::string ref = schema["$ref"];
      EXPECT_EQ(ref.rfind("#/", 0), 0u) << ref;
      return Resolve(root_.at(json::json_pointer(ref.substr(1))));
    }
    return schema;
  }

 private:
  static bool HasType(const json& v, const std::string& type) {
    if (type == "null") return v.is_null();
    if (type == "boolean") return v.is_boolean();
    if (type == "string") return v.is_string();
    if (type == "array") return v.is_array();
    if (type == "object") return v.is_object();
    if (type == "number") return v.is_number();
    if (type == "integer") return v.is_number_integer() || (v.is_number_float() && v.get<double>() == static_cast<double>(static_cast<long long>(v.get<double>())));
    ADD_FAILURE() << "unknown type " << type;
    return false;
  }

  void Validate(const json& s0, const json& v, const std::string& at, std::vector<std::string>& errors) const {
    if (s0.is_boolean()) {
      if (!s0.get<bool>()) errors.push_back(at + ": not allowed");
      return;
    }
    const json& s = Resolve(s0);
    if (s.contains("type")) {
      const json types = s["type"].is_array() ? s["type"] : json::array({s["type"]});
      bool ok = false;
      for (const auto& t : types) ok = ok || HasType(v, t.get<std::string>());
      if (!ok) {
        errors.push_back(at + ": " + v.dump().substr(0, 80) + " is not of type " + s["type"].dump());
        return;
      }
    }
    if (s.contains("const") && v != s["const"]) errors.push_back(at + ": is not " + s["const"].dump());
    if (s.contains("enum")) {
      bool found = false;
      for (const auto& e : s["enum"]) found = found || e == v;
      if (!found) errors.push_back(at + ": " + v.dump() + " is not one of " + s["enum"].dump());
    }
    if (v.is_number()) {
      if (s.contains("minimum") && v.get<double>() < s["minimum"].get<double>()) errors.push_back(at + ": below minimum");
      if (s.contains("maximum") && v.get<double>() > s["maximum"].get<double>()) errors.push_back(at + ": above maximum");
    }
    if (v.is_string() && s.contains("pattern") && !std::regex_search(v.get<std::string>(), std::regex(s["pattern"].get<std::string>()))) {
      errors.push_back(at + ": does not match " + s["pattern"].get<std::string>());
    }
    if (v.is_object()) ValidateObject(s, v, at, errors);
    if (v.is_array()) ValidateArray(s, v, at, errors);
    for (const char* key : {"oneOf", "anyOf"}) {
      if (!s.contains(key)) continue;
      int matches = 0;
      std::vector<std::string> why;
      for (const auto& branch : s[key]) {
        std::vector<std::string> e;
        Validate(branch, v, at, e);
        if (e.empty()) ++matches;
        else why.push_back(e.front());
      }
      if (std::string(key) == "oneOf" ? matches != 1 : matches < 1) {
        errors.push_back(at + ": " + std::to_string(matches) + " branches of " + key + " match" +
                         (why.empty() ? "" : " (e.g. " + why.front() + ")"));
      }
    }
  }

  void ValidateObject(const json& s, const json& v, const std::string& at, std::vector<std::string>& errors) const {
    if (s.contains("required")) {
      for (const auto& k : s["required"]) {
        if (!v.contains(k.get<std::string>())) errors.push_back(at + ": missing required " + k.get<std::string>());
      }
    }
    const json& props = s.contains("properties") ? s["properties"] : json::object();
    for (const auto& [k, item] : v.items()) {
      const std::string here = at + "/" + k;
      if (s.contains("propertyNames")) Validate(s["propertyNames"], json(k), here, errors);
      if (props.contains(k)) {
        Validate(props[k], item, here, errors);
      } else if (s.contains("additionalProperties")) {
        Validate(s["additionalProperties"], item, here, errors);
      } else if (strict_ && s.contains("properties")) {
        errors.push_back(here + ": not declared in the schema");
      }
    }
  }

  void ValidateArray(const json& s, const json& v, const std::string& at, std::vector<std::string>& errors) const {
    if (s.contains("minItems") && v.size() < s["minItems"].get<std::size_t>()) errors.push_back(at + ": too few items");
    if (s.contains("maxItems") && v.size() > s["maxItems"].get<std::size_t>()) errors.push_back(at + ": too many items");
    if (s.value("uniqueItems", false)) {
      std::set<std::string> seen;
      for (const auto& item : v) {
        if (!seen.insert(item.dump()).second) errors.push_back(at + ": items are not unique");
      }
    }
    std::size_t first = 0;
    if (s.contains("prefixItems")) {
      for (; first < s["prefixItems"].size() && first < v.size(); ++first) {
        Validate(s["prefixItems"][first], v[first], at + "/" + std::to_string(first), errors);
      }
    }
    if (s.contains("items")) {
      for (std::size_t i = first; i < v.size(); ++i) Validate(s["items"], v[i], at + "/" + std::to_string(i), errors);
    }
  }

  const json& root_;
  bool strict_;
};

std::string Join(const std::vector<std::string>& errors) {
  std::string out;
  for (std::size_t i = 0; i < errors.size() && i < 12; ++i) out += "\n  " + errors[i];
  return out;
}

const json& Schema(const std::string& name) { return Doc()["components"]["schemas"].at(name); }

// Strict validation of a handler's answer against a named schema.
void ExpectValid(const std::string& schema, const std::string& body, const std::string& what) {
  const json v = json::parse(body);
  const std::vector<std::string> errors = Validator(Doc(), true).Check(Schema(schema), v);
  EXPECT_TRUE(errors.empty()) << what << " does not validate against " << schema << ":" << Join(errors);
}

// --- the dashboard ---

TEST(HandleDashboard, ServesTheSelfContainedPage) {
  const StaticReply r = HandleDashboard();
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.content_type, "text/html; charset=utf-8");
  EXPECT_EQ(r.cache_control, "no-cache");
  EXPECT_EQ(r.body.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_LT(r.body.size(), 40u * 1024) << "keep the dashboard small";
  for (const char* id : {"id=\"g-lower\"", "id=\"g-lower-exact\"", "id=\"status\"", "id=\"error\"", "id=\"request\"",
                         "id=\"method\"", "id=\"run\"", "id=\"stable-set\"", "id=\"margin\"", "id=\"mikhailov\"",
                         "id=\"z\"", "id=\"load-interval\"", "id=\"load-affine\"", "for=\"request\"", "for=\"method\""}) {
    EXPECT_NE(r.body.find(id), std::string::npos) << id;
  }
  // Self-contained: no external script, style sheet, image or font.
  const std::regex external(R"re((src|href)\s*=\s*["']?\s*(https?:)?//|@import|url\(\s*["']?(https?:)?//)re",
                            std::regex::icase);
  EXPECT_FALSE(std::regex_search(r.body, external)) << "the dashboard must work offline";
  EXPECT_EQ(r.body.find("<link"), std::string::npos);
  EXPECT_EQ(r.body.find("<script src"), std::string::npos);
  // The build inlined both paper examples at their placeholders.
  EXPECT_EQ(r.body.find("/*@"), std::string::npos) << "a placeholder was left";
  const std::string compact_interval = json::parse(ReadExample("paper-interval.json")).dump();
  const std::string compact_affine = json::parse(ReadExample("paper-affine.json")).dump();
  const std::size_t at = r.body.find("const EXAMPLES = ");
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = r.body.find(";\n", at);
  std::string literal = r.body.substr(at + 17, end - at - 17);
  // {interval: {...}, affine: {...}}: quote the two keys to read it as JSON.
  literal = std::regex_replace(literal, std::regex(R"(\{interval:)"), R"({"interval":)");
  literal = std::regex_replace(literal, std::regex(R"(, affine:)"), R"(, "affine":)");
  const json examples = json::parse(literal);
  EXPECT_EQ(examples["interval"].dump(), compact_interval);
  EXPECT_EQ(examples["affine"].dump(), compact_affine);
}

TEST(HandleDashboard, RevalidatesWithTheEtag) {
  const StaticReply first = HandleDashboard();
  ASSERT_GE(first.etag.size(), 3u);
  EXPECT_EQ(first.etag.front(), '"');
  EXPECT_EQ(first.etag.back(), '"');
  const StaticReply again = HandleDashboard(first.etag);
  EXPECT_EQ(again.status, 304);
  EXPECT_TRUE(again.body.empty());
  EXPECT_EQ(again.etag, first.etag);
  EXPECT_EQ(HandleDashboard("\"other\", W/" + first.etag).status, 304);
  EXPECT_EQ(HandleDashboard("*").status, 304);
  EXPECT_EQ(HandleDashboard("\"other\"").status, 200);
  EXPECT_NE(HandleOpenApi().etag, first.etag);
}

// --- the OpenAPI document against the code ---

TEST(HandleOpenApi, ServesAnOpenApi31Document) {
  const StaticReply r = HandleOpenApi();
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.content_type, "application/json");
  EXPECT_EQ(r.cache_control, "no-cache");
  const json doc = json::parse(r.body);
  EXPECT_EQ(doc["openapi"].get<std::string>().rfind("3.1", 0), 0u);
  EXPECT_EQ(doc["jsonSchemaDialect"], "https://json-schema.org/draft/2020-12/schema");
  EXPECT_EQ(r.body, ReadSource("proto/schema/openapi.json")) << "the binary serves the committed file";
}

// Every "$ref" names something in the document.
TEST(HandleOpenApi, EveryReferenceResolves) {
  std::vector<std::string> refs;
  std::function<void(const json&)> walk = [&](const json& j) {
    if (j.is_object()) {
      if (j.contains("$ref") && j["$ref"].is_string()) refs.push_back(j["$ref"]);
      for (const auto& [k, v] : j.items()) walk(v);
    } else if (j.is_array()) {
      for (const auto& v : j) walk(v);
    }
  };
  walk(Doc());
  EXPECT_GT(refs.size(), 20u);
  for (const std::string& ref : refs) {
    ASSERT_EQ(ref.rfind("#/", 0), 0u) << ref;
    EXPECT_TRUE(Doc().contains(json::json_pointer(ref.substr(1)))) << "unresolved " << ref;
  }
}

// The document's paths and methods are exactly the server's route table (server/http_routes.h,
// kRouteTable, which the door dispatches on). HEAD on the GET routes and OPTIONS on every route
// (the CORS preflight) are described in info.description instead.
TEST(HandleOpenApi, DescribesExactlyTheServersRoutes) {
  std::set<std::string> in_code, in_doc;
  for (const Route& r : kRouteTable) {
    std::string method(r.method);
    for (char& c : method) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    in_code.insert(method + " " + std::string(r.path));
  }
  for (const auto& [path, item] : Doc()["paths"].items()) {
    for (const auto& [method, op] : item.items()) {
      if (method == "parameters" || method == "summary" || method == "description") continue;
      in_doc.insert(method + " " + path);
      EXPECT_TRUE(op.contains("responses")) << method << " " << path;
    }
  }
  EXPECT_GE(in_code.size(), 5u);
  for (const std::string& r : in_code) EXPECT_TRUE(in_doc.count(r)) << "route " << r << " is not in openapi.json";
  for (const std::string& r : in_doc) EXPECT_TRUE(in_code.count(r)) << "openapi.json has " << r << ", the server does not";
}

// The JSON pointer → accepted member names of every OnlyKnownMembers call in a decoder source.
std::map<std::string, std::set<std::string>> DecoderMembers(const std::string& path) {
  const std::string source = ReadSource(path);
  const std::regex call(R"re(OnlyKnownMembers\(\s*[^,]+,\s*"([^"]*)"\s*,\s*\{([^}]*)\}\s*\))re");
  const std::regex name(R"re("([^"]*)")re");
  std::map<std::string, std::set<std::string>> out;
  for (auto it = std::sregex_iterator(source.begin(), source.end(), call); it != std::sregex_iterator(); ++it) {
    const std::string list = (*it)[2];
    std::set<std::string>& names = out[(*it)[1]];
    for (auto n = std::sregex_iterator(list.begin(), list.end(), name); n != std::sregex_iterator(); ++n) names.insert((*n)[1]);
  }
  return out;
}

// The object schemas under a request schema, by JSON pointer into the instance: pointer → the
// property names declared there (over oneOf/anyOf branches too). A reference to another
// request schema below the root (a sweep's base is a GLowerRequest) is checked on its own.
void SchemaMembers(const Validator& v, const json& schema0, const std::string& pointer,
                   std::map<std::string, std::set<std::string>>& out) {
  if (!pointer.empty() && schema0.is_object() && schema0.value("$ref", "") == "#/components/schemas/GLowerRequest") return;
  const json& schema = v.Resolve(schema0);
  if (schema.contains("properties")) {
    std::set<std::string>& names = out[pointer];
    for (const auto& [k, sub] : schema["properties"].items()) {
      names.insert(k);
      SchemaMembers(v, sub, pointer + "/" + k, out);
    }
  }
  for (const char* key : {"oneOf", "anyOf"}) {
    if (schema.contains(key)) {
      for (const auto& branch : schema[key]) SchemaMembers(v, branch, pointer, out);
    }
  }
}

void ExpectSameMembers(const std::string& decoder, const std::string& schema) {
  const auto in_code = DecoderMembers(decoder);
  std::map<std::string, std::set<std::string>> in_doc;
  const Validator v(Doc(), true);
  SchemaMembers(v, Schema(schema), "", in_doc);
  ASSERT_TRUE(in_code.count("")) << decoder << ": no top-level OnlyKnownMembers list found";
  for (const auto& [pointer, names] : in_code) {
    ASSERT_TRUE(in_doc.count(pointer)) << schema << " has no object schema at \"" << pointer << "\"";
    EXPECT_EQ(in_doc[pointer], names) << "members at \"" << pointer << "\": " << schema << " vs " << decoder;
  }
  for (const auto& [pointer, names] : in_doc) {
    EXPECT_TRUE(in_code.count(pointer)) << schema << " declares an object at \"" << pointer << "\" that " << decoder
                                        << " does not check with OnlyKnownMembers";
  }
}

TEST(OpenApiRequests, GLowerMembersAreTheDecodersMembers) { ExpectSameMembers("proto/src/request.cc", "GLowerRequest"); }
TEST(OpenApiRequests, FamilyMembersAreTheDecodersMembers) { ExpectSameMembers("proto/src/family_request.cc", "FamilyRequest"); }
TEST(OpenApiRequests, SweepMembersAreTheDecodersMembers) { ExpectSameMembers("proto/src/sweep.cc", "SweepRequest"); }

// The decoders' own verdicts: every top-level property the schema declares is accepted (a
// valid value is not rejected as an unknown field), and a name it does not declare is.
TEST(OpenApiRequests, DecodersAcceptEveryDeclaredField) {
  const json paper = json::parse(ReadExample("paper-interval.json"));
  const std::map<std::string, json> g_lower_values = {
      {"dob", {{"order", 1}}}, {"method", "auto"}, {"require", {"inner", "outer"}}, {"at_g0", {30}},
      {"margins", {{"g0", {30}}}}, {"cross_check", false}, {"plots", {{"points", 8}}}};
  for (const auto& [name, schema] : Schema("GLowerRequest")["properties"].items()) {
    json body = paper;
    if (g_lower_values.count(name)) body[name] = g_lower_values.at(name);
    ASSERT_TRUE(body.contains(name)) << "give the test a value for the new field " << name;
    const HttpReply r = HandleGLower(body.dump(), ServiceConfig{});
    EXPECT_EQ(r.status, 200) << name << ": " << r.body.substr(0, 300);
  }
  json unknown = paper;
  unknown["not_a_field"] = 1;
  EXPECT_NE(HandleGLower(unknown.dump(), ServiceConfig{}).body.find("unknown field"), std::string::npos);

  const json family = json::parse(ReadExample("family.json"));
  for (const auto& [name, schema] : Schema("FamilyRequest")["properties"].items()) {
    json body = family;
    if (name == "method") body[name] = "auto";
    if (name == "margin") body[name] = false;
    ASSERT_TRUE(body.contains(name)) << "give the test a value for the new field " << name;
    const HttpReply r = HandleFamily(body.dump(), ServiceConfig{});
    EXPECT_EQ(r.status, 200) << name << ": " << r.body.substr(0, 300);
  }
}

TEST(OpenApiRequests, ExamplesValidate) {
  const Validator v(Doc(), true);
  for (const char* name : {"paper-interval.json", "paper-affine.json"}) {
    EXPECT_EQ(Join(v.Check(Schema("GLowerRequest"), json::parse(ReadExample(name)))), "") << name;
  }
  for (const char* name : {"family.json", "family-cubic.json"}) {
    EXPECT_EQ(Join(v.Check(Schema("FamilyRequest"), json::parse(ReadExample(name)))), "") << name;
  }
  // And the validator does reject: an unknown field, a missing plant, a bad method.
  json bad = json::parse(ReadExample("paper-interval.json"));
  bad["gain"] = 2;
  EXPECT_FALSE(v.Check(Schema("GLowerRequest"), bad).empty());
  bad.erase("gain");
  bad.erase("plant");
  EXPECT_FALSE(v.Check(Schema("GLowerRequest"), bad).empty());
  bad = json::parse(ReadExample("paper-interval.json"));
  bad["method"] = "vertex";
  EXPECT_FALSE(v.Check(Schema("GLowerRequest"), bad).empty());
}

// --- responses produced by the handlers validate (strictly) against the response schemas ---

std::string PaperWith(const std::string& example, const json& extra) {
  json body = json::parse(ReadExample(example));
  for (const auto& [k, v] : extra.items()) body[k] = v;
  return body.dump();
}

TEST(OpenApiResponses, GLowerAnswersValidate) {
  const json full = {{"plots", true}, {"margins", {{"g0", {5, 100}}}}, {"at_g0", {5, 30}}};
  struct Case {
    const char* what;
    std::string body;
  };
  const std::vector<Case> cases = {
      {"paper interval, plots, margins, at_g0", PaperWith("paper-interval.json", full)},
      {"paper interval, cross-check", PaperWith("paper-interval.json", {{"cross_check", true}})},
      {"paper affine (edge), plots, margins, at_g0", PaperWith("paper-affine.json", full)},
      {"paper affine, Kharitonov hull (no bound, conservative)", PaperWith("paper-affine.json", {{"method", "kharitonov"}})},
      {"paper interval, numeric, plots", PaperWith("paper-interval.json", {{"method", "numeric"}, {"plots", true}})},
      {"outer loop only", PaperWith("paper-interval.json", {{"require", {"outer"}}})},
  };
  for (const Case& c : cases) {
    const HttpReply r = HandleGLower(c.body, ServiceConfig{});
    ASSERT_EQ(r.status, 200) << c.what << ": " << r.body.substr(0, 300);
    ExpectValid("GLowerResponse", r.body, c.what);
  }
  // The paper answer's value, through the schema's fields.
  const json answer = json::parse(HandleGLower(PaperWith("paper-interval.json", full), ServiceConfig{}).body);
  EXPECT_NEAR(answer["g_lower"].get<double>(), 24.0173230361747, 1e-12);
  EXPECT_EQ(answer["g_lower_exact"]["decimal"].get<std::string>().substr(0, 12), "24.017323036");
  // The validator is not vacuous: a missing required field and an undeclared one are caught.
  json broken = answer;
  broken.erase("loops");
  broken["extra"] = 1;
  const auto errors = Validator(Doc(), true).Check(Schema("GLowerResponse"), broken);
  EXPECT_EQ(errors.size(), 2u) << Join(errors);
}

TEST(OpenApiResponses, FamilyAnswersValidate) {
  const std::vector<std::pair<const char*, std::string>> cases = {
      {"examples/family.json", ReadExample("family.json")},
      {"examples/family-cubic.json", ReadExample("family-cubic.json")},
      {"interval family with margin", R"({"coefficients": [1, [2, 3], [3, 4], 1], "margin": true})"},
      {"multilinear family: the worst-case search finds the centre",
       R"({"coefficients": [1, "2 + q1*q2", "2 + q1*q2", "4 + 7/2*q1*q2"], "parameters": {"q1": [-1, 1], "q2": [-1, 1]}})"},
      {"multilinear family with a free parameter",
       R"({"coefficients": [1, "g + q1*q2", 3, 1], "parameters": {"q1": [0, 1], "q2": [0, 1]}, "free": {"name": "g", "range": [1, 3]}})"},
      {"numeric cross-check of an affine family",
       R"({"coefficients": [1, "3 + q1", "3 + q1 + q2", 1], "parameters": {"q1": [0, 1], "q2": [0, 1]}, "method": "numeric"})"},
  };
  for (const auto& [what, body] : cases) {
    const HttpReply r = HandleFamily(body, ServiceConfig{});
    ASSERT_EQ(r.status, 200) << what << ": " << r.body.substr(0, 300);
    ExpectValid("FamilyResponse", r.body, what);
  }
}

TEST(OpenApiResponses, BatchLinesValidate) {
  const json paper = json::parse(ReadExample("paper-interval.json"));
  json with_id = paper;
  with_id["id"] = "design-1";
  json bad = paper;
  bad["id"] = 7;
  bad["plant"]["denominator"][0] = {8, 0.2};
  const std::string body = with_id.dump() + "\n\n" + json::parse(ReadExample("paper-affine.json")).dump() + "\n" +
                           bad.dump() + "\n{not json\n";
  const Validator v(Doc(), true);
  // A batch line is a GLowerRequest plus "id" (BatchLine leaves the rest to GLowerRequest).
  for (json line : {with_id, bad}) {
    EXPECT_EQ(Join(v.Check(Schema("BatchLine"), line)), "");
    line.erase("id");
    EXPECT_EQ(Join(v.Check(Schema("GLowerRequest"), line)), "");
  }
  const HttpReply r = HandleBatch(body, "application/x-ndjson", ServiceConfig{});
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 300);
  std::istringstream lines(r.body);
  std::string line;
  int n = 0, errors = 0;
  while (std::getline(lines, line)) {
    ++n;
    ExpectValid("BatchOutputLine", line, "batch output line " + std::to_string(n));
    errors += json::parse(line).contains("error");
  }
  EXPECT_EQ(n, 4);
  EXPECT_EQ(errors, 2);
  ExpectValid("Problem", HandleBatch(body, "application/json", ServiceConfig{}).body, "batch: wrong media type");
}

TEST(OpenApiResponses, SweepAnswersValidate) {
  const json paper = json::parse(ReadExample("paper-interval.json"));
  const std::vector<std::pair<const char*, json>> cases = {
      {"linear grid over kp", {{"base", paper}, {"vary", {{"path", "/controller/pid/kp"}, {"from", 5}, {"to", 10}, {"steps", 2}}}}},
      {"log grid over an interval bound", {{"base", paper}, {"vary", {{"path", "/plant/denominator/2/1"}, {"from", 33}, {"to", 100},
                                                                      {"steps", 2}, {"scale", "log"}}}}},
      {"values, one failing (interval min above max)",
       {{"base", paper}, {"vary", {{"path", "/plant/denominator/0/0"}, {"values", {"0.1", 9}}}}}},
  };
  const Validator v(Doc(), true);
  for (const auto& [what, body] : cases) {
    EXPECT_EQ(Join(v.Check(Schema("SweepRequest"), body)), "") << what;
    const HttpReply r = HandleSweep(body.dump(), ServiceConfig{});
    ASSERT_EQ(r.status, 200) << what << ": " << r.body.substr(0, 300);
    ExpectValid("SweepResponse", r.body, what);
  }
}

TEST(OpenApiResponses, ProblemsAndHealthValidate) {
  const std::vector<std::pair<const char*, HttpReply>> problems = {
      {"malformed JSON", HandleGLower("{", ServiceConfig{})},
      {"unknown field", HandleGLower(PaperWith("paper-interval.json", {{"gain", 2}}), ServiceConfig{})},
      {"a limit", HandleGLower(PaperWith("paper-affine.json", {}), [] {
         ServiceConfig c;
         c.analysis.limits.max_edge_parameters = 2;
         return c;
       }())},
      {"family: bad method", HandleFamily(R"({"coefficients": [1, 2], "method": "edge"})", ServiceConfig{})},
  };
  for (const auto& [what, r] : problems) {
    EXPECT_GE(r.status, 400) << what;
    EXPECT_EQ(r.content_type, "application/problem+json") << what;
    ExpectValid("Problem", r.body, what);
  }
  ExpectValid("Health", HandleHealth().body, "GET /healthz");
  ExpectValid("Ready", HandleReady(true).body, "GET /readyz");
  ExpectValid("Problem", HandleReady(false).body, "GET /readyz while shutting down");
}

}  // namespace
}  // namespace dob
