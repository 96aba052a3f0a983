// Plugin(HexBlocks) for Gmsh 4.8.4. See HexBlocksPlugin.h and gmsh_plugin/README.md.
//
// run() is transactional: it reads the model, runs the engine through the C ABI, copies every
// result out of the engine, writes the optional VTK file, and only then changes the model (views,
// a new hexahedral volume). Any failure before that point leaves the model exactly as it was.
#include "GmshConfig.h"

#include "HexBlocksPlugin.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <csignal>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>
#include <utility>
#include <vector>

#include "CadProjection.h"
#include "CommandLine.h"  // GetGmshVersion()
#include "Context.h"
#include "GEdge.h"
#include "GFace.h"
#include "GModel.h"
#include "GRegion.h"
#include "GVertex.h"
#include "GmshDefines.h"
#include "GmshMessage.h"
#include "GmshVersion.h"
#include "MHexahedron.h"
#include "MLine.h"
#include "MTetrahedron.h"
#include "MTriangle.h"
#include "MVertex.h"
#include "PView.h"
#include "PViewData.h"
#include "PViewDataList.h"
#include "discreteRegion.h"

// Early versions of hexblocks.h name hb_context in hb_last_error() before its typedef; declaring
// it first is valid C++ (a repeated identical typedef) and harmless once the header is fixed.
struct hb_context;
typedef struct hb_context hb_context;
#include "hexblocks/hexblocks.h"

#define HB_STR2(x) #x
#define HB_STR(x) HB_STR2(x)
#define HB_PLUGIN_VERSION_STRING \
  HB_STR(HB_VERSION_MAJOR) "." HB_STR(HB_VERSION_MINOR) "." HB_STR(HB_VERSION_PATCH)

// ------------------------------------------------------------------ options
namespace {

enum NumberOption {
  OPT_STAGE,
  OPT_INIT_METHOD,
  OPT_FEATURE_ANGLE,
  OPT_SMOOTH_ITERATIONS,
  OPT_HEX_SIZE,
  OPT_NUM_THREADS,
  OPT_CREATE_VIEWS,
  OPT_KEEP_TETS,
  OPT_VOLUME,
  OPT_PROJECT_ON_CAD,
  OPT_NUMBER_COUNT
};
enum StringOption { OPT_VTK_FILE, OPT_STRING_COUNT };

// Values persist between runs (Gmsh's plugin idiom: the "def" field is the current value).
StringXNumber HexBlocksOptions_Number[OPT_NUMBER_COUNT] = {
  {GMSH_FULLRC, "Stage", nullptr, 4.,
   "Last stage to run: 1 frame field, 2 smoothing, 3 singularity graph, 4 blocks and hexahedra"},
  {GMSH_FULLRC, "InitMethod", nullptr, 0.,
   "Frame field initialisation: 0 advancing front, 1 nearest boundary frame, "
   "2 advancing front with quadratic selection (reference, slow)"},
  {GMSH_FULLRC, "FeatureAngle", nullptr, 30.,
   "Dihedral angle in degrees (0-180) that makes a mesh edge a feature, used only when the "
   "surface mesh does not carry a CAD classification"},
  {GMSH_FULLRC, "SmoothIterations", nullptr, 200.,
   "Maximum number of L-BFGS iterations of the smoothing stage"},
  {GMSH_FULLRC, "HexSize", nullptr, 0.,
   "Target hexahedron edge length; 0 = derived from the tetrahedron sizes"},
  {GMSH_FULLRC, "NumThreads", nullptr, 0.,
   "Threads used by HexBlocks; 0 = Gmsh's own thread count (General.NumThreads)"},
  {GMSH_FULLRC, "CreateViews", nullptr, 1.,
   "1: show the results as views (frame axes, singular lines, block ids); 0: no views"},
  {GMSH_FULLRC, "KeepTets", nullptr, 1.,
   "1: keep the tetrahedra; 0: delete them once the hexahedral volume has been created"},
  {GMSH_FULLRC, "Volume", nullptr, -1.,
   "Tag of the volume to convert; -1 = every volume meshed with tetrahedra"},
  {GMSH_FULLRC, "ProjectOnCAD", nullptr, 1.,
   "1: move the boundary nodes of the hexahedra onto the exact CAD surfaces, curves and points "
   "(where the entity is not discrete, the move is small and no hexahedron gets worse than the "
   "worst one before); 0: keep them on the faceted boundary of the tetrahedra"},
};

StringXString HexBlocksOptions_String[OPT_STRING_COUNT] = {
  {GMSH_FULLRC, "VTKFile", nullptr, "",
   "If not empty, also write the results (frames or hexahedra) to this legacy VTK file"},
};

// -------------------------------------------------------------------- errors
std::string format(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char *fmt, ...)
{
  char buf[2048];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof(buf), fmt, args);
  va_end(args);
  return buf;
}

// A failure that aborts the run before the model is changed.
struct PluginError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void check(const hb_context *ctx, hb_status status, const char *call)
{
  if(status == HB_OK) return;
  const char *detail = hb_last_error(ctx);
  throw PluginError(format("%s failed (%s): %s", call, hb_status_string(status),
                           (detail && *detail) ? detail : "no details"));
}

struct ContextDeleter {
  void operator()(hb_context *ctx) const { hb_destroy(ctx); }
};
using ContextPtr = std::unique_ptr<hb_context, ContextDeleter>;

