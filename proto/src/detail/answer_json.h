// Private to proto/: the members a g-lower answer (response.cc) and a sweep point (sweep.cc) share,
// written once, in the same forms and order. Defined in response.cc (Put here, inline: it is on
// every member of every answer).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "detail/exact_json.h"
#include "solvers/analyze.h"

namespace dob::detail {

// Appends a member the object does not have yet. ordered_json's operator[] first looks for the
// key among the members already there (a linear scan), needless for an answer built once,
// member by member, each key written once.
inline void Put(Json& object, const char* key, Json value) {
  auto& members = static_cast<std::vector<std::pair<const std::string, Json>>&>(object.get_ref<Json::object_t&>());
  members.emplace_back(key, std::move(value));
}

// An exact stable set: [{"from", "to", "from_exact", "to_exact"}], each endpoint's forms from
// `memo` (computed under `deadline` when new: DeadlineExceeded as ComputeExactForms).
StatusOr<Json> ExactSetJson(const StableSetInG0& set, ExactFormsMemo& memo, const Deadline& deadline);

// A numeric stable set: [{"from", "to"}], to = null for +∞.
Json NumericSetJson(const std::vector<NumericInterval>& set);

// A boundary condition: {"loop", "source", ..., "condition", "order", "description"} (docs/api.md
// "limited_by"), and a list of them.
Json ConditionJson(const BoundaryCondition& condition);
Json ConditionsJson(const std::vector<BoundaryCondition>& conditions);

// Whether the answer decides and what its set is: "stable_set_is", "decided", and
// "undecided_reason" when it does not decide.
void PutStanding(Json& out, SetStanding standing, bool decided, const std::string& undecided_reason);

}  // namespace dob::detail
