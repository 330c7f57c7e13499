// From domain paths to JSON pointers: the one place where a field named by core/ or solvers/
// (core/domain_path.h, "plant.denominator[s^2]") becomes the JSON pointer (RFC 6901) of the field
// as the request wrote it ("/plant/denominator/0"). Every exit that writes a Status or a
// parameter's origin onto the wire passes through here (docs/ARCHITECTURE.md §2).
//
// The wire writes coefficient lists in descending powers of s, so "[s^k]" becomes the index
// written degree − k: the mapping needs the degree each list was written with, WrittenDegrees.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/status.h"
#include "core/family_problem.h"
#include "core/model.h"

namespace dob {

// The degree each coefficient list of a request was written with, by the list's domain path
// ("plant.numerator", "coefficients"). The paths are views of string literals: the lists of a
// request have fixed names.
struct WrittenDegrees {
  std::vector<std::pair<std::string_view, int>> lists;
  const int* Of(std::string_view list) const;  // nullptr for a list not recorded
};

// The degrees of a decoded problem's lists: they are the written ones, since the written-degree
// rule (core/model.h CheckWrittenDegree, core/family_problem.h) refuses a zero leading coefficient.
WrittenDegrees WrittenDegreesOf(const DobProblem& problem);
WrittenDegrees WrittenDegreesOf(const FamilyProblem& problem);

// The JSON pointer of `path`: each name a token ("~" and "/" escaped), "[i]" the token i, "[s^k]"
// the token (written degree − k). A coefficient of a list not in `written`, or above its degree,
// maps to the list's own pointer (never to a wrong index). "" (the whole request) and a string
// that already is a pointer (it starts with "/") are returned unchanged. Cost O(path).
std::string WirePointer(std::string_view path, const WrittenDegrees& written);

// `status` with its field mapped by WirePointer and then prefixed with `prefix` (e.g. "/base" for
// a sweep's point, whose request sits under "base"); a status without a field keeps none.
Status WireStatus(const Status& status, const WrittenDegrees& written, std::string_view prefix = {});

}  // namespace dob
