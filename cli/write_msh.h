// A small writer of Gmsh MSH 4.1 ASCII files: nodes, one volume element type with one volume
// entity per group id, and optionally the boundary quadrangles with one surface entity per
// surface id, sharing the volume elements' nodes. Each entity is in the input's physical groups
// that hold it when the input has groups, else in one group of its own.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "input_mesh.h"

namespace hbcli {

struct MshVolumeMesh {
  const std::vector<double> *xyz = nullptr;   // 3 per node
  const int64_t *conn = nullptr;              // nodes_per_element per element, 0-based
  int64_t num_elements = 0;
  int element_type = 5;                       // Gmsh type: 4 tet, 5 hex
  int nodes_per_element = 8;
  std::vector<int32_t> group;                 // per element: volume entity / physical tag (>0)
  std::string group_prefix = "volume";        // physical names: "<prefix>_<tag>"
  // Boundary quadrangles (Gmsh type 3), 0-based node indices, and their surface ids (> 0).
  const std::vector<std::array<int64_t, 4>> *quads = nullptr;
  const std::vector<int32_t> *quad_surface = nullptr;
  std::string surface_prefix = "surface";     // physical names: "<prefix>_<tag>"
  // The input's physical groups (surfaces: of the quad_surface ids; volumes: of the group ids
  // when volume_groups_are_input); empty: one group per entity, named as above.
  const std::vector<PhysicalGroup> *input_groups = nullptr;
  bool volume_groups_are_input = true;        // false: the group ids are blocks
};

// Throws std::runtime_error when the file cannot be written.
void write_msh41(const std::string &path, const MshVolumeMesh &mesh);

}  // namespace hbcli