// Plugin-side options: integers in a range, checked before anything runs.
int64_t integerOption(NumberOption opt, int64_t lo, int64_t hi)
{
  const StringXNumber &o = HexBlocksOptions_Number[opt];
  const double v = o.def;
  if(!std::isfinite(v) || std::floor(v) != v || v < double(lo) || v > double(hi))
    throw PluginError(format("option %s = %g: expected an integer from %lld to %lld", o.str, v,
                             (long long)lo, (long long)hi));
  return (int64_t)v;
}

// Engine options: only checked to be integers here; the engine checks its own ranges.
int64_t engineIntegerOption(NumberOption opt)
{
  return integerOption(opt, -(int64_t(1) << 52), int64_t(1) << 52);
}

// ------------------------------------------------------------- reading the model
struct MeshData {
  std::vector<GRegion *> regions;
  std::vector<MVertex *> nodes;       // index -> Gmsh node
  std::vector<double> xyz;            // 3 per node
  std::vector<int64_t> tets;          // 4 per tet, 0-based
  std::vector<int32_t> dim, tag;      // CAD classification per node
  std::vector<int64_t> tri;           // boundary triangles, 3 each
  std::vector<int32_t> triTag;
  std::vector<int64_t> seg;           // feature segments, 2 each
  std::vector<int32_t> segTag;
  bool classified = false;            // tri/dim/tag/seg are consistent and passed to the engine
  std::size_t numBoundaryFaces = 0;
};

using FaceKey = std::array<int64_t, 3>;

