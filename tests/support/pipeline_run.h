// The whole pipeline on one tet mesh, for the block suites: build_tet_mesh -> init_field ->
// smooth_field -> extract_graph -> mesh_blocks, with mesh_blocks' error kept (status, message)
// instead of thrown.
#pragma once
#include <string>

#include "blocks/block_mesh.h"
#include "core/error.h"
#include "graph/singularity_graph.h"
#include "mesh/mesh_input.h"
#include "mesh/tet_mesh.h"

namespace hbtest {

struct PipelineRun {
  hb::TetMesh mesh;
  hb::SingularityGraph graph;
  hb::BlockMeshResult blocks;
  hb::Status status = hb::Status::Ok;
  std::string message;
};

PipelineRun run_pipeline(const hb::MeshInput &in, const hb::Params &params = hb::Params());

}  // namespace hbtest
