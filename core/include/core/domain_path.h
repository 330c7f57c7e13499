// Domain paths: how core/ and solvers/ name the part of a problem that an error (Status::field)
// or a piece of evidence (a parameter's `origin`) is about, in the domain's own terms and
// independent of how the wire writes it (docs/ARCHITECTURE.md §2 and §5, habit 11).
//
// Grammar:   path := segment ("." segment)*      segment := name ("[s^" k "]" | "[" i "]")?
//   "plant.denominator[s^2]"  the coefficient of s^2 of the plant's denominator. The wire writes
//                             coefficient lists in descending powers, so the JSON pointer's index
//                             depends on the degree as written: proto/ knows it, core/ need not.
//   "at_g0[3]", "dob.denominator[0]"
//                             the item at index i of a list, in the list's own order.
//   "parameters.q1"           a named member; "plant", "dob.order", "margins.g0" name a field.
// Names are the request's field names (the wire and the domain share their vocabulary), and a
// member name is an identifier (letters, digits, _). A path never starts with "/": that is how
// proto/ tells a path from a JSON pointer it has already written (proto/wire_pointer.h).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace dob {

// "<polynomial>[s^<power>]": the coefficient of s^power of the polynomial at path `polynomial`.
std::string CoefficientPath(std::string_view polynomial, int power);

// "<list>[<index>]": an item of the list at path `list`.
std::string ItemPath(std::string_view list, std::size_t index);

// "<object>.<name>": a named member of the object at path `object`.
std::string MemberPath(std::string_view object, std::string_view name);

}  // namespace dob
