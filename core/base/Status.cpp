#include "base/Status.h"

namespace hew {

const char* statusCodeName(StatusCode code) {
  switch (code) {
    case StatusCode::Ok:
      return "ok";
    case StatusCode::InvalidInput:
      return "invalid input";
    case StatusCode::Degenerate:
      return "degenerate data";
    case StatusCode::NotConverged:
      return "not converged";
    case StatusCode::Cancelled:
      return "cancelled";
    case StatusCode::IoError:
      return "i/o error";
    case StatusCode::Internal:
      return "internal error";
  }
  return "unknown";
}

std::string Status::toString() const {
  if (isOk()) return "ok";
  return std::string(statusCodeName(code_)) + ": " + message_;
}

}  // namespace hew