FaceKey faceKey(int64_t a, int64_t b, int64_t c)
{
  FaceKey k = {a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

MeshData readModel(GModel *m, int volumeTag)
{
  MeshData d;
  bool volumeFound = false;
  for(auto it = m->firstRegion(); it != m->lastRegion(); ++it) {
    GRegion *gr = *it;
    if(volumeTag >= 0 && gr->tag() != volumeTag) continue;
    volumeFound = true;
    if(gr->tetrahedra.empty()) {
      if(volumeTag >= 0)
        throw PluginError(format("volume %d has no tetrahedra (mesh it in 3D first)", volumeTag));
      continue;
    }
    if(gr->getNumMeshElements() != gr->tetrahedra.size())
      throw PluginError(format("volume %d also has non-tetrahedral elements; HexBlocks needs a "
                               "purely tetrahedral mesh",
                               gr->tag()));
    d.regions.push_back(gr);
  }
  if(volumeTag >= 0 && !volumeFound)
    throw PluginError(format("the model has no volume %d", volumeTag));
  if(d.regions.empty())
    throw PluginError("the model has no tetrahedra: mesh it in 3D first (Mesh 3)");

  std::unordered_map<MVertex *, int64_t> index;
  std::vector<int32_t> nodeRegion;
  auto nodeIndex = [&](MVertex *v, GRegion *gr) -> int64_t {
    auto ins = index.emplace(v, (int64_t)d.nodes.size());
    if(ins.second) {
      d.nodes.push_back(v);
      d.xyz.push_back(v->x());
      d.xyz.push_back(v->y());
      d.xyz.push_back(v->z());
      GEntity *ge = v->onWhat();
      d.dim.push_back(ge ? ge->dim() : 3);
      d.tag.push_back(ge ? ge->tag() : gr->tag());
      nodeRegion.push_back(gr->tag());
    }
    return ins.first->second;
  };
  for(GRegion *gr : d.regions) {
    d.tets.reserve(d.tets.size() + 4 * gr->tetrahedra.size());
    for(MTetrahedron *t : gr->tetrahedra)
      for(int i = 0; i < 4; i++) d.tets.push_back(nodeIndex(t->getVertex(i), gr));
  }

  // Boundary faces of the tetrahedra: the faces that belong to exactly one tetrahedron.
  const std::size_t nt = d.tets.size() / 4;
  std::vector<FaceKey> faces;
  faces.reserve(4 * nt);
  static const int tetFace[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  for(std::size_t t = 0; t < nt; t++)
    for(const auto &f : tetFace)
      faces.push_back(faceKey(d.tets[4 * t + f[0]], d.tets[4 * t + f[1]], d.tets[4 * t + f[2]]));
  std::sort(faces.begin(), faces.end());
  std::vector<FaceKey> boundary;
  for(std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while(j < faces.size() && faces[j] == faces[i]) j++;
    if(j - i == 1) boundary.push_back(faces[i]);
    i = j;
  }
  d.numBoundaryFaces = boundary.size();
  std::vector<char> onBoundary(d.nodes.size(), 0);
  for(const FaceKey &f : boundary)
    for(int64_t v : f) onBoundary[v] = 1;

  // Classified boundary triangles: each boundary face must be listed exactly once.
  std::vector<char> matched(boundary.size(), 0);
  bool consistent = true;
  for(auto it = m->firstFace(); it != m->lastFace() && consistent; ++it) {
    GFace *gf = *it;
    for(MTriangle *t : gf->triangles) {
      int64_t v[3];
      bool inMesh = true;
      for(int i = 0; i < 3; i++) {
        auto f = index.find(t->getVertex(i));
        if(f == index.end()) {
          inMesh = false;
          break;
        }
        v[i] = f->second;
      }
      if(!inMesh) continue;
      const FaceKey k = faceKey(v[0], v[1], v[2]);
      auto pos = std::lower_bound(boundary.begin(), boundary.end(), k);
      if(pos == boundary.end() || *pos != k) continue;  // an inner surface between volumes
      char &seen = matched[pos - boundary.begin()];
      if(seen) {
        consistent = false;
        break;
      }
      seen = 1;
      d.tri.insert(d.tri.end(), v, v + 3);
      d.triTag.push_back(gf->tag());
    }
  }
  const std::size_t numMatched = std::count(matched.begin(), matched.end(), 1);
  if(consistent && numMatched == boundary.size()) {
    // Nodes on inner surfaces/curves between volumes are inner nodes of the tet mesh.
    for(std::size_t i = 0; i < d.nodes.size(); i++) {
      if(!onBoundary[i] && d.dim[i] < 3) {
        d.dim[i] = 3;
        d.tag[i] = nodeRegion[i];
      }
      if(onBoundary[i] && d.dim[i] == 3) consistent = false;  // unclassified boundary node
    }
  }
  else
    consistent = false;

  if(consistent) {
    for(auto it = m->firstEdge(); it != m->lastEdge(); ++it) {
      GEdge *ge = *it;
      for(MLine *l : ge->lines) {
        auto a = index.find(l->getVertex(0)), b = index.find(l->getVertex(1));
        if(a == index.end() || b == index.end()) continue;
        if(!onBoundary[a->second] || !onBoundary[b->second]) continue;
        d.seg.push_back(a->second);
        d.seg.push_back(b->second);
        d.segTag.push_back(ge->tag());
      }
    }
    d.classified = true;
  }
  else {
    Msg::Warning("Plugin(HexBlocks): the surface mesh does not match the boundary of the "
                 "tetrahedra (%zu of %zu boundary faces classified); HexBlocks will find the "
                 "features from FeatureAngle",
                 numMatched, boundary.size());
    d.tri.clear();
    d.triTag.clear();
  }
  return d;
}

// ------------------------------------------------------------------ the engine
struct Results {
  int stagesDone = 0;                  // plugin numbering: 1 field ... 4 blocks
  std::string notImplemented;          // name of the stage that stopped the pipeline, if any
  std::string framesStage;             // "field" or "smooth"
  std::vector<double> frames;          // 4 per node
  bool haveGraph = false;
  std::vector<int64_t> lineOffsets;
  std::vector<double> lineXyz;
  std::vector<int32_t> lineValence;
  bool haveHexes = false;
  std::vector<double> hexXyz;
  std::vector<int64_t> hexes;
  std::vector<int32_t> hexBlock;
  std::vector<int32_t> hexClass;       // HB_ARRAY_HEX_NODE_CLASS
  std::vector<int32_t> hexEntity;      // HB_ARRAY_HEX_NODE_ENTITY; empty from an older library
  std::vector<CadNode> hexOnCad;       // per hex node, the CAD entity it was projected onto
};

// Ctrl-C (SIGINT) cancels the engine: Gmsh 4.8.4 has no abort signal of its own that a plugin
// could see (see README.md, "Cancelling"). The handler only sets this flag; the progress
// callback, which the engine calls from its own thread, turns it into a cancellation.
volatile std::sig_atomic_t sigintSeen = 0;
extern "C" void hexblocksOnSigint(int) { sigintSeen = 1; }

// Installs the handler for the engine run and restores the previous disposition after it.
// SA_RESETHAND: a second Ctrl-C gets the default action (ends the process) if a stage does not
// report progress soon enough. A host that ignores SIGINT (a background job) keeps ignoring it.
class SigintCancel {
public:
  SigintCancel()
  {
    sigintSeen = 0;
    if(sigaction(SIGINT, nullptr, &_old) != 0 || _old.sa_handler == SIG_IGN) return;
    struct sigaction sa = {};
    sa.sa_handler = hexblocksOnSigint;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    _installed = sigaction(SIGINT, &sa, nullptr) == 0;
  }
  ~SigintCancel()
  {
    if(_installed) sigaction(SIGINT, &_old, nullptr);
  }
  SigintCancel(const SigintCancel &) = delete;
  SigintCancel &operator=(const SigintCancel &) = delete;

private:
  struct sigaction _old = {};
  bool _installed = false;
};

struct ProgressState {
  std::thread::id owner = std::this_thread::get_id();
  int lastPercent = -1;
};

extern "C" int hexblocksProgress(void *user, hb_stage stage, double fraction, const char *message)
{
  if(sigintSeen) return 1;
  try {
    auto *ps = static_cast<ProgressState *>(user);
    // Msg's progress and status bar are for the main thread only.
    if(!ps || std::this_thread::get_id() != ps->owner || !std::isfinite(fraction)) return 0;
    const int percent = (int)std::lround(100. * std::min(1., std::max(0., fraction)));
    if(percent == ps->lastPercent) return 0;
    ps->lastPercent = percent;
    const char *what = (message && *message) ? message : "running";
    Msg::ProgressMeter(percent, true, "HexBlocks %s: %s", hb_stage_name(stage), what);
    Msg::StatusBar(false, "HexBlocks %s %d%%: %s", hb_stage_name(stage), percent, what);
  } catch(...) {
    // nothing may cross back into the C library
  }
  return 0;
}

template <class T>
using ArrayGetter = hb_status (*)(const hb_context *, hb_array, const T **, int64_t *);

template <class T>
std::vector<T> copyArray(const hb_context *ctx, ArrayGetter<T> get, hb_array key, const char *name)
{
  const T *data = nullptr;
  int64_t count = 0;
  check(ctx, get(ctx, key, &data, &count), name);
  if(count < 0 || (count > 0 && !data))
    throw PluginError(format("%s returned an invalid array (count %lld)", name, (long long)count));
  return std::vector<T>(data, data + count);
}

// Runs one stage; false when it is not implemented (the pipeline stops there).
bool runStage(hb_context *ctx, hb_status (*stage)(hb_context *), hb_stage id, const char *call,
              ProgressState &ps)
{
  Msg::Info("HexBlocks: %s stage...", hb_stage_name(id));
  ps.lastPercent = -1;
  Msg::StartProgressMeter(100);
  const hb_status status = stage(ctx);
  Msg::StopProgressMeter();
  if(status == HB_ERR_CANCELLED && sigintSeen)
    throw PluginError(format("cancelled by Ctrl-C (SIGINT) during the %s stage", hb_stage_name(id)));
  if(status == HB_ERR_NOT_IMPLEMENTED) {
    const char *detail = hb_last_error(ctx);
    Msg::Warning("Plugin(HexBlocks): the %s stage is not implemented in this version of "
                 "HexBlocks (%s): the pipeline stops there; the results of the stages that ran "
                 "are shown, no hexahedra are created",
                 hb_stage_name(id), (detail && *detail) ? detail : "no details");
    return false;
  }
  check(ctx, status, call);
  return true;
}

void logInt(const hb_context *ctx, hb_result key, const char *label)
{
  int64_t v = 0;
  if(hb_get_result_int(ctx, key, &v) == HB_OK) Msg::Info("HexBlocks:   %s: %lld", label, (long long)v);
}
void logDouble(const hb_context *ctx, hb_result key, const char *label)
{
  double v = 0.;
  if(hb_get_result_double(ctx, key, &v) == HB_OK) Msg::Info("HexBlocks:   %s: %g", label, v);
}

Results runEngine(const MeshData &d, int stageWanted, int numThreads)
{
  Results r;
  hb_context *raw = nullptr;
  check(nullptr, hb_create(&raw), "hb_create");
  ContextPtr ctx(raw);
  ProgressState ps;
  check(ctx.get(), hb_set_progress_callback(ctx.get(), hexblocksProgress, &ps),
        "hb_set_progress_callback");

  check(ctx.get(), hb_set_param_int(ctx.get(), HB_PARAM_NUM_THREADS, numThreads), "NumThreads");
  check(ctx.get(),
        hb_set_param_int(ctx.get(), HB_PARAM_INIT_METHOD, engineIntegerOption(OPT_INIT_METHOD)),
        "InitMethod");
  check(ctx.get(),
        hb_set_param_double(ctx.get(), HB_PARAM_FEATURE_ANGLE,
                            HexBlocksOptions_Number[OPT_FEATURE_ANGLE].def),
        "FeatureAngle");
  check(ctx.get(),
        hb_set_param_int(ctx.get(), HB_PARAM_SMOOTH_MAX_ITERATIONS,
                         engineIntegerOption(OPT_SMOOTH_ITERATIONS)),
        "SmoothIterations");
  check(ctx.get(),
        hb_set_param_double(ctx.get(), HB_PARAM_HEX_SIZE, HexBlocksOptions_Number[OPT_HEX_SIZE].def),
        "HexSize");

  const int64_t n = (int64_t)d.nodes.size(), nt = (int64_t)(d.tets.size() / 4);
  check(ctx.get(), hb_set_mesh(ctx.get(), n, d.xyz.data(), nt, d.tets.data()), "hb_set_mesh");
  if(d.classified) {
    check(ctx.get(), hb_set_node_classification(ctx.get(), d.dim.data(), d.tag.data()),
          "hb_set_node_classification");
    check(ctx.get(),
          hb_set_boundary_triangles(ctx.get(), (int64_t)d.triTag.size(), d.tri.data(),
                                    d.triTag.data()),
          "hb_set_boundary_triangles");
    if(!d.segTag.empty())
      check(ctx.get(),
            hb_set_feature_segments(ctx.get(), (int64_t)d.segTag.size(), d.seg.data(),
                                    d.segTag.data()),
            "hb_set_feature_segments");
  }
  Msg::Info("HexBlocks: %lld nodes, %lld tetrahedra, %zu boundary triangles%s", (long long)n,
            (long long)nt, d.numBoundaryFaces, d.classified ? " (CAD-classified)" : "");

  struct StageCall {
    hb_status (*fn)(hb_context *);
    hb_stage id;
    const char *call;
  };
  const StageCall stages[4] = {{hb_init_field, HB_STAGE_FIELD, "hb_init_field"},
                               {hb_smooth, HB_STAGE_SMOOTH, "hb_smooth"},
                               {hb_extract_graph, HB_STAGE_GRAPH, "hb_extract_graph"},
                               {hb_mesh_blocks, HB_STAGE_BLOCKS, "hb_mesh_blocks"}};
  for(int s = 0; s < stageWanted; s++) {
    if(!runStage(ctx.get(), stages[s].fn, stages[s].id, stages[s].call, ps)) {
      r.notImplemented = hb_stage_name(stages[s].id);
      break;
    }
    r.stagesDone = s + 1;
  }

  logInt(ctx.get(), HB_RESULT_NUM_SURFACES, "surfaces");
  logInt(ctx.get(), HB_RESULT_NUM_CURVES, "curves");
  logInt(ctx.get(), HB_RESULT_NUM_CORNERS, "corners");
  logInt(ctx.get(), HB_RESULT_NUM_REORIENTED_TETS, "reoriented tetrahedra");
  if(r.stagesDone >= 1) {
    logDouble(ctx.get(), HB_RESULT_ENERGY_INIT, "energy after initialisation");
    logDouble(ctx.get(), HB_RESULT_SECONDS_FIELD, "seconds (field)");
  }
  if(r.stagesDone >= 2) {
    logDouble(ctx.get(), HB_RESULT_ENERGY_SMOOTH, "energy after smoothing");
    logInt(ctx.get(), HB_RESULT_SMOOTH_ITERATIONS, "smoothing iterations");
    logDouble(ctx.get(), HB_RESULT_SECONDS_SMOOTH, "seconds (smooth)");
  }
  if(r.stagesDone >= 3) {
    logInt(ctx.get(), HB_RESULT_NUM_LINES, "inner singular lines");
    logInt(ctx.get(), HB_RESULT_NUM_LINES_VALENCE3, "valence-3 lines");
    logInt(ctx.get(), HB_RESULT_NUM_LINES_VALENCE5, "valence-5 lines");
    logInt(ctx.get(), HB_RESULT_NUM_IMPROPER_FACES, "improper singular faces");
    logInt(ctx.get(), HB_RESULT_NUM_DANGLING_ENDS, "dangling line ends");
  }
  if(r.stagesDone >= 4) {
    logInt(ctx.get(), HB_RESULT_NUM_BLOCKS, "blocks");
    logInt(ctx.get(), HB_RESULT_NUM_HEXES, "hexahedra");
    logDouble(ctx.get(), HB_RESULT_HEX_MIN_SCALED_JACOBIAN, "min scaled Jacobian");
    logDouble(ctx.get(), HB_RESULT_HEX_MEAN_SCALED_JACOBIAN, "mean scaled Jacobian");
  }

  // Copy every result out of the context (its arrays die with it), and check their shapes.
  if(r.stagesDone >= 1) {
    r.frames = copyArray<double>(ctx.get(), hb_get_array_double, HB_ARRAY_FRAMES, "frames");
    if((int64_t)r.frames.size() != 4 * n)
      throw PluginError(format("the engine returned %zu frame values for %lld nodes",
                               r.frames.size(), (long long)n));
    r.framesStage = r.stagesDone >= 2 ? "smooth" : "field";
  }
  if(r.stagesDone >= 3) {
    r.lineOffsets =
      copyArray<int64_t>(ctx.get(), hb_get_array_int64, HB_ARRAY_LINE_OFFSETS, "line offsets");
    r.lineXyz = copyArray<double>(ctx.get(), hb_get_array_double, HB_ARRAY_LINE_XYZ, "line xyz");
    r.lineValence =
      copyArray<int32_t>(ctx.get(), hb_get_array_int32, HB_ARRAY_LINE_VALENCE, "line valence");
    const std::size_t L = r.lineOffsets.empty() ? 0 : r.lineOffsets.size() - 1;
    bool ok = !r.lineOffsets.empty() && r.lineOffsets[0] == 0 && r.lineValence.size() == L &&
              r.lineXyz.size() == 3 * (std::size_t)std::max<int64_t>(0, r.lineOffsets.back());
    for(std::size_t l = 0; ok && l < L; l++) ok = r.lineOffsets[l] <= r.lineOffsets[l + 1];
    if(!ok) throw PluginError("the engine returned inconsistent singular line arrays");
    r.haveGraph = true;
  }
  if(r.stagesDone >= 4) {
    r.hexXyz = copyArray<double>(ctx.get(), hb_get_array_double, HB_ARRAY_HEX_NODE_XYZ, "hex nodes");
    r.hexes = copyArray<int64_t>(ctx.get(), hb_get_array_int64, HB_ARRAY_HEXES, "hexahedra");
    r.hexBlock = copyArray<int32_t>(ctx.get(), hb_get_array_int32, HB_ARRAY_HEX_BLOCK, "hex blocks");
    r.hexClass =
      copyArray<int32_t>(ctx.get(), hb_get_array_int32, HB_ARRAY_HEX_NODE_CLASS, "hex node classes");
    // A library without the key (an older 0.1.0) gives no entities: no projection then.
    const int32_t *entity = nullptr;
    int64_t count = 0;
    const hb_status es = hb_get_array_int32(ctx.get(), HB_ARRAY_HEX_NODE_ENTITY, &entity, &count);
    if(es == HB_OK && count > 0 && entity) r.hexEntity.assign(entity, entity + count);
    else if(es != HB_ERR_UNKNOWN_KEY) check(ctx.get(), es, "hex node entities");
    const int64_t m = (int64_t)(r.hexXyz.size() / 3), h = (int64_t)(r.hexes.size() / 8);
    bool ok = r.hexXyz.size() % 3 == 0 && r.hexes.size() % 8 == 0 &&
              (int64_t)r.hexBlock.size() == h && h > 0 && (int64_t)r.hexClass.size() == m &&
              (r.hexEntity.empty() || (int64_t)r.hexEntity.size() == m);
    for(int64_t v : r.hexes) ok = ok && v >= 0 && v < m;
    for(double x : r.hexXyz) ok = ok && std::isfinite(x);
    if(!ok) throw PluginError("the engine returned inconsistent hexahedron arrays");
    r.haveHexes = true;
  }
  return r;
}

// Moves the hex boundary nodes onto the CAD (reads the model only; commit() uses the result).
void projectHexNodes(GModel *m, Results &r)
{
  if(r.hexEntity.empty()) {
    Msg::Info("HexBlocks: this libhexblocks gives no hex node entities: no projection onto the CAD");
    return;
  }
  const CadProjectionStats s = projectOnCad(m, r.hexXyz, r.hexes, r.hexClass, r.hexEntity, r.hexOnCad);
  Msg::Info("HexBlocks: %zu of %zu boundary nodes projected onto the CAD (largest move %g); "
            "%zu on discrete or missing entities, %zu failed, %zu too far, %zu moved back "
            "for the quality; min scaled Jacobian %g -> %g",
            s.projected, s.candidates, s.maxDistance, s.notCad, s.failed, s.tooFar, s.reverted,
            s.minJacobianBefore, s.minJacobianAfter);
}

// ------------------------------------------------------------------ results
// Column c of the rotation matrix of the unit quaternion q = (w, x, y, z).
std::array<double, 3> frameAxis(const double *q, int c)
{
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  switch(c) {
  case 0: return {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)};
  case 1: return {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)};
  default: return {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
  }
}

void writeVtk(const std::string &path, const MeshData &d, const Results &r)
{
  std::ofstream out(path);
  if(!out) throw PluginError("cannot open the VTK file '" + path + "' for writing");
  out.precision(17);
  out << "# vtk DataFile Version 3.0\nHexBlocks results\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  if(r.haveHexes) {
    const std::size_t m = r.hexXyz.size() / 3, h = r.hexes.size() / 8;
    out << "POINTS " << m << " double\n";
    for(std::size_t i = 0; i < m; i++)
      out << r.hexXyz[3 * i] << ' ' << r.hexXyz[3 * i + 1] << ' ' << r.hexXyz[3 * i + 2] << '\n';
    out << "CELLS " << h << ' ' << 9 * h << '\n';
    for(std::size_t e = 0; e < h; e++) {
      out << 8;  // Gmsh and VTK share the linear hexahedron's node order
      for(int k = 0; k < 8; k++) out << ' ' << r.hexes[8 * e + k];
      out << '\n';
    }
    out << "CELL_TYPES " << h << '\n';
    for(std::size_t e = 0; e < h; e++) out << "12\n";
    out << "CELL_DATA " << h << "\nSCALARS block int 1\nLOOKUP_TABLE default\n";
    for(int32_t b : r.hexBlock) out << b << '\n';
  }
  else {
    // The tetrahedra with the frame axes, and the singular lines as extra poly-lines.
    const std::size_t n = d.nodes.size(), nt = d.tets.size() / 4;
    const std::size_t L = r.haveGraph ? r.lineOffsets.size() - 1 : 0;
    const std::size_t lp = r.haveGraph ? r.lineXyz.size() / 3 : 0;
    out << "POINTS " << n + lp << " double\n";
    for(std::size_t i = 0; i < n; i++)
      out << d.xyz[3 * i] << ' ' << d.xyz[3 * i + 1] << ' ' << d.xyz[3 * i + 2] << '\n';
    for(std::size_t i = 0; i < lp; i++)
      out << r.lineXyz[3 * i] << ' ' << r.lineXyz[3 * i + 1] << ' ' << r.lineXyz[3 * i + 2] << '\n';
    std::size_t size = 5 * nt;
    for(std::size_t l = 0; l < L; l++) size += 1 + (r.lineOffsets[l + 1] - r.lineOffsets[l]);
    out << "CELLS " << nt + L << ' ' << size << '\n';
    for(std::size_t t = 0; t < nt; t++)
      out << "4 " << d.tets[4 * t] << ' ' << d.tets[4 * t + 1] << ' ' << d.tets[4 * t + 2] << ' '
          << d.tets[4 * t + 3] << '\n';
    for(std::size_t l = 0; l < L; l++) {
      out << r.lineOffsets[l + 1] - r.lineOffsets[l];
      for(int64_t k = r.lineOffsets[l]; k < r.lineOffsets[l + 1]; k++) out << ' ' << n + k;
      out << '\n';
    }
    out << "CELL_TYPES " << nt + L << '\n';
    for(std::size_t t = 0; t < nt; t++) out << "10\n";
    for(std::size_t l = 0; l < L; l++) out << "4\n";
    out << "CELL_DATA " << nt + L << "\nSCALARS valence int 1\nLOOKUP_TABLE default\n";
    for(std::size_t t = 0; t < nt; t++) out << "-1\n";
    for(std::size_t l = 0; l < L; l++) out << r.lineValence[l] << '\n';
    out << "POINT_DATA " << n + lp << '\n';
    out << "SCALARS classification_dim int 1\nLOOKUP_TABLE default\n";
    for(std::size_t i = 0; i < n; i++) out << d.dim[i] << '\n';
    for(std::size_t i = 0; i < lp; i++) out << "-1\n";
    if(!r.frames.empty()) {
      for(int c = 0; c < 3; c++) {
        out << "VECTORS frame_axis" << c + 1 << " double\n";
        for(std::size_t i = 0; i < n; i++) {
          const auto a = frameAxis(&r.frames[4 * i], c);
          out << a[0] << ' ' << a[1] << ' ' << a[2] << '\n';
        }
        for(std::size_t i = 0; i < lp; i++) out << "0 0 0\n";
      }
    }
  }
  out.flush();
  if(!out) throw PluginError("error while writing the VTK file '" + path + "'");
}

// Changes the model; called only once everything else has succeeded.
void commit(GModel *m, const MeshData &d, const Results &r, bool createViews, bool keepTets)
{
  const bool dropTets = r.haveHexes && !keepTets;

  if(createViews && !r.frames.empty()) {
    for(int c = 0; c < 3; c++) {
      const std::string name =
        format("HexBlocks frame axis %d (%s)", c + 1, r.framesStage.c_str());
      if(!dropTets) {
        // Node data on the tetrahedral mesh: one vector per node.
        std::map<int, std::vector<double> > data;
        for(std::size_t i = 0; i < d.nodes.size(); i++) {
          const auto a = frameAxis(&r.frames[4 * i], c);
          data[(int)d.nodes[i]->getNum()] = {a[0], a[1], a[2]};
        }
        new PView(name, "NodeData", m, data, 0., 3);
      }
      else {
        // The tetrahedra are about to be deleted: a list-based view does not refer to them.
        auto *list = new PViewDataList();
        for(std::size_t i = 0; i < d.nodes.size(); i++) {
          const auto a = frameAxis(&r.frames[4 * i], c);
          list->VP.insert(list->VP.end(), {d.xyz[3 * i], d.xyz[3 * i + 1], d.xyz[3 * i + 2],
                                           a[0], a[1], a[2]});
          list->NbVP++;
        }
        list->setName(name);
        list->finalize();
        new PView(list);
      }
    }
  }

  if(createViews && r.haveGraph) {
    const std::size_t L = r.lineOffsets.size() - 1;
    if(L == 0)
      Msg::Info("HexBlocks: no singular line, no singular line view");
    else {
      auto *list = new PViewDataList();
      for(std::size_t l = 0; l < L; l++) {
        const double val = r.lineValence[l];
        for(int64_t k = r.lineOffsets[l]; k + 1 < r.lineOffsets[l + 1]; k++) {
          const double *p = &r.lineXyz[3 * k], *q = &r.lineXyz[3 * (k + 1)];
          list->SL.insert(list->SL.end(), {p[0], q[0], p[1], q[1], p[2], q[2], val, val});
          list->NbSL++;
        }
      }
      list->setName("HexBlocks singular lines (valence)");
      list->finalize();
      new PView(list);
    }
  }

  if(r.haveHexes) {
    auto *gr = new discreteRegion(m, m->getMaxElementaryNumber(3) + 1);
    m->add(gr);
    const std::size_t nv = r.hexXyz.size() / 3, h = r.hexes.size() / 8;
    std::vector<MVertex *> v(nv);
    gr->mesh_vertices.reserve(nv);
    // Nodes projected onto the CAD are classified there (onWhat, and the parameters of an
    // MFaceVertex / MEdgeVertex) but stay in the hex volume's list: a later re-mesh of the
    // surfaces deletes their mesh_vertices, which would leave the hexahedra with dangling nodes
    // (README.md, "Projection onto the CAD").
    std::size_t onCad = 0;
    for(std::size_t i = 0; i < nv; i++) {
      const double x = r.hexXyz[3 * i], y = r.hexXyz[3 * i + 1], z = r.hexXyz[3 * i + 2];
      const CadNode c = i < r.hexOnCad.size() ? r.hexOnCad[i] : CadNode();
      if(c.entity && c.entity->dim() == 2) v[i] = new MFaceVertex(x, y, z, c.entity, c.u, c.v);
      else if(c.entity && c.entity->dim() == 1) v[i] = new MEdgeVertex(x, y, z, c.entity, c.u);
      else if(c.entity) v[i] = new MVertex(x, y, z, c.entity);
      else v[i] = new MVertex(x, y, z, gr);
      onCad += c.entity != nullptr;
      gr->mesh_vertices.push_back(v[i]);
    }
    gr->hexahedra.reserve(h);
    std::size_t reversed = 0;
    const int64_t *e = r.hexes.data();
    for(std::size_t k = 0; k < h; k++, e += 8) {
      auto *hex = new MHexahedron(v[e[0]], v[e[1]], v[e[2]], v[e[3]], v[e[4]], v[e[5]], v[e[6]],
                                  v[e[7]]);
      if(hex->getVolumeSign() < 0) {
        hex->reverse();
        reversed++;
      }
      gr->hexahedra.push_back(hex);
    }
    if(reversed)
      Msg::Warning("Plugin(HexBlocks): %zu hexahedra had a negative volume and were reversed",
                   reversed);
    // With physical groups in the model, Save writes only physical elements: the hexahedra
    // need a group of their own. Without any, adding one would drop everything else instead.
    if(m->getMaxPhysicalNumber(-1) > 0) {
      const int phys = m->getMaxPhysicalNumber(3) + 1;
      gr->addPhysicalEntity(phys);
      m->setPhysicalName("HexBlocks", 3, phys);
      Msg::Info("HexBlocks: hexahedra in physical volume %d \"HexBlocks\"", phys);
    }
    if(dropTets)
      for(GRegion *t : d.regions) t->deleteMesh();  // its nodes too; also drops vertex arrays
    gr->deleteVertexArrays();
    Msg::Info("HexBlocks: volume %d with %zu hexahedra and %zu nodes (%zu on CAD entities)",
              gr->tag(), h, nv, onCad);

    if(createViews) {
      std::map<int, std::vector<double> > data;
      for(std::size_t k = 0; k < h; k++)
        data[(int)gr->hexahedra[k]->getNum()] = {(double)r.hexBlock[k]};
      new PView("HexBlocks block id", "ElementData", m, data, 0., 1);
    }
  }
  for(GRegion *t : d.regions) t->deleteVertexArrays();
  m->destroyMeshCaches();
  CTX::instance()->mesh.changed = ENT_ALL;
}

}  // namespace

