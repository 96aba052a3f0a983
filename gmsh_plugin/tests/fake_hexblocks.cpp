// A stand-in for libhexblocks, for the Gmsh plugin tests only: it implements the public C ABI
// with synthetic results so that every path of the plugin can run before the real stages exist.
//   frames: rotation about z by an angle proportional to x;
//   graph:  two vertical singular lines (valence 3 and 5) through the bounding box;
//   blocks: a structured N x N x N grid of the bounding box (N = 3, or from HexSize), 2x2x2-hex blocks.
// HB_FAKE_MODE: "" (all succeed) | "blocks_ni" (hb_mesh_blocks NOT_IMPLEMENTED) |
//               "fail_smooth" (hb_smooth fails) | "reversed" (hexes with negative volume).
// HB_FAKE_REPORT=file: hb_init_field writes what the plugin passed in (counts) as JSON.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

struct hb_context;
typedef struct hb_context hb_context;
#include "hexblocks/hexblocks.h"

struct hb_context {
  std::string error;
  hb_stage stage = HB_STAGE_NONE;
  hb_progress_fn fn = nullptr;
  void *user = nullptr;
  std::map<int, int64_t> ints;
  std::map<int, double> doubles;
  std::vector<double> xyz;
  std::vector<int64_t> tets;
  std::vector<int32_t> dim, tag, triTag, segTag;
  std::vector<int64_t> tri, seg;
  std::vector<double> frames, lineXyz, hexXyz;
  std::vector<int64_t> lineOffsets, hexes;
  std::vector<int32_t> lineValence, hexBlock, hexClass;
};

namespace {
std::string mode()
{
  const char *m = std::getenv("HB_FAKE_MODE");
  return m ? m : "";
}
hb_status fail(hb_context *c, hb_status s, const char *msg)
{
  c->error = msg;
  return s;
}
void progress(hb_context *c, hb_stage s)
{
  if(!c->fn) return;
  for(int i = 0; i <= 4; i++) c->fn(c->user, s, i / 4., i == 2 ? nullptr : "fake work");
}
void bbox(const hb_context *c, double lo[3], double hi[3])
{
  for(int k = 0; k < 3; k++) {
    lo[k] = 1e300;
    hi[k] = -1e300;
  }
  for(std::size_t i = 0; i < c->xyz.size(); i++) {
    lo[i % 3] = std::fmin(lo[i % 3], c->xyz[i]);
    hi[i % 3] = std::fmax(hi[i % 3], c->xyz[i]);
  }
}
}  // namespace

