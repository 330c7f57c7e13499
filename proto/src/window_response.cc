#include "proto/window_response.h"

#include <nlohmann/json.hpp>

#include "detail/answer_json.h"
#include "detail/exact_json.h"

namespace dob {
namespace {

using detail::Json;
using detail::Put;

constexpr const char* kRule =
    "the window's interval with the largest finite upper end; the unbounded one when no constraint bounds g0 from above";

// An exact set with what binds at each end: the intervals of ExactSetJson, each with
// "from_conditions" and "to_conditions".
StatusOr<Json> SetWithEnds(const StableSetInG0& set, detail::ExactFormsMemo& memo, const Deadline& deadline) {
  DOB_ASSIGN_OR_RETURN(Json out, detail::ExactSetJson(set, memo, deadline));
  for (std::size_t i = 0; i < set.intervals.size(); ++i) {
    const G0Interval& iv = set.intervals[i];
    Put(out[i], "from_conditions", detail::ConditionsJson(iv.from.conditions));
    Put(out[i], "to_conditions", iv.to ? detail::ConditionsJson(iv.to->conditions) : Json::array());
  }
  return out;
}

}  // namespace

StatusOr<std::string> EncodeWindowResult(const WindowResult& r, int indent, const Deadline& deadline) {
  constexpr const char* kStage = "the encoding of the response";
  DOB_RETURN_IF_ERROR(deadline.Check(kStage));
  detail::ExactFormsMemo memo;
  Json out = Json::object();
  DOB_ASSIGN_OR_RETURN(Json window, SetWithEnds(r.window, memo, deadline));
  Put(out, "window", std::move(window));
  if (r.Recommended() != nullptr) {
    // The window's last interval, already encoded above (its ends' exact forms from the memo).
    Json chosen = out["window"].back();
    chosen.erase("from_conditions");
    chosen.erase("to_conditions");
    Put(chosen, "rule", kRule);
    Put(out, "recommended", std::move(chosen));
  } else {
    Put(out, "recommended", nullptr);
  }
  Put(out, "exact", r.exact);
  Put(out, "window_is", r.exact ? "exact" : "subset");
  Put(out, "joint", r.joint);
  if (const Boundary* lower = r.box.set.LowerBound()) {
    DOB_ASSIGN_OR_RETURN(const detail::ExactFormsMemo::Entry* e, memo.Of(lower->value, deadline));
    Put(out, "g_lower", e->forms.value);
    Put(out, "g_lower_exact", e->forms.exact);
  } else {
    Put(out, "g_lower", nullptr);
    Put(out, "g_lower_exact", nullptr);
  }
  Json box = Json::object();
  DOB_ASSIGN_OR_RETURN(Json box_set, detail::ExactSetJson(r.box.set, memo, deadline));
  Put(box, "stable_set", std::move(box_set));
  Put(box, "exact", r.box.exact());
  Put(box, "conservative", r.box.conservative());
  detail::PutStanding(box, r.box.standing(), r.box.decided, r.box.undecided_reason);
  Put(out, "box", std::move(box));
  Json constraints = Json::array();
  for (const ConstraintSet& c : r.constraints) {
    Json one = Json::object();
    Put(one, "name", c.name);
    Put(one, "field", c.field);
    Put(one, "loop", LoopName(c.loop));
    DOB_ASSIGN_OR_RETURN(Json set, SetWithEnds(c.set, memo, deadline));
    Put(one, "stable_set", std::move(set));
    Put(one, "exact", c.exact);
    Put(one, "note", c.note.empty() ? Json(nullptr) : Json(c.note));
    constraints.push_back(std::move(one));
  }
  Put(out, "constraints", std::move(constraints));
  Put(out, "summary", r.Summary());
  Put(out, "elapsed_ms", r.elapsed_ms);
  DOB_RETURN_IF_ERROR(deadline.Check(kStage));
  return out.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace dob
