#include "pipeline_run.h"

#include "field/frame_field.h"
#include "smooth/smooth_field.h"

namespace hbtest {

PipelineRun run_pipeline(const hb::MeshInput &in, const hb::Params &params) {
  PipelineRun r;
  r.mesh = hb::build_tet_mesh(in, params, hb::Progress());
  const hb::FrameField init = hb::init_field(r.mesh, params, hb::Progress());
  const hb::SmoothResult sm = hb::smooth_field(r.mesh, init, params, hb::Progress());
  r.graph = hb::extract_graph(r.mesh, sm.frames, params, hb::Progress());
  try {
    r.blocks = hb::mesh_blocks(r.mesh, sm.frames, r.graph, params, hb::Progress());
  } catch (const hb::Error &e) {
    r.status = e.status();
    r.message = e.what();
  }
  return r;
}

}  // namespace hbtest