extern "C" {
HB_API const char *hb_status_string(hb_status s) { return s == HB_OK ? "ok" : "fake failure"; }
HB_API const char *hb_last_error(const hb_context *c) { return c ? c->error.c_str() : "no context"; }
HB_API const char *hb_version(void) { return "0.1.0"; }
HB_API int hb_version_number(void) { return HB_VERSION_NUMBER; }
HB_API hb_status hb_create(hb_context **out)
{
  if(!out) return HB_ERR_NULL_ARGUMENT;
  *out = new hb_context;
  return HB_OK;
}
HB_API void hb_destroy(hb_context *c) { delete c; }
HB_API hb_status hb_get_stage(const hb_context *c, hb_stage *out)
{
  if(!c || !out) return HB_ERR_NULL_ARGUMENT;
  *out = c->stage;
  return HB_OK;
}
HB_API const char *hb_stage_name(hb_stage s)
{
  static const char *names[] = {"none", "mesh", "field", "smooth", "graph", "blocks"};
  return (s >= 0 && s <= 5) ? names[s] : "unknown";
}
HB_API const char *hb_block_method_name(int) { return "fake"; }
HB_API hb_status hb_set_progress_callback(hb_context *c, hb_progress_fn fn, void *user)
{
  c->fn = fn;
  c->user = user;
  return HB_OK;
}
HB_API hb_status hb_set_param_int(hb_context *c, hb_param k, int64_t v)
{
  if(k == HB_PARAM_SMOOTH_MAX_ITERATIONS && v < 0) return fail(c, HB_ERR_OUT_OF_RANGE, "negative");
  c->ints[k] = v;
  return HB_OK;
}
HB_API hb_status hb_get_param_int(const hb_context *c, hb_param k, int64_t *v)
{
  auto it = c->ints.find(k);
  *v = it == c->ints.end() ? 0 : it->second;
  return HB_OK;
}
HB_API hb_status hb_set_param_double(hb_context *c, hb_param k, double v)
{
  c->doubles[k] = v;
  return HB_OK;
}
HB_API hb_status hb_set_mesh(hb_context *c, int64_t n, const double *xyz, int64_t nt,
                             const int64_t *tets)
{
  if(n <= 0 || nt <= 0) return fail(c, HB_ERR_MESH_EMPTY, "empty mesh");
  c->xyz.assign(xyz, xyz + 3 * n);
  c->tets.assign(tets, tets + 4 * nt);
  c->stage = HB_STAGE_MESH;
  return HB_OK;
}
HB_API hb_status hb_set_node_classification(hb_context *c, const int32_t *dim, const int32_t *tag)
{
  const std::size_t n = c->xyz.size() / 3;
  c->dim.assign(dim, dim + n);
  c->tag.assign(tag, tag + n);
  return HB_OK;
}
HB_API hb_status hb_set_boundary_triangles(hb_context *c, int64_t n, const int64_t *tri,
                                           const int32_t *tag)
{
  c->tri.assign(tri, tri + 3 * n);
  c->triTag.assign(tag, tag + n);
  return HB_OK;
}
HB_API hb_status hb_set_feature_segments(hb_context *c, int64_t n, const int64_t *seg,
                                         const int32_t *tag)
{
  c->seg.assign(seg, seg + 2 * n);
  c->segTag.assign(tag, tag + n);
  return HB_OK;
}

HB_API hb_status hb_set_tet_volumes(hb_context *c, const int32_t *tag)
{
  return (c && tag) ? HB_OK : HB_ERR_NULL_ARGUMENT;
}
HB_API hb_status hb_init_field(hb_context *c)
{
  if(c->stage < HB_STAGE_MESH) return fail(c, HB_ERR_STATE, "no mesh");
  if(const char *report = std::getenv("HB_FAKE_REPORT")) {
    if(FILE *f = std::fopen(report, "w")) {
      int count[4] = {0, 0, 0, 0};
      for(int32_t d : c->dim)
        if(d >= 0 && d < 4) count[d]++;
      std::set<int32_t> surfaces(c->triTag.begin(), c->triTag.end());
      std::set<int32_t> curves(c->segTag.begin(), c->segTag.end());
      std::fprintf(f,
                   "{\"nodes\": %zu, \"tets\": %zu, \"classified\": %d, \"dim\": [%d, %d, %d, %d],"
                   " \"triangles\": %zu, \"surfaces\": %zu, \"segments\": %zu, \"curves\": %zu,"
                   " \"threads\": %lld, \"init_method\": %lld, \"smooth_iterations\": %lld}\n",
                   c->xyz.size() / 3, c->tets.size() / 4, c->dim.empty() ? 0 : 1, count[0],
                   count[1], count[2], count[3], c->triTag.size(), surfaces.size(),
                   c->segTag.size(), curves.size(), (long long)c->ints[HB_PARAM_NUM_THREADS],
                   (long long)c->ints[HB_PARAM_INIT_METHOD],
                   (long long)c->ints[HB_PARAM_SMOOTH_MAX_ITERATIONS]);
      std::fclose(f);
    }
  }
  progress(c, HB_STAGE_FIELD);
  const std::size_t n = c->xyz.size() / 3;
  c->frames.resize(4 * n);
  for(std::size_t i = 0; i < n; i++) {
    const double a = 0.5 * c->xyz[3 * i];  // half angle
    c->frames[4 * i] = std::cos(a);
    c->frames[4 * i + 1] = 0;
    c->frames[4 * i + 2] = 0;
    c->frames[4 * i + 3] = std::sin(a);
  }
  c->stage = HB_STAGE_FIELD;
  return HB_OK;
}
HB_API hb_status hb_smooth(hb_context *c)
{
  if(c->stage < HB_STAGE_FIELD) return fail(c, HB_ERR_STATE, "no field");
  if(mode() == "fail_smooth") return fail(c, HB_ERR_NUMERICAL, "fake: non-finite energy");
  progress(c, HB_STAGE_SMOOTH);
  c->stage = HB_STAGE_SMOOTH;
  return HB_OK;
}
HB_API hb_status hb_extract_graph(hb_context *c)
{
  if(c->stage < HB_STAGE_SMOOTH) return fail(c, HB_ERR_STATE, "no smooth field");
  progress(c, HB_STAGE_GRAPH);
  double lo[3], hi[3];
  bbox(c, lo, hi);
  c->lineOffsets = {0, 3, 5};
  c->lineValence = {3, 5};
  const double x1 = lo[0] + 0.3 * (hi[0] - lo[0]), x2 = lo[0] + 0.7 * (hi[0] - lo[0]);
  const double y = 0.5 * (lo[1] + hi[1]), zm = 0.5 * (lo[2] + hi[2]);
  c->lineXyz = {x1, y, lo[2], x1, y, zm, x1, y, hi[2], x2, y, lo[2], x2, y, hi[2]};
  c->stage = HB_STAGE_GRAPH;
  return HB_OK;
}
HB_API hb_status hb_mesh_blocks(hb_context *c)
{
  if(c->stage < HB_STAGE_GRAPH) return fail(c, HB_ERR_STATE, "no graph");
  if(mode() == "blocks_ni")
    return fail(c, HB_ERR_NOT_IMPLEMENTED, "fake: blocks not implemented");
  progress(c, HB_STAGE_BLOCKS);
  double lo[3], hi[3];
  bbox(c, lo, hi);
  int N = 3;
  const double hs = c->doubles[HB_PARAM_HEX_SIZE];
  if(hs > 0) N = std::max(1, (int)std::lround((hi[0] - lo[0]) / hs));
  const int P = N + 1;
  c->hexXyz.clear();
  c->hexClass.clear();
  for(int k = 0; k < P; k++)
    for(int j = 0; j < P; j++)
      for(int i = 0; i < P; i++) {
        const double t[3] = {double(i) / N, double(j) / N, double(k) / N};
        for(int d = 0; d < 3; d++) c->hexXyz.push_back(lo[d] + t[d] * (hi[d] - lo[d]));
        // the number of grid faces the node is on: 0 inside, 1 surface, 2 curve, 3 corner
        const int onFaces = (i == 0 || i == N) + (j == 0 || j == N) + (k == 0 || k == N);
        c->hexClass.push_back(onFaces == 0 ? HB_HEX_NODE_BLOCK_INTERIOR : onFaces + 1);
      }
  auto id = [P](int i, int j, int k) { return (int64_t)(i + P * (j + P * k)); };
  const bool reversed = mode() == "reversed";
  c->hexes.clear();
  c->hexBlock.clear();
  for(int k = 0; k < N; k++)
    for(int j = 0; j < N; j++)
      for(int i = 0; i < N; i++) {
        int64_t h[8] = {id(i, j, k),         id(i + 1, j, k),     id(i + 1, j + 1, k),
                        id(i, j + 1, k),     id(i, j, k + 1),     id(i + 1, j, k + 1),
                        id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        if(reversed) {  // swap the bottom and the top faces: negative volume
          for(int q = 0; q < 4; q++) std::swap(h[q], h[q + 4]);
        }
        c->hexes.insert(c->hexes.end(), h, h + 8);
        c->hexBlock.push_back((i / 2) + 2 * ((j / 2) + 2 * (k / 2)));
      }
  c->stage = HB_STAGE_BLOCKS;
  return HB_OK;
}
// The fake's hexes take the positions given as they are: it has no passes to run.
HB_API hb_status hb_refit_hex_nodes(hb_context *c, const double *xyz)
{
  if(!c || !xyz) return HB_ERR_NULL_ARGUMENT;
  if(c->stage < HB_STAGE_BLOCKS) return fail(c, HB_ERR_STATE, "no blocks");
  for(size_t i = 0; i < c->hexXyz.size(); i++) c->hexXyz[i] = xyz[i];
  return HB_OK;
}

HB_API hb_status hb_get_result_int(const hb_context *c, hb_result k, int64_t *v)
{
  if(k == HB_RESULT_NUM_HEXES && c->stage >= HB_STAGE_BLOCKS) {
    *v = (int64_t)(c->hexes.size() / 8);
    return HB_OK;
  }
  return HB_ERR_NO_RESULT;
}
HB_API hb_status hb_get_result_double(const hb_context *, hb_result, double *)
{
  return HB_ERR_NO_RESULT;
}
HB_API hb_status hb_get_array_double(const hb_context *c, hb_array k, const double **d, int64_t *n)
{
  const std::vector<double> *v = nullptr;
  if(k == HB_ARRAY_FRAMES && c->stage >= HB_STAGE_FIELD) v = &c->frames;
  if(k == HB_ARRAY_LINE_XYZ && c->stage >= HB_STAGE_GRAPH) v = &c->lineXyz;
  if(k == HB_ARRAY_HEX_NODE_XYZ && c->stage >= HB_STAGE_BLOCKS) v = &c->hexXyz;
  if(!v) return HB_ERR_NO_RESULT;
  *d = v->data();
  *n = (int64_t)v->size();
  return HB_OK;
}
HB_API hb_status hb_get_array_int32(const hb_context *c, hb_array k, const int32_t **d, int64_t *n)
{
  const std::vector<int32_t> *v = nullptr;
  if(k == HB_ARRAY_LINE_VALENCE && c->stage >= HB_STAGE_GRAPH) v = &c->lineValence;
  if(k == HB_ARRAY_HEX_BLOCK && c->stage >= HB_STAGE_BLOCKS) v = &c->hexBlock;
  if(k == HB_ARRAY_HEX_NODE_CLASS && c->stage >= HB_STAGE_BLOCKS) v = &c->hexClass;
  // Like a library older than HB_ARRAY_HEX_NODE_ENTITY: the plugin then projects nothing.
  if(k == HB_ARRAY_HEX_NODE_ENTITY || k == HB_ARRAY_HEX_VOLUME) return HB_ERR_UNKNOWN_KEY;
  if(!v) return HB_ERR_NO_RESULT;
  *d = v->data();
  *n = (int64_t)v->size();
  return HB_OK;
}
HB_API hb_status hb_get_array_int64(const hb_context *c, hb_array k, const int64_t **d, int64_t *n)
{
  const std::vector<int64_t> *v = nullptr;
  if(k == HB_ARRAY_LINE_OFFSETS && c->stage >= HB_STAGE_GRAPH) v = &c->lineOffsets;
  if(k == HB_ARRAY_HEXES && c->stage >= HB_STAGE_BLOCKS) v = &c->hexes;
  if(!v) return HB_ERR_NO_RESULT;
  *d = v->data();
  *n = (int64_t)v->size();
  return HB_OK;
}
}  // extern "C"
