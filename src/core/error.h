// Engine errors. The engine throws hb::Error; only capi/ turns it into an hb_status.
#pragma once
#include <stdexcept>
#include <string>

namespace hb {

// Mirrors the values of hb_status in the public header (capi/ checks this at compile time),
// so that the engine does not depend on the ABI.
enum class Status : int {
  Ok = 0,
  NullArgument = 1,
  InvalidArgument = 2,
  UnknownKey = 3,
  WrongType = 4,
  OutOfRange = 5,
  State = 6,
  NotImplemented = 7,
  NoResult = 8,
  OutOfMemory = 9,
  Cancelled = 10,
  MeshEmpty = 11,
  MeshNonFinite = 12,
  MeshIndex = 13,
  MeshDegenerate = 14,
  MeshNonManifold = 15,
  Classification = 16,
  Singularity = 17,
  Blocks = 18,
  Numerical = 19,
  Internal = 20
};

class Error : public std::runtime_error {
 public:
  Error(Status status, const std::string &message) : std::runtime_error(message), status_(status) {}
  Status status() const { return status_; }

 private:
  Status status_;
};

[[noreturn]] inline void fail(Status status, const std::string &message) { throw Error(status, message); }

}  // namespace hb
