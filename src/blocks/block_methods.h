// The block methods as one table, in priority order: each row says whether the method fits the
// domain (a typed refusal with its reason when it does not, decided before it builds anything)
// and lays its blocks out. The dispatcher (block_mesh.cpp) walks the rows; a new method is a
// new row.
//
// The refusal policy is the same for every row: a method that cannot lay its blocks out says so
// with a Refusal (Status::NotImplemented when nothing else fits), and the next row is tried; so
// does a method whose hexes stay inverted (Status::Blocks), unless it was forced (then its
// rejected structure is the stage's error). Any other error (a cancellation; an internal error)
// ends the dispatch with that error. Inside a method, an attempt that inverts may still be one of its
// own refusals: the stepped extrusion refuses an inverted extrusion, the ring tries its next
// section after an inverted one (their results on the test shapes depend on it).
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "blocks/block_mesh.h"

namespace hb {

struct Refusal {
  BlockMethod method = BlockMethod::None;
  std::string reason;  // may be empty: a method that says no more than its name
};

// What every method may read, the hex size resolved once (block_mesh.cpp).
struct BlockInputs {
  const TetMesh &mesh;
  const FrameField &field;
  const SingularityGraph &graph;
  const Params &params;  // the caller's (hex_size may be 0: derived)
  const Progress &progress;
  double hex_size;       // resolved once (> 0): the hex edge length every method uses
};

// Analysis more than one row needs, computed once per dispatch on first use (the consistent
// frames of a singularity-free field, its polycube map).
struct SharedAnalysis;

// A row's view of one dispatch: the inputs and the shared analysis.
class MethodContext {
 public:
  explicit MethodContext(const BlockInputs &in);
  ~MethodContext();
  const BlockInputs &in;
  SharedAnalysis &shared() const { return *shared_; }

 private:
  std::unique_ptr<SharedAnalysis> shared_;
};

using BlockLayout = std::variant<BlockMeshResult, Refusal>;

struct BlockMethodRow {
  BlockMethod id;
  const char *name;  // hb_block_method_name's text
  // Empty when the method fits; else why it does not.
  std::optional<Refusal> (*fits)(const MethodContext &);
  // The blocks, or a refusal found while laying them out.
  BlockLayout (*lay_out)(const MethodContext &);
  // false: tried only while no earlier row has produced a result (first fit wins).
  // true: tried also after an earlier competing row produced one; the better result is kept
  // (better_blocks). A result of a row that does not compete ends the dispatch.
  bool competes = false;
  // true: every block lies in one volume of a multi-volume mesh (TetMesh::tet_volume); the
  // other rows are refused on such a mesh (block_mesh.cpp).
  bool keeps_volumes = false;
};

// The rows in priority order.
const std::vector<BlockMethodRow> &block_method_rows();

// The row of a method, or null.
const BlockMethodRow *find_block_method(BlockMethod id);

// A method's result and, once a comparison asked for it, whether it keeps every sharp corner
// and feature edge of the mesh (structure/feature_fidelity.h): measured at most once per result.
struct RankedBlocks {
  BlockMeshResult blocks;
  std::optional<bool> keeps_features;
};

// Whether a is a better result than b for the mesh they fill: keeping every sharp corner and
// feature edge where b does not, then a higher minimum scaled Jacobian (beyond round-off), then
// fewer blocks.
bool better_blocks(const TetMesh &mesh, RankedBlocks &a, RankedBlocks &b);

}  // namespace hb
