// libFuzzer harness: the whole request path, decode → analysis → encode, of POST /v1/g-lower
// (HandleGLower), POST /v1/family (HandleFamily) and POST /v1/window (HandleWindow) under a
// ServiceConfig with SMALL limits
// (fuzz_common.h: degree 8, 4 parameters, 200 ms deadline, 4 KiB bodies, 64-character numbers)
// so one input runs in milliseconds. Every input goes to every handler (a body meant for one is
// refused by the others' decoders at once, by an unknown field; a g-lower body is a window body).
//
// Invariants of each reply: status ∈ {200, 400, 413, 422, 504} (500 means an Internal Status —
// a fault of ours or a library exception we caught — and is a finding); the body is valid JSON
// (nlohmann); 200 is an application/json object, anything else an application/problem+json
// object whose "status" member equals the HTTP status.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "proto/response.h"
#include "server/family_handler.h"
#include "server/handlers.h"
#include "server/window_handler.h"

namespace {

// DOB_FUZZ_VERBOSE=1 prints each reply's status and the start of its body (to read a corpus).
const bool kVerbose = std::getenv("DOB_FUZZ_VERBOSE") != nullptr;

void CheckReply(const char* route, const dob::HttpReply& reply, std::string_view body) {
  if (kVerbose) std::fprintf(stderr, "%s %d %.160s\n", route, reply.status, reply.body.c_str());
  const std::string where = std::string(route) + " replied " + std::to_string(reply.status) + ": ";
  switch (reply.status) {
    case 200: case 400: case 413: case 422: case 504: break;
    default: dob::fuzz::Finding(where + "unexpected status; body " + reply.body, body);
  }
  const nlohmann::json j = nlohmann::json::parse(reply.body, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) dob::fuzz::Finding(where + "the reply is not valid JSON: " + reply.body, body);
  if (!j.is_object()) dob::fuzz::Finding(where + "the reply is not a JSON object: " + reply.body, body);
  if (reply.status == 200) {
    if (reply.content_type != dob::kJsonContentType) dob::fuzz::Finding(where + "content type " + reply.content_type, body);
  } else {
    if (reply.content_type != dob::kProblemContentType) dob::fuzz::Finding(where + "content type " + reply.content_type, body);
    const auto status = j.find("status");
    if (status == j.end() || !status->is_number_integer() || status->get<int>() != reply.status) {
      dob::fuzz::Finding(where + "the problem's status member differs: " + reply.body, body);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view body(reinterpret_cast<const char*>(data), size);
  static const dob::ServiceConfig config = [] {
    dob::ServiceConfig c = dob::fuzz::SmallServiceConfig();
    if (!c.Validate().ok()) dob::fuzz::Finding("the fuzz ServiceConfig is invalid", "");
    return c;
  }();
  const bool pretty = size % 2 == 1;  // both encoder layouts, deterministically per input
  CheckReply("/v1/g-lower", dob::HandleGLower(body, config, pretty), body);
  CheckReply("/v1/family", dob::HandleFamily(body, config, pretty), body);
  CheckReply("/v1/window", dob::HandleWindow(body, config, pretty), body);
  return 0;
}