// -------------------------------------------------------------------- plugin
extern "C" GMSH_Plugin *GMSH_RegisterPlugin()
{
  // Whatever happens, return a plugin: Gmsh does not check the pointer.
  try {
    // Lets a script test for the plugin: If(StrLen(GetEnv("HEXBLOCKS_GMSH_PLUGIN")) > 0) ...
    setenv("HEXBLOCKS_GMSH_PLUGIN", HB_PLUGIN_VERSION_STRING, 0);
    const char *running = GetGmshVersion();
    if(!running || std::string(running) != GMSH_VERSION)
      return new GMSH_HexBlocksMismatchPlugin(
        std::string("built for Gmsh " GMSH_VERSION ", running in Gmsh ") +
        (running ? running : "(unknown)") + "; rebuild the plugin against this Gmsh");
    if(hb_version_number() / 10000 != HB_VERSION_MAJOR || hb_version_number() < HB_VERSION_NUMBER)
      return new GMSH_HexBlocksMismatchPlugin(
        std::string("built for libhexblocks ") + std::to_string(HB_VERSION_MAJOR) + "." +
        std::to_string(HB_VERSION_MINOR) + "." + std::to_string(HB_VERSION_PATCH) +
        ", found " + hb_version());
    return new GMSH_HexBlocksPlugin();
  } catch(...) {
    // The loader catches what this could throw (out of memory, twice).
    return new GMSH_HexBlocksMismatchPlugin("the plugin could not be registered");
  }
}

