#pragma once
// Typed errors for core/: a Status carries a code and a message a technician can act on;
// Expected<T> is a value or a Status. No exception crosses a core/ API.

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace hew {

enum class StatusCode {
  Ok,
  InvalidInput,  // malformed or inconsistent input (bad file, NaN, wrong units)
  Degenerate,    // data that cannot determine the answer (parallel axes, too few samples)
  NotConverged,  // an iterative method did not converge
  Cancelled,     // the user or a stop token ended the computation
  IoError,       // a file could not be read or written
  Internal       // a bug: should never happen
};

const char* statusCodeName(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status ok() { return {}; }
  static Status invalidInput(std::string m) { return {StatusCode::InvalidInput, std::move(m)}; }
  static Status degenerate(std::string m) { return {StatusCode::Degenerate, std::move(m)}; }
  static Status notConverged(std::string m) { return {StatusCode::NotConverged, std::move(m)}; }
  static Status cancelled(std::string m) { return {StatusCode::Cancelled, std::move(m)}; }
  static Status ioError(std::string m) { return {StatusCode::IoError, std::move(m)}; }
  static Status internal(std::string m) { return {StatusCode::Internal, std::move(m)}; }

  bool isOk() const { return code_ == StatusCode::Ok; }
  explicit operator bool() const { return isOk(); }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // "degenerate: rotation axes ..." — for logs and the CLI.
  std::string toString() const;

 private:
  StatusCode code_ = StatusCode::Ok;
  std::string message_;
};

// A value or the reason there is none.
template <typename T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : value_(std::move(value)) {}          // NOLINT
  Expected(Status status) : status_(std::move(status)) {}  // NOLINT

  bool hasValue() const { return value_.has_value(); }
  explicit operator bool() const { return hasValue(); }
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T& operator*() const& { return *value_; }
  T& operator*() & { return *value_; }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }
  // Ok when a value is held.
  const Status& status() const { return status_; }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace hew
