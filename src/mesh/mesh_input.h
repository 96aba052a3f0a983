// The mesh as handed over through the ABI (copied), before validation.
#pragma once
#include <cstdint>
#include <vector>

namespace hb {

struct MeshInput {
  std::vector<double> xyz;        // 3 per node
  std::vector<int64_t> tets;      // 4 per tet, 0-based
  // Optional CAD classification (empty when absent).
  std::vector<int32_t> node_dim;  // per node: 0 point, 1 curve, 2 surface, 3 volume
  std::vector<int32_t> node_tag;  // per node: tag of that entity
  std::vector<int64_t> tri;       // 3 per boundary triangle
  std::vector<int32_t> tri_tag;   // CAD surface tag per triangle
  std::vector<int64_t> seg;       // 2 per feature segment
  std::vector<int32_t> seg_tag;   // CAD curve tag per segment

  int64_t num_nodes() const { return int64_t(xyz.size() / 3); }
  int64_t num_tets() const { return int64_t(tets.size() / 4); }
  bool has_classification() const { return !node_dim.empty(); }
};

}  // namespace hb
