#include "proto/sweep.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <optional>
#include <utility>

#include "detail/answer_json.h"
#include "detail/exact_json.h"
#include "detail/json_fields.h"

namespace dob {
namespace {

using json = nlohmann::ordered_json;

// RFC 6901 reference tokens of `pointer`, unescaped; nullopt when it is not a pointer.
std::optional<std::vector<std::string>> PointerTokens(std::string_view pointer) {
  std::vector<std::string> tokens;
  if (pointer.empty()) return tokens;
  if (pointer[0] != '/') return std::nullopt;
  std::size_t start = 1;
  for (;;) {
    std::size_t end = pointer.find('/', start);
    if (end == std::string_view::npos) end = pointer.size();
    std::string token;
    for (std::size_t i = start; i < end; ++i) {
      if (pointer[i] != '~') {
        token += pointer[i];
      } else if (i + 1 < end && (pointer[i + 1] == '0' || pointer[i + 1] == '1')) {
        token += pointer[i + 1] == '0' ? '~' : '/';
        ++i;
      } else {
        return std::nullopt;  // "~" must be followed by 0 or 1
      }
    }
    tokens.push_back(std::move(token));
    if (end == pointer.size()) break;
    start = end + 1;
  }
  return tokens;
}

std::optional<std::size_t> ArrayIndex(const std::string& token) {
  if (token.empty() || token.size() > 9) return std::nullopt;
  if (token.size() > 1 && token[0] == '0') return std::nullopt;
  for (char c : token) {
    if (c < '0' || c > '9') return std::nullopt;
  }
  return static_cast<std::size_t>(std::stoul(token));
}

template <class Node>
Node* Resolve(Node& root, std::string_view pointer) {
  std::optional<std::vector<std::string>> tokens = PointerTokens(pointer);
  if (!tokens) return nullptr;
  Node* node = &root;
  for (const std::string& token : *tokens) {
    if (node->kind == JsonNode::Kind::kObject) {
      Node* next = nullptr;
      for (auto& member : node->members) {
        if (member.first == token) next = &member.second;
      }
      node = next;
    } else if (node->kind == JsonNode::Kind::kArray) {
      std::optional<std::size_t> i = ArrayIndex(token);
      node = i && *i < node->items.size() ? &node->items[*i] : nullptr;
    } else {
      node = nullptr;
    }
    if (node == nullptr) return nullptr;
  }
  return node;
}

// Shortest decimal text that reads back as x (std::to_chars), for the inner points of a log grid.
std::string ShortestDecimal(double x) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, end) : std::string("0");
}

Status CheckPath(const JsonNode& base, const std::string& path, const RationalParseLimits& number) {
  if (!PointerTokens(path)) {
    return InvalidArgument("\"" + path + "\" is not a JSON pointer (RFC 6901): it starts with \"/\", e.g. \"/controller/pid/kp\"",
                           "/vary/path");
  }
  const JsonNode* target = FindByPointer(base, path);
  if (target == nullptr) {
    return InvalidArgument("base has no field at \"" + path + "\"; the varied number must be present in base", "/vary/path");
  }
  if (target->kind == JsonNode::Kind::kArray && target->items.size() == 2) {
    return InvalidArgument("\"" + path + "\" is an interval [min, max], not a number: vary one bound, \"" + path +
                               "/0\" or \"" + path + "/1\"",
                           "/vary/path");
  }
  if (target->kind != JsonNode::Kind::kNumber && target->kind != JsonNode::Kind::kString) {
    return InvalidArgument("\"" + path + "\" names " + Kind(*target) + " in base, not a number", "/vary/path");
  }
  if (!ParseRational(target->text, number).ok()) {
    return InvalidArgument("\"" + path + "\" names the string \"" + target->text.substr(0, 80) + "\" in base, not a number",
                           "/vary/path");
  }
  return Status::Ok();
}

