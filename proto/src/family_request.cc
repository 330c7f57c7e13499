#include "proto/family_request.h"

#include "core/domain_path.h"
#include "detail/json_fields.h"

#include <algorithm>
#include <initializer_list>
#include <set>

namespace dob {
namespace {

namespace fv = family_variable;

bool IsIdentifier(const std::string& s) {
  if (s.empty()) return false;
  const auto alpha = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (!alpha(s[0])) return false;
  return std::all_of(s.begin(), s.end(), [&](char c) { return alpha(c) || (c >= '0' && c <= '9'); });
}

// [min, max] of numbers or numeric strings, min <= max.
StatusOr<std::pair<Rational, Rational>> DecodeInterval(const JsonNode& n, const std::string& pointer,
                                                       const RationalParseLimits& limits) {
  if (n.kind != JsonNode::Kind::kArray || n.items.size() != 2) {
    return InvalidArgument(n.kind == JsonNode::Kind::kArray
                               ? "an interval is [min, max] with exactly two entries, got " + std::to_string(n.items.size())
                               : "expected an interval [min, max], got " + Kind(n),
                           pointer);
  }
  DOB_ASSIGN_OR_RETURN(Rational lo, DecodeNumber(n.items[0], pointer + "/0", limits));
  DOB_ASSIGN_OR_RETURN(Rational hi, DecodeNumber(n.items[1], pointer + "/1", limits));
  if (lo > hi) return InvalidArgument("interval minimum " + ToString(lo) + " exceeds its maximum " + ToString(hi), pointer);
  return std::make_pair(lo, hi);
}

StatusOr<FreeParameter> DecodeFree(const JsonNode& n, const RationalParseLimits& limits) {
  if (n.kind != JsonNode::Kind::kObject) {
    return InvalidArgument("expected an object {\"name\", \"range\"}, got " + Kind(n), "/free");
  }
  DOB_RETURN_IF_ERROR(OnlyKnownMembers(n, "/free", {"name", "range"}));
  FreeParameter free;
  const JsonNode* name = n.Find("name");
  if (name == nullptr) return InvalidArgument("missing required field \"name\"", "/free/name");
  if (name->kind != JsonNode::Kind::kString) return InvalidArgument("expected a string, got " + Kind(*name), "/free/name");
  if (!IsIdentifier(name->text)) {
    return InvalidArgument("\"" + name->text + "\" is not a name: use letters, digits and _, not starting with a digit",
                           "/free/name");
  }
  free.name = name->text;
  if (const JsonNode* range = n.Find("range")) {
    if (range->kind != JsonNode::Kind::kArray || range->items.size() != 2) {
      return InvalidArgument("the range is [min, max] with null for an unbounded end, got " +
                                 (range->kind == JsonNode::Kind::kArray ? std::to_string(range->items.size()) + " entries"
                                                                        : Kind(*range)),
                             "/free/range");
    }
    for (std::size_t i = 0; i < 2; ++i) {
      const JsonNode& end = range->items[i];
      if (end.kind == JsonNode::Kind::kNull) continue;
      DOB_ASSIGN_OR_RETURN(Rational v, DecodeNumber(end, "/free/range/" + std::to_string(i), limits));
      (i == 0 ? free.min : free.max) = v;
    }
    if (free.min && free.max && *free.min > *free.max) {
      return InvalidArgument("range minimum " + ToString(*free.min) + " exceeds its maximum " + ToString(*free.max),
                             "/free/range");
    }
  }
  return free;
}

// An anonymous parameter's name: "c<k>", then with "_" appended until unused.
std::string FreshName(int power, std::set<std::string>& used) {
  std::string name = "c" + std::to_string(power);
  while (used.count(name) != 0) name += "_";
  used.insert(name);
  return name;
}

// p (variables: the free parameter first when there is one, then the named parameters) in the
// family layout of `num_variables` variables.
MultiPolynomial Embed(const MultiPolynomial& p, bool has_free, int num_variables) {
  MultiPolynomial out(num_variables);
  for (const auto& [e, c] : p.terms()) {
    MultiPolynomial::Exponents f(static_cast<std::size_t>(num_variables), 0);
    for (std::size_t i = 0; i < e.size(); ++i) {
      const std::size_t to = has_free ? (i == 0 ? fv::kG0 : fv::kFirstParameter + i - 1) : fv::kFirstParameter + i;
      f[to] = e[i];
    }
    out += MultiPolynomial::Monomial(f, c);
  }
  return out;
}

StatusOr<Method> DecodeMethod(const JsonNode& n) {
  const std::string allowed = "allowed: \"auto\", \"numeric\"";
  if (n.kind != JsonNode::Kind::kString) return InvalidArgument("expected a string, got " + Kind(n) + "; " + allowed, "/method");
  for (Method m : {Method::kAuto, Method::kNumeric}) {
    if (n.text == MethodName(m)) return m;
  }
  return InvalidArgument("unknown method \"" + n.text + "\"; " + allowed, "/method");
}

}  // namespace

StatusOr<FamilyRequest> DecodeFamilyRequest(const JsonNode& root, const FamilyDecodeLimits& limits,
                                            const Deadline& deadline) {
  constexpr const char* kStage = "the decoding of the family";
  DOB_RETURN_IF_ERROR(deadline.Check(kStage));
  if (root.kind != JsonNode::Kind::kObject) return InvalidArgument("expected a JSON object, got " + Kind(root), "");
  DOB_RETURN_IF_ERROR(OnlyKnownMembers(root, "", {"coefficients", "parameters", "free", "method", "margin"}));
  FamilyRequest request;
  if (const JsonNode* method = root.Find("method")) {
    DOB_ASSIGN_OR_RETURN(request.method, DecodeMethod(*method));
  }
  if (const JsonNode* margin = root.Find("margin")) {
    if (margin->kind != JsonNode::Kind::kBool) return InvalidArgument("expected true or false, got " + Kind(*margin), "/margin");
    request.margin = margin->boolean;
  }
  const RationalParseLimits& number = limits.decode.number;
  ExpressionLimits expression = limits.expression;
  expression.max_length = number.max_length;
  expression.number = number;

  const JsonNode* coefficients = root.Find("coefficients");
  if (coefficients == nullptr) return InvalidArgument("missing required field \"coefficients\"", "/coefficients");
  if (coefficients->kind != JsonNode::Kind::kArray) {
    return InvalidArgument("expected an array of coefficients in descending powers of s, got " + Kind(*coefficients),
                           "/coefficients");
  }
  if (coefficients->items.empty()) return InvalidArgument("the coefficient list is empty", "/coefficients");
  const int degree = static_cast<int>(coefficients->items.size()) - 1;
  if (degree > limits.problem.max_degree) {
    return LimitExceeded("the family has degree " + std::to_string(degree) + " in s; the limit is " +
                             std::to_string(limits.problem.max_degree),
                         "/coefficients");
  }

  FamilyProblem& problem = request.problem;
  std::set<std::string> used;
  const JsonNode* parameters = root.Find("parameters");
  if (parameters != nullptr && parameters->kind != JsonNode::Kind::kObject) {
    return InvalidArgument("expected an object {\"name\": [min, max], ...}, got " + Kind(*parameters), "/parameters");
  }
  const std::size_t named = parameters != nullptr ? parameters->members.size() : 0;
  const std::size_t anonymous = static_cast<std::size_t>(std::count_if(
      coefficients->items.begin(), coefficients->items.end(), [](const JsonNode& c) { return c.kind == JsonNode::Kind::kArray; }));
  if (named + anonymous > static_cast<std::size_t>(limits.problem.max_parameters)) {
    return LimitExceeded("the family has " + std::to_string(named + anonymous) + " parameters (" + std::to_string(named) +
                             " named, " + std::to_string(anonymous) + " interval coefficients); the limit is " +
                             std::to_string(limits.problem.max_parameters),
                         "/parameters");
  }
  if (parameters != nullptr) {
    for (const auto& [name, value] : parameters->members) {
      DOB_RETURN_IF_ERROR(deadline.Check(kStage));
      const std::string pointer = "/parameters/" + JsonPointerToken(name);
      if (!IsIdentifier(name)) {
        return InvalidArgument("\"" + name + "\" is not a name: use letters, digits and _, not starting with a digit",
                               pointer);
      }
      DOB_ASSIGN_OR_RETURN(auto range, DecodeInterval(value, pointer, number));
      problem.parameters.push_back({name, MemberPath("parameters", name), range.first, range.second});
      used.insert(name);
    }
  }
  if (const JsonNode* free = root.Find("free")) {
    DOB_ASSIGN_OR_RETURN(problem.free, DecodeFree(*free, number));
    if (used.count(problem.free->name) != 0) {
      return InvalidArgument("the free parameter \"" + problem.free->name + "\" has the name of a box parameter",
                             "/free/name");
    }
    used.insert(problem.free->name);
  }

  std::vector<std::string> names;  // ParseExpression's variables: the free parameter, then the named ones
  if (problem.free) names.push_back(problem.free->name);
  for (std::size_t j = 0; j < named; ++j) names.push_back(problem.parameters[j].name);
  const int num_variables = fv::kFirstParameter + static_cast<int>(named + anonymous);

  // Wire index i is the coefficient of s^(degree − i).
  std::vector<MultiPolynomial> descending;
  std::uint64_t work = 0;  // the expressions share one ExpressionLimits::max_work
  for (int i = 0; i <= degree; ++i) {
    const JsonNode& c = coefficients->items[static_cast<std::size_t>(i)];
    const std::string pointer = "/coefficients/" + std::to_string(i);
    DOB_RETURN_IF_ERROR(deadline.Check(kStage));
    switch (c.kind) {
      case JsonNode::Kind::kNumber: {
        DOB_ASSIGN_OR_RETURN(Rational v, DecodeNumber(c, pointer, number));
        descending.push_back(MultiPolynomial::Constant(num_variables, v));
        break;
      }
      case JsonNode::Kind::kString: {
        StatusOr<MultiPolynomial> p = ParseExpression(c.text, names, expression, &work, deadline);
        // A passed deadline is no fault of the field it happened in: no pointer.
        if (!p.ok() && p.status().code() == StatusCode::kDeadlineExceeded) return p.status();
        if (!p.ok()) return Status(p.status().code(), p.status().message(), pointer);
        descending.push_back(Embed(*p, problem.free.has_value(), num_variables));
        break;
      }
      case JsonNode::Kind::kArray: {
        DOB_ASSIGN_OR_RETURN(auto range, DecodeInterval(c, pointer, number));
        const int index = static_cast<int>(problem.parameters.size());
        problem.parameters.push_back(
            {FreshName(degree - i, used), FamilyProblem::CoefficientPath(degree - i), range.first, range.second});
        descending.push_back(MultiPolynomial::Variable(num_variables, fv::kFirstParameter + index));
        break;
      }
      default:
        return InvalidArgument("expected a number, an expression string such as \"3 + q1\" or an interval [min, max], got " +
                                   Kind(c),
                               pointer);
    }
  }
  problem.coefficients.assign(descending.rbegin(), descending.rend());
  return request;  // its meaning (a zero leading coefficient, ...) is core/family_problem.h's
}

StatusOr<FamilyRequest> DecodeFamilyRequest(std::string_view body, const FamilyDecodeLimits& limits,
                                            const Deadline& deadline) {
  DOB_RETURN_IF_ERROR(deadline.Check("the decoding of the family"));
  DOB_ASSIGN_OR_RETURN(JsonNode root, ParseJson(body, limits.decode.json));
  return DecodeFamilyRequest(root, limits, deadline);
}

}  // namespace dob