void GMSH_HexBlocksMismatchPlugin::run()
{
  Msg::Error("Plugin(HexBlocks) is disabled: %s", _reason.c_str());
}

std::string GMSH_HexBlocksPlugin::getShortHelp() const
{
  return "Block-structured hexahedral mesh through a 3D frame field";
}

std::string GMSH_HexBlocksPlugin::getHelp() const
{
  return "Plugin(HexBlocks) runs the HexBlocks pipeline on the tetrahedra of the current "
         "model (every volume, or the volume `Volume'), using the CAD classification of the "
         "mesh nodes, boundary triangles and curve segments when the surface mesh matches the "
         "boundary of the tetrahedra.\n\n"
         "The stages are: 1 frame field initialisation (`InitMethod'), 2 smoothing "
         "(`SmoothIterations' L-BFGS iterations at most), 3 singularity graph, 4 blocks and "
         "hexahedra (`HexSize'); `Stage' is the last one to run. A stage not implemented by "
         "this version of HexBlocks stops the pipeline with a warning.\n\n"
         "Results: with `CreateViews', three vector views of the frame axes (node data), a "
         "view of the singular lines (value: valence) and, when hexahedra are made, a view of "
         "the block id of each hexahedron. The hexahedra go into a new discrete volume with its "
         "own nodes; with `KeepTets' = 0 the tetrahedra are then deleted. With `ProjectOnCAD', their "
         "boundary nodes are moved onto the exact CAD surfaces, curves and points (and classified "
         "there with their parameters) where the entity is not discrete, the move is below a "
         "quarter of the local hexahedron size and no hexahedron gets worse than the worst one "
         "before. `VTKFile' also writes "
         "the results to a legacy VTK file. `NumThreads' = 0 uses General.NumThreads.\n\n"
         "The model is changed only when every stage asked for has succeeded; on an error it "
         "is left untouched. Ctrl-C (SIGINT) while the engine runs cancels it the same way.";
}