StatusOr<std::vector<SweepValue>> DecodeValues(const JsonNode& values, const RationalParseLimits& number) {
  DOB_RETURN_IF_ERROR(RequireKind(values, JsonNode::Kind::kArray, "/vary/values", "an array of numbers"));
  if (values.items.empty()) return InvalidArgument("give at least one value", "/vary/values");
  if (values.items.size() > kMaxSweepPoints) {
    return LimitExceeded("a sweep has at most " + std::to_string(kMaxSweepPoints) + " points, got " +
                             std::to_string(values.items.size()),
                         "/vary/values");
  }
  std::vector<SweepValue> out;
  for (std::size_t i = 0; i < values.items.size(); ++i) {
    const JsonNode& v = values.items[i];
    DOB_ASSIGN_OR_RETURN(Rational q, DecodeNumber(v, "/vary/values/" + std::to_string(i), number));
    out.push_back({q, v.text});
  }
  return out;
}

StatusOr<std::vector<SweepValue>> DecodeGrid(const JsonNode& vary, const RationalParseLimits& number, bool log) {
  for (const char* key : {"from", "to", "steps"}) {
    if (vary.Find(key) == nullptr) {
      return InvalidArgument(std::string("missing required field \"") + key +
                                 "\": give \"values\", or \"from\", \"to\" and \"steps\"",
                             std::string("/vary/") + key);
    }
  }
  DOB_ASSIGN_OR_RETURN(Rational from, DecodeNumber(*vary.Find("from"), "/vary/from", number));
  DOB_ASSIGN_OR_RETURN(Rational to, DecodeNumber(*vary.Find("to"), "/vary/to", number));
  const JsonNode& steps_node = *vary.Find("steps");
  if (steps_node.kind != JsonNode::Kind::kNumber) {
    return InvalidArgument("steps is a whole number from 1 to " + std::to_string(kMaxSweepSteps) + ", got " + Kind(steps_node),
                           "/vary/steps");
  }
  DOB_ASSIGN_OR_RETURN(Rational steps_q, DecodeNumber(steps_node, "/vary/steps", number));
  if (steps_q.get_den() != 1 || steps_q < 1) {
    return InvalidArgument("steps is a whole number from 1 to " + std::to_string(kMaxSweepSteps) + ", got " + steps_node.text,
                           "/vary/steps");
  }
  if (steps_q > kMaxSweepSteps) {
    return LimitExceeded("a sweep has at most " + std::to_string(kMaxSweepSteps) + " steps, got " + steps_node.text,
                         "/vary/steps");
  }
  const int steps = static_cast<int>(steps_q.get_num().get_si());
  std::vector<SweepValue> out;
  if (!log) {
    for (int k = 0; k <= steps; ++k) {
      Rational v = from + (to - from) * Rational(k) / Rational(steps);
      out.push_back({v, ToString(v)});
    }
    return out;
  }
  if (from <= 0) return InvalidArgument("a log grid needs from > 0, got " + ToString(from), "/vary/from");
  if (to <= 0) return InvalidArgument("a log grid needs to > 0, got " + ToString(to), "/vary/to");
  const double a = ToDouble(from), b = ToDouble(to);  // a log grid is numeric (sweep.h)
  if (!(a > 0) || !std::isfinite(a)) return InvalidArgument("from is outside the range of a double", "/vary/from");
  if (!(b > 0) || !std::isfinite(b)) return InvalidArgument("to is outside the range of a double", "/vary/to");
  const double la = std::log(a), lb = std::log(b);
  for (int k = 0; k <= steps; ++k) {
    if (k == 0) {
      out.push_back({from, vary.Find("from")->text});
    } else if (k == steps) {
      out.push_back({to, vary.Find("to")->text});
    } else {
      const std::string text = ShortestDecimal(std::exp(la + (lb - la) * k / steps));
      StatusOr<Rational> v = ParseRational(text, RationalParseLimits{400, 64});
      if (!v.ok()) return InternalError("log grid point " + text + ": " + v.status().message());
      out.push_back({*v, text});
    }
  }
  return out;
}

json ValueJson(const SweepValue& v) { return json{{"value", v.text}, {"value_number", ToDouble(v.value)}}; }

}  // namespace

const JsonNode* FindByPointer(const JsonNode& root, std::string_view pointer) { return Resolve(root, pointer); }
JsonNode* FindByPointer(JsonNode& root, std::string_view pointer) { return Resolve(root, pointer); }

