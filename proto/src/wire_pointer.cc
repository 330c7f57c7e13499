#include "proto/wire_pointer.h"

#include <charconv>

namespace dob {
namespace {

void AppendIndex(std::string& out, long long index) {
  char digits[24];
  const auto end = std::to_chars(digits, digits + sizeof digits, index).ptr;
  out.push_back('/');
  out.append(digits, end);
}

// A whole non-negative number, or −1 for anything else.
long long ParseIndex(std::string_view text) {
  long long v = -1;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size() || v < 0) return -1;
  return v;
}

}  // namespace

const int* WrittenDegrees::Of(std::string_view list) const {
  for (const auto& [name, degree] : lists) {
    if (name == list) return &degree;
  }
  return nullptr;
}

WrittenDegrees WrittenDegreesOf(const DobProblem& p) {
  return {{{"plant.numerator", p.plant.numerator.degree()},
           {"plant.denominator", p.plant.denominator.degree()},
           {"nominal.numerator", p.nominal.numerator.degree()},
           {"nominal.denominator", p.nominal.denominator.degree()},
           {"controller.numerator", p.controller.numerator.degree()},
           {"controller.denominator", p.controller.denominator.degree()}}};
}

WrittenDegrees WrittenDegreesOf(const FamilyProblem& p) { return {{{"coefficients", p.degree()}}}; }

std::string WirePointer(std::string_view path, const WrittenDegrees& written) {
  if (path.empty() || path.front() == '/') return std::string(path);
  std::string out;
  out.reserve(path.size() + 4);
  out.push_back('/');
  // One pass: an encoder maps an origin per parameter of every answer.
  for (std::size_t i = 0; i < path.size(); ++i) {
    switch (const char c = path[i]) {
      case '.': out.push_back('/'); break;
      case '~': out.append("~0"); break;  // RFC 6901 §3
      case '/': out.append("~1"); break;
      case '[': {
        const std::size_t close = path.find(']', i);
        if (close == std::string_view::npos) return out;  // not a path core/ writes: keep what was mapped
        const std::string_view inside = path.substr(i + 1, close - i - 1);
        if (inside.substr(0, 2) == "s^") {
          const int* degree = written.Of(path.substr(0, i));
          const long long power = ParseIndex(inside.substr(2));
          if (degree != nullptr && power >= 0 && power <= *degree) AppendIndex(out, *degree - power);
        } else {
          out.push_back('/');
          out.append(inside);
        }
        i = close;
        break;
      }
      default: out.push_back(c);
    }
  }
  return out;
}

Status WireStatus(const Status& status, const WrittenDegrees& written, std::string_view prefix) {
  if (status.field().empty()) return status;
  return Status(status.code(), status.message(), std::string(prefix) + WirePointer(status.field(), written));
}

}  // namespace dob
