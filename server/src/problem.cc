#include "server/problem.h"

#include <string>

namespace dob {

int HttpStatusFor(const Status& status) {
  switch (status.code()) {
    case StatusCode::kOk: return 200;
    case StatusCode::kInvalidArgument: return 400;
    case StatusCode::kLimitExceeded: return 422;
    case StatusCode::kUnsupported: return 422;
    case StatusCode::kDeadlineExceeded: return 504;
    case StatusCode::kInternal: return 500;
  }
  return 500;
}

ProblemType ProblemTypeFor(const Status& status, int http_status, std::string_view type) {
  std::string slug = StatusCodeName(status.code());
  for (char& c : slug) c = c == ' ' ? '-' : c;
  const char* title = "Invalid request";
  switch (status.code()) {
    case StatusCode::kOk: title = "OK"; break;
    case StatusCode::kInvalidArgument: title = "Invalid request"; break;
    case StatusCode::kLimitExceeded: title = "Limit exceeded"; break;
    case StatusCode::kUnsupported: title = "Not supported"; break;
    case StatusCode::kDeadlineExceeded: title = "Deadline exceeded"; break;
    case StatusCode::kInternal: title = "Internal error"; break;
  }
  // Transport-level answers keep their HTTP meaning in the title and the type: the transport
  // refused the request, no analysis did.
  struct TransportKind {
    int status;
    const char* slug;
    const char* title;
  };
  static constexpr TransportKind kTransport[] = {
      {400, nullptr, nullptr},  // a 400 keeps the Status's type (invalid-argument, ...)
      {404, "not-found", "Not found"},
      {405, "method-not-allowed", "Method not allowed"},
      {408, "request-timeout", "Request timeout"},
      {411, "length-required", "Length required"},
      {413, "payload-too-large", "Payload too large"},
      {415, "unsupported-media-type", "Unsupported media type"},
      {417, "expectation-failed", "Expectation failed"},
      {421, "misdirected-request", "Misdirected request"},
      {431, "header-fields-too-large", "Request header fields too large"},
      {503, "unavailable", "Service unavailable"},
      {505, "http-version-not-supported", "HTTP version not supported"},
  };
  for (const TransportKind& k : kTransport) {
    if (k.status == http_status && k.slug) slug = k.slug, title = k.title;
  }
  if (!type.empty()) slug = std::string(type);
  return {slug, title, http_status};
}

std::string EncodeProblem(const Status& status, int http_status, int indent, std::string_view type) {
  return EncodeProblemDocument(status, ProblemTypeFor(status, http_status, type), indent);
}


}  // namespace dob
