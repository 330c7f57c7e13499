// Status and StatusOr: how every module reports "could not run".
//
// Conventions (docs/ARCHITECTURE.md §5, habit 4): answers such as "unstable", "no finite g_lower" or
// "degree drop" are results, never a Status. A Status says the work could not be done:
// invalid input, a limit exceeded, a capability not available, a deadline, an internal fault.
// It lives at the bottom of the dependency chain (base/) so that every module above can return
// it without reaching past its room. `field` names the offending part of the request when one is
// known: core/ and solvers/ write a domain path (core/domain_path.h, "plant.denominator[s^2]");
// proto/ writes, and maps those paths to, the JSON pointer (RFC 6901) of the field as written,
// "/plant/denominator/0" (proto/wire_pointer.h). A pointer starts with "/", a path never does.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace dob {

enum class StatusCode {
  kOk,
  kInvalidArgument,   // malformed or semantically invalid input
  kLimitExceeded,     // a documented size/degree/parameter limit was exceeded
  kUnsupported,       // a valid request the engine cannot decide yet (e.g. structure not handled)
  kDeadlineExceeded,  // the per-request time limit ran out
  kInternal,          // a fault of ours or of a library we call
};

class Status {
 public:
  Status() = default;  // OK
  Status(StatusCode code, std::string message, std::string field = {})
      : code_(code), message_(std::move(message)), field_(std::move(field)) {}

  static Status Ok() { return {}; }
  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  const std::string& field() const { return field_; }

  // Returns a copy whose field is `prefix` + field(), for decoders that validate a sub-object
  // and then place the error (a JSON pointer) in the whole request.
  Status WithFieldPrefix(const std::string& prefix) const {
    return Status(code_, message_, prefix + field_);
  }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
  std::string field_;
};

inline Status InvalidArgument(std::string message, std::string field = {}) {
  return Status(StatusCode::kInvalidArgument, std::move(message), std::move(field));
}
inline Status LimitExceeded(std::string message, std::string field = {}) {
  return Status(StatusCode::kLimitExceeded, std::move(message), std::move(field));
}
inline Status Unsupported(std::string message, std::string field = {}) {
  return Status(StatusCode::kUnsupported, std::move(message), std::move(field));
}
inline Status InternalError(std::string message) {
  return Status(StatusCode::kInternal, std::move(message));
}

// Name of a code as it appears in logs and problem titles ("invalid argument", ...).
const char* StatusCodeName(StatusCode code);

// Either a value or a non-OK Status. Accessing value() of a failed StatusOr is a programming
// error (checked by assertion in debug builds).
template <class T>
class StatusOr {
 public:
  StatusOr(T value) : data_(std::move(value)) {}          // NOLINT: implicit by design
  StatusOr(Status status) : data_(std::move(status)) {}   // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(data_); }
  const Status& status() const {
    static const Status kOk;
    return ok() ? kOk : std::get<Status>(data_);
  }
  const T& value() const& { return std::get<T>(data_); }
  T& value() & { return std::get<T>(data_); }
  T&& value() && { return std::get<T>(std::move(data_)); }
  const T* operator->() const { return &std::get<T>(data_); }
  T* operator->() { return &std::get<T>(data_); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }

 private:
  std::variant<Status, T> data_;
};

}  // namespace dob

// Propagates a non-OK Status from an expression returning Status.
#define DOB_RETURN_IF_ERROR(expr)            \
  do {                                       \
    ::dob::Status dob_status_ = (expr);      \
    if (!dob_status_.ok()) return dob_status_; \
  } while (0)

#define DOB_CONCAT_INNER_(a, b) a##b
#define DOB_CONCAT_(a, b) DOB_CONCAT_INNER_(a, b)
// DOB_ASSIGN_OR_RETURN(auto x, Expr()): binds the value or returns the Status.
#define DOB_ASSIGN_OR_RETURN(lhs, expr)                                  \
  auto DOB_CONCAT_(dob_or_, __LINE__) = (expr);                          \
  if (!DOB_CONCAT_(dob_or_, __LINE__).ok())                              \
    return DOB_CONCAT_(dob_or_, __LINE__).status();                      \
  lhs = std::move(DOB_CONCAT_(dob_or_, __LINE__)).value()
