// Status strings, version, last error: the parts of the ABI that need no engine.
#include "capi/context.h"

extern "C" {

HB_API const char *hb_status_string(hb_status status) {
  switch (status) {
    case HB_STATUS_ENUM_MIN_:
    case HB_STATUS_ENUM_MAX_:
      break;
    case HB_OK: return "success";
    case HB_ERR_NULL_ARGUMENT: return "a required pointer argument is NULL";
    case HB_ERR_INVALID_ARGUMENT: return "invalid argument";
    case HB_ERR_UNKNOWN_KEY: return "unknown parameter or result key";
    case HB_ERR_WRONG_TYPE: return "the key holds a value of another type";
    case HB_ERR_OUT_OF_RANGE: return "parameter value out of range";
    case HB_ERR_STATE: return "stage called out of order";
    case HB_ERR_NOT_IMPLEMENTED: return "not implemented in this version";
    case HB_ERR_NO_RESULT: return "result not computed yet";
    case HB_ERR_OUT_OF_MEMORY: return "out of memory";
    case HB_ERR_CANCELLED: return "cancelled by the progress callback";
    case HB_ERR_MESH_EMPTY: return "the mesh has no node or no tetrahedron";
    case HB_ERR_MESH_NONFINITE: return "the mesh has a NaN or infinite coordinate";
    case HB_ERR_MESH_INDEX: return "a node index (of a tetrahedron, triangle or segment) is out of range";
    case HB_ERR_MESH_DEGENERATE: return "a tetrahedron is degenerate (repeated node or zero volume)";
    case HB_ERR_MESH_NONMANIFOLD: return "the mesh or its boundary is not manifold";
    case HB_ERR_CLASSIFICATION: return "the CAD classification does not match the mesh";
    case HB_ERR_SINGULARITY: return "the frame field has singularities no block structure can follow";
    case HB_ERR_BLOCKS: return "the block structure is not valid";
    case HB_ERR_NUMERICAL: return "a numerical method failed";
    case HB_ERR_INTERNAL: return "internal error";
  }
  return "unknown status";
}

HB_API const char *hb_last_error(const hb_context *ctx) {
  if (!ctx) return "no context (NULL)";
  return ctx->last_error.c_str();
}

HB_API const char *hb_version(void) {
#define HB_STR2(x) #x
#define HB_STR(x) HB_STR2(x)
  return HB_STR(HB_VERSION_MAJOR) "." HB_STR(HB_VERSION_MINOR) "." HB_STR(HB_VERSION_PATCH);
}

HB_API int hb_version_number(void) { return HB_VERSION_NUMBER; }

HB_API const char *hb_stage_name(hb_stage stage) {
  switch (stage) {
    case HB_STAGE_ENUM_MIN_:
    case HB_STAGE_ENUM_MAX_:
      break;
    case HB_STAGE_NONE: return "none";
    case HB_STAGE_MESH: return "mesh";
    case HB_STAGE_FIELD: return "field";
    case HB_STAGE_SMOOTH: return "smooth";
    case HB_STAGE_GRAPH: return "graph";
    case HB_STAGE_BLOCKS: return "blocks";
  }
  return "unknown";
}

HB_API const char *hb_block_method_name(int method) {
  switch (method) {
    case HB_BLOCKS_SWEEP: return "sweep";
    case HB_BLOCKS_RING: return "ring";
    case HB_BLOCKS_GRAPH_CELLS: return "graph cells";
    case HB_BLOCKS_STEPPED: return "stepped extrusion";
    case HB_BLOCKS_POLYCUBE: return "polycube";
    case HB_BLOCKS_BOUNDARY_POLYCUBE: return "boundary polycube";
    case HB_BLOCKS_TET_SPLIT: return "tet split";
    default: return "unknown";
  }
}

}  // extern "C"