StatusOr<SweepRequest> DecodeSweepRequest(std::string_view body, const DecodeLimits& limits, const Deadline& deadline) {
  DOB_RETURN_IF_ERROR(deadline.Check("the decoding of the sweep"));
  DOB_ASSIGN_OR_RETURN(JsonNode root, ParseJson(body, limits.json));
  DOB_RETURN_IF_ERROR(RequireKind(root, JsonNode::Kind::kObject, "", "a JSON object {\"base\", \"vary\"}"));
  DOB_RETURN_IF_ERROR(OnlyKnownMembers(root, "", {"base", "vary"}));
  DOB_ASSIGN_OR_RETURN(const JsonNode* base, RequiredMember(root, "", "base"));
  DOB_RETURN_IF_ERROR(RequireKind(*base, JsonNode::Kind::kObject, "/base", "a POST /v1/g-lower request object"));
  StatusOr<GLowerRequest> decoded = DecodeGLowerRequest(*base, limits, deadline);
  if (!decoded.ok()) return decoded.status().WithFieldPrefix("/base");
  for (const char* unreported : {"at_g0", "margins", "cross_check", "plots"}) {
    if (base->Find(unreported) != nullptr) {
      return InvalidArgument(std::string("a sweep reports g_lower and the stable set per point, not \"") + unreported +
                                 "\"; use POST /v1/batch for full responses",
                             std::string("/base/") + unreported);
    }
  }
  DOB_ASSIGN_OR_RETURN(const JsonNode* vary, RequiredMember(root, "", "vary"));
  DOB_RETURN_IF_ERROR(RequireKind(*vary, JsonNode::Kind::kObject, "/vary",
                                  "an object {\"path\", \"values\"} or {\"path\", \"from\", \"to\", \"steps\", \"scale\"}"));
  DOB_RETURN_IF_ERROR(OnlyKnownMembers(*vary, "/vary", {"path", "values", "from", "to", "steps", "scale"}));
  DOB_ASSIGN_OR_RETURN(const JsonNode* path, RequiredMember(*vary, "/vary", "path"));
  DOB_RETURN_IF_ERROR(RequireKind(*path, JsonNode::Kind::kString, "/vary/path", "a JSON pointer string such as \"/controller/pid/kp\""));
  DOB_RETURN_IF_ERROR(CheckPath(*base, path->text, limits.number));

  SweepRequest out;
  out.path = path->text;
  if (const JsonNode* values = vary->Find("values")) {
    for (const char* grid : {"from", "to", "steps", "scale"}) {
      if (vary->Find(grid) != nullptr) {
        return InvalidArgument(std::string("give either \"values\" or a grid (\"from\", \"to\", \"steps\", \"scale\"), not both"),
                               std::string("/vary/") + grid);
      }
    }
    DOB_ASSIGN_OR_RETURN(out.values, DecodeValues(*values, limits.number));
    out.scale = "values";
  } else {
    bool log = false;
    if (const JsonNode* scale = vary->Find("scale")) {
      if (scale->kind != JsonNode::Kind::kString || (scale->text != "linear" && scale->text != "log")) {
        return InvalidArgument("scale is \"linear\" or \"log\"", "/vary/scale");
      }
      log = scale->text == "log";
    }
    DOB_ASSIGN_OR_RETURN(out.values, DecodeGrid(*vary, limits.number, log));
    out.scale = log ? "log" : "linear";
    out.values_exact = !log;
  }
  out.base = *base;
  return out;
}

StatusOr<GLowerRequest> DecodeSweepPoint(const SweepRequest& sweep, const SweepValue& value, const DecodeLimits& limits,
                                         const Deadline& deadline) {
  JsonNode doc = sweep.base;
  JsonNode* target = FindByPointer(doc, sweep.path);
  if (target == nullptr) return InternalError("the sweep path vanished from base");
  target->text = ToString(value.value);  // exact; every numeric field is read by ParseRational
  StatusOr<GLowerRequest> request = DecodeGLowerRequest(doc, limits, deadline);
  if (!request.ok()) return request.status().WithFieldPrefix("/base");
  return request;
}

