#include "proto/wire_pointer.h"

#include <charconv>

namespace dob {
namespace {

void AppendToken(std::string& out, std::string_view token) {
  out.push_back('/');
  if (token.find_first_of("~/") == std::string_view::npos) {  // the usual case: names are identifiers
    out.append(token);
    return;
  }
  for (char c : token) {
    if (c == '~') {
      out.append("~0");
    } else if (c == '/') {
      out.append("~1");
    } else {
      out.push_back(c);
    }
  }
}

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
  std::size_t pos = 0;
  while (pos < path.size()) {
    const std::size_t end = path.find_first_of(".[", pos);
    const std::size_t name_end = end == std::string_view::npos ? path.size() : end;
    AppendToken(out, path.substr(pos, name_end - pos));
    pos = name_end;
    if (pos < path.size() && path[pos] == '[') {
      const std::size_t close = path.find(']', pos);
      if (close == std::string_view::npos) break;  // not a path core/ writes: keep what was mapped
      const std::string_view inside = path.substr(pos + 1, close - pos - 1);
      if (inside.substr(0, 2) == "s^") {
        const int* degree = written.Of(path.substr(0, pos));
        const long long power = ParseIndex(inside.substr(2));
        if (degree != nullptr && power >= 0 && power <= *degree) AppendIndex(out, *degree - power);
      } else {
        out.push_back('/');
        out.append(inside);
      }
      pos = close + 1;
    }
    if (pos < path.size() && path[pos] == '.') ++pos;
  }
  return out;
}

Status WireStatus(const Status& status, const WrittenDegrees& written, std::string_view prefix) {
  if (status.field().empty()) return status;
  return Status(status.code(), status.message(), std::string(prefix) + WirePointer(status.field(), written));
}

}  // namespace dob