int GMSH_HexBlocksPlugin::getNbOptions() const { return OPT_NUMBER_COUNT; }
StringXNumber *GMSH_HexBlocksPlugin::getOption(int iopt)
{
  return (iopt >= 0 && iopt < OPT_NUMBER_COUNT) ? &HexBlocksOptions_Number[iopt] : nullptr;
}
int GMSH_HexBlocksPlugin::getNbOptionsStr() const { return OPT_STRING_COUNT; }
StringXString *GMSH_HexBlocksPlugin::getOptionStr(int iopt)
{
  return (iopt >= 0 && iopt < OPT_STRING_COUNT) ? &HexBlocksOptions_String[iopt] : nullptr;
}

void GMSH_HexBlocksPlugin::run()
{
  std::string error;
  bool committing = false;
  try {
    const int stage = (int)integerOption(OPT_STAGE, 1, 4);
    const bool createViews = integerOption(OPT_CREATE_VIEWS, 0, 1) != 0;
    const bool keepTets = integerOption(OPT_KEEP_TETS, 0, 1) != 0;
    const bool projectCad = integerOption(OPT_PROJECT_ON_CAD, 0, 1) != 0;
    const int volume = (int)integerOption(OPT_VOLUME, -1, 2147483647);
    int threads = (int)integerOption(OPT_NUM_THREADS, 0, 1024);
    if(threads == 0) threads = std::max(1, Msg::GetMaxThreads());
    const std::string vtkFile = HexBlocksOptions_String[OPT_VTK_FILE].def;

    GModel *m = GModel::current();
    if(!m) throw PluginError("no current model");
    const MeshData d = readModel(m, volume);
    Results r;
    {
      const SigintCancel cancelOnCtrlC;
      r = runEngine(d, stage, threads);
    }
    if(r.haveHexes && projectCad) projectHexNodes(m, r);
    if(!vtkFile.empty()) {
      writeVtk(vtkFile, d, r);
      Msg::Info("HexBlocks: wrote '%s'", vtkFile.c_str());
    }
    committing = true;
    commit(m, d, r, createViews, keepTets);
    if(r.notImplemented.empty())
      Msg::Info("HexBlocks: done (%d of %d stages)", r.stagesDone, stage);
    else
      Msg::Info("HexBlocks: done (%d of %d stages, the %s stage is not implemented)",
                r.stagesDone, stage, r.notImplemented.c_str());
    return;
  } catch(const PluginError &e) {
    error = e.what();
  } catch(const std::bad_alloc &) {
    error = "out of memory";
  } catch(const std::exception &e) {
    error = std::string("unexpected exception: ") + e.what();
  } catch(const std::string &s) {
    error = s;  // Msg::Error throws its message when General.AbortOnError asks for it
  } catch(const char *s) {
    error = s ? s : "unknown error";
  } catch(...) {
    error = "unknown exception";
  }
  // Outside every try: with General.AbortOnError=2 (the API's default) Msg::Error throws,
  // which is how Gmsh reports a failed plugin to an API caller.
  Msg::Error("Plugin(HexBlocks): %s; %s", error.c_str(),
             committing ? "the model may be partly changed" : "the model is unchanged");
}