// What a study needs of one point, in the g-lower response's forms: the design's bound and set,
// what the set is (exact, conservative, standing, decided), what limits the bound, and each
// loop's bound.
StatusOr<std::string> EncodeSweepPoint(const SweepValue& value, const AnalysisResult& r, const Deadline& deadline) {
  DOB_RETURN_IF_ERROR(deadline.Check("the encoding of a sweep point"));
  json out = ValueJson(value);
  detail::ExactFormsMemo memo;
  // g_lower, g_lower_exact of an exact bound (nullptr: none).
  const auto put_bound = [&](json& into, const Boundary* bound) -> Status {
    const detail::ExactFormsMemo::Entry* e = nullptr;
    if (bound) {
      DOB_ASSIGN_OR_RETURN(e, memo.Of(bound->value, deadline));
    }
    detail::Put(into, "g_lower", e ? json(e->forms.value) : json(nullptr));
    detail::Put(into, "g_lower_exact", e ? e->forms.exact : json(nullptr));
    return Status::Ok();
  };
  if (r.numeric) {
    detail::Put(out, "g_lower", r.numeric->g_lower ? json(*r.numeric->g_lower) : json(nullptr));
    detail::Put(out, "g_lower_exact", nullptr);
    detail::Put(out, "stable_set", detail::NumericSetJson(r.numeric->intervals));
  } else {
    DOB_RETURN_IF_ERROR(put_bound(out, r.g_lower ? &*r.g_lower : nullptr));
    DOB_ASSIGN_OR_RETURN(json set, detail::ExactSetJson(r.set, memo, deadline));
    detail::Put(out, "stable_set", std::move(set));
  }
  detail::Put(out, "exact", r.exact());
  detail::Put(out, "conservative", r.conservative());
  detail::PutStanding(out, r.standing(), r.decided, r.undecided_reason);
  json limited_by = json::array();
  if (!r.numeric && r.g_lower) {
    for (const auto& c : r.g_lower->conditions) {
      limited_by.push_back(json{{"loop", c.loop ? json(LoopName(*c.loop)) : json(nullptr)}, {"description", c.Describe()}});
    }
  }
  detail::Put(out, "limited_by", std::move(limited_by));
  json loops = json::object();
  for (const LoopAnalysis* l : {&r.inner, &r.outer}) {
    json loop = json::object();
    if (const NumericDetails* numeric = l->found.numeric()) {
      detail::Put(loop, "g_lower", numeric->bound.g_lower ? json(*numeric->bound.g_lower) : json(nullptr));
      detail::Put(loop, "g_lower_exact", nullptr);
    } else {
      DOB_RETURN_IF_ERROR(put_bound(loop, l->g_lower ? &*l->g_lower : nullptr));
    }
    detail::Put(loop, "method", MethodName(l->found.method));
    detail::Put(loop, "decided", l->decided);
    detail::Put(loops, LoopName(l->loop), std::move(loop));
  }
  detail::Put(out, "loops", std::move(loops));
  return out.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string EncodeSweepPointError(const SweepValue& value, std::string_view problem_json) {
  json out = ValueJson(value);
  out["error"] = json::parse(problem_json, nullptr, false);
  return out.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string EncodeSweep(const SweepRequest& sweep, const std::vector<std::string>& points, double elapsed_ms, int indent) {
  json head{{"path", sweep.path}, {"scale", sweep.scale}, {"values_exact", sweep.values_exact}};
  if (indent >= 0) {
    json out = head;
    json list = json::array();
    for (const auto& p : points) list.push_back(json::parse(p, nullptr, false));
    out["points"] = std::move(list);
    out["elapsed_ms"] = elapsed_ms;
    return out.dump(indent, ' ', false, json::error_handler_t::replace);
  }
  // Compact: the points are already compact JSON objects; splice them in.
  std::string text = head.dump(-1, ' ', false, json::error_handler_t::replace);
  text.pop_back();  // the closing brace
  text += ",\"points\":[";
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) text += ',';
    text += points[i];
  }
  text += "],\"elapsed_ms\":" + json(elapsed_ms).dump() + "}";
  return text;
}

}  // namespace dob
