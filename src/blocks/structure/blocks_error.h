// A block structure refused (Status::Blocks) with the structure itself: what was built, for
// the user to inspect where it went wrong (capi/ keeps it as the "rejected blocks").
#pragma once
#include <memory>
#include <string>

#include "blocks/block_mesh.h"
#include "core/error.h"

namespace hb {

class BlocksError : public Error {
 public:
  // Shared, so that copying the exception (as throwing may) does not copy the mesh.
  BlocksError(const std::string &message, BlockMeshResult rejected)
      : Error(Status::Blocks, message), rejected_(std::make_shared<const BlockMeshResult>(std::move(rejected))) {}
  const std::shared_ptr<const BlockMeshResult> &rejected() const { return rejected_; }

 private:
  std::shared_ptr<const BlockMeshResult> rejected_;
};

// Throws BlocksError: refuses `rejected` and hands it over.
[[noreturn]] inline void reject_blocks(const std::string &message, BlockMeshResult rejected) {
  throw BlocksError(message, std::move(rejected));
}

}  // namespace hb
