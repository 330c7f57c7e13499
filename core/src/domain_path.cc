#include "core/domain_path.h"

namespace dob {

std::string CoefficientPath(std::string_view polynomial, int power) {
  std::string out(polynomial);
  out.append("[s^").append(std::to_string(power)).append("]");
  return out;
}

std::string ItemPath(std::string_view list, std::size_t index) {
  std::string out(list);
  out.append("[").append(std::to_string(index)).append("]");
  return out;
}

std::string MemberPath(std::string_view object, std::string_view name) {
  std::string out(object);
  out.append(".").append(name);
  return out;
}

}  // namespace dob
