// Plugin(HexBlocks) for Gmsh 4.8.4. See HexBlocksPlugin.h and gmsh_plugin/README.md.
//
// run() is transactional: it reads the model, runs the engine through the C ABI, copies every
// result out of the engine, writes the optional VTK file, and only then changes the model (views,
// a new hexahedral volume). Any failure before that point leaves the model exactly as it was.
// The steps live in their own files: PluginOptions, ModelInput, EngineRun (with EngineResults and
// ProgressAndCancel), CadProjection, VtkOutput and ModelCommit.
#include "GmshConfig.h"

#include "HexBlocksPlugin.h"

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <new>
#include <string>

#include "CadProjection.h"
#include "CommandLine.h"  // GetGmshVersion()
#include "Context.h"
#include "EngineRun.h"
#include "GModel.h"
#include "GmshMessage.h"
#include "GmshVersion.h"
#include "GRegion.h"
#include "HexBlocksAbi.h"
#include "HexBoundary.h"
#include "InterfaceNodes.h"
#include "ModelCommit.h"
#include "ModelInput.h"
#include "PluginError.h"
#include "PluginOptions.h"
#include "PointSnap.h"
#include "PreviousRun.h"
#include "ProgressAndCancel.h"
#include "StringUtils.h"
#include "VolumeReplace.h"
#include "VtkOutput.h"

#define HB_STR2(x) #x
#define HB_STR(x) HB_STR2(x)
#define HB_PLUGIN_VERSION_STRING \
  HB_STR(HB_VERSION_MAJOR) "." HB_STR(HB_VERSION_MINOR) "." HB_STR(HB_VERSION_PATCH)

using namespace hbgmsh;

namespace {

// Moves the hex boundary nodes onto the CAD (reads the model only; commit() uses the result),
// then the nodes inside after them (hb_refit_hex_nodes).
void projectHexNodes(GModel *m, hb_context *ctx, Results &r)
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
  if(s.projected == 0) return;
  // The nodes inside follow the boundary onto the CAD; where the engine cannot keep every hex
  // valid that way, the projection stands alone.
  const hb_status refit = hb_refit_hex_nodes(ctx, r.hexXyz.data());
  if(refit == HB_ERR_CANCELLED && sigintSeen())
    throw PluginError("cancelled by Ctrl-C (SIGINT) while the hexahedra followed the CAD");
  if(refit != HB_OK) {
    Msg::Info("HexBlocks: the nodes inside keep their places (%s)", hb_last_error(ctx));
    return;
  }
  const double *xyz = nullptr;
  int64_t count = 0;
  double minSj = 0.;
  if(hb_get_array_double(ctx, HB_ARRAY_HEX_NODE_XYZ, &xyz, &count) != HB_OK ||
     count != (int64_t)r.hexXyz.size())
    return;
  r.hexXyz.assign(xyz, xyz + count);
  hb_get_result_double(ctx, HB_RESULT_HEX_MIN_SCALED_JACOBIAN, &minSj);
  Msg::Info("HexBlocks: the nodes inside follow the boundary onto the CAD: min scaled Jacobian %g", minSj);
}

// The plugin's one error. With the API (General.AbortOnError = 2) Msg::Error throws, which is
// how Gmsh reports a failed plugin to an API caller (gmsh::plugin::run turns it into its own
// "Unknown plugin or plugin action": the reason is the error before it, README.md). In a batch
// run of the gmsh program a failure ends gmsh (ExitOnError), so that the script's Save does not
// write the tetrahedra as if they were the result.
void reportFailure(const std::string &error, bool committing)
{
  Msg::Error("Plugin(HexBlocks): %s; %s", error.c_str(),
             committing ? "the model may be partly changed" : "the model is unchanged");
  const StringXNumber &exitOpt = HexBlocksOptions_Number[OPT_EXIT_ON_ERROR];
  if(CTX::instance()->batch != 0 && exitOpt.def != 0.) {
    Msg::Error("Plugin(HexBlocks): no hexahedral mesh was made; gmsh stops here (exit code 1) "
               "so that the script's later commands do not save another mesh as the result "
               "(Plugin(HexBlocks).ExitOnError = 0 lets the script go on)");
    Msg::Exit(1);
  }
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
  reportFailure("disabled: " + _reason, false);
}

std::string GMSH_HexBlocksPlugin::getShortHelp() const
{
  return "Block-structured hexahedral mesh through a 3D frame field";
}

std::string GMSH_HexBlocksPlugin::getHelp() const
{
  return "Plugin(HexBlocks) runs the HexBlocks pipeline on the tetrahedra of the current "
         "model (its volumes, as one conforming hex mesh whose blocks stay inside each volume, "
         "or the volume `VolumeTag'), using the CAD classification of the "
         "mesh nodes, boundary triangles and curve segments when the surface mesh matches the "
         "boundary of the tetrahedra.\n\n"
         "The stages are: 1 frame field initialisation (`InitMethod'), 2 smoothing "
         "(`SmoothIterations' L-BFGS iterations at most), 3 singularity graph, 4 blocks and "
         "hexahedra (`HexSize', and `IntervalsPerTurn' for curved boundaries); `Stage' is the last one to run. A stage "
         "this version of HexBlocks cannot do for the model is a failure, with advice.\n\n"
         "Results: with `CreateViews', three vector views of the frame axes (node data), a "
         "view of the singular lines (value: valence) and, when hexahedra are made, a view of "
         "the block id of each hexahedron, all hidden (the mesh shows first). With `KeepTets' = 0 "
         "(the default) the hexahedra replace the tetrahedra in their volume, its surfaces get "
         "the boundary quadrangles, its curves their edges as lines and its points the corner "
         "nodes, so that the model's physical groups hold the hex mesh; with `KeepTets' = 1 "
         "the hexahedra go into a new discrete volume with its own nodes beside the "
         "tetrahedra. Running the plugin again replaces its previous result. With "
         "Mesh.ElementOrder > 1 the hex mesh is raised to that order. With `ProjectOnCAD', their "
         "boundary nodes are moved onto the exact CAD surfaces, curves and points (and classified "
         "there with their parameters) where the entity is not discrete, the move is below a "
         "quarter of the local hexahedron size and no hexahedron gets worse than the worst one "
         "before. `VTKFile' also writes "
         "the results to a legacy VTK file. `NumThreads' = 0 uses General.NumThreads.\n\n"
         "The model is changed only when every stage asked for has succeeded; on an error it "
         "is left untouched and the plugin reports one Gmsh error; in a batch run of gmsh "
         "(`ExitOnError' = 1) gmsh then exits with code 1. Ctrl-C (SIGINT) while the engine "
         "runs cancels it the same way.";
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

namespace {

// The hexes beside kept tetrahedra go into one new volume: several volumes would be merged
// there, losing their interfaces and groups, so that is refused.
void refuseSeveralVolumesBesideTets(const MeshData &d)
{
  if(d.regions.size() < 2) return;
  std::string tags;
  for(GRegion *gr : d.regions) tags += (tags.empty() ? "" : ", ") + std::to_string(gr->tag());
  throw PluginError(format(
    "the model has %zu volumes with tetrahedra (%s); with KeepTets = 1 their hexahedra would "
    "go into one new volume, losing the volumes, their interfaces and their physical groups: "
    "set KeepTets = 0 (the hexahedra then replace the tetrahedra in each volume), or convert "
    "one volume with VolumeTag",
    d.regions.size(), tags.c_str()));
}

// The run itself; a failure is a PluginError (or any exception) that run() reports.
void runPlugin(bool &committing)
{
  const int stage = (int)integerOption(OPT_STAGE, 1, 4);
  CommitOptions co;
  co.createViews = integerOption(OPT_CREATE_VIEWS, 0, 1) != 0;
  co.keepTets = integerOption(OPT_KEEP_TETS, 0, 1) != 0;
  const bool projectCad = integerOption(OPT_PROJECT_ON_CAD, 0, 1) != 0;
  const int volume = (int)integerOption(OPT_VOLUME_TAG, -1, 2147483647);
  integerOption(OPT_EXIT_ON_ERROR, 0, 1);
  int threads = (int)integerOption(OPT_NUM_THREADS, 0, 1024);
  if(threads == 0) threads = std::max(1, Msg::GetMaxThreads());
  GModel *m = GModel::current();
  if(!m) throw PluginError("no current model");
  // Relative to the model's file (the .geo being run), as Gmsh resolves the script's Save.
  std::string vtkFile = HexBlocksOptions_String[OPT_VTK_FILE].def;
  if(!vtkFile.empty() && !m->getFileName().empty())
    vtkFile = FixRelativePath(m->getFileName(), vtkFile);
  const MeshData *previous = co.keepTets ? nullptr : previousInput(m, volume);
  const MeshData d = previous ? *previous : readModel(m, volume);
  if(previous)
    Msg::Info("HexBlocks: volume %d holds the previous run's hexahedra: running again on the "
              "tetrahedra they replaced; the new result replaces them",
              d.regions.front()->tag());
  if(co.keepTets) refuseSeveralVolumesBesideTets(d);
  if(stage == 4 && !co.keepTets && !previous) checkReplaceable(d.regions, d.classified);
  co.order = std::max(CTX::instance()->mesh.order, d.order);
  const HexFinish onCad = [&](hb_context *ctx, Results &res) {
    if(d.regions.size() > 1) {
      const InterfaceNodeStats s = classifyInterfaceNodes(m, d, res);
      Msg::Info("HexBlocks: between the volumes, %zu hex nodes on surfaces, %zu on curves, %zu on "
                "points", s.onSurfaces, s.onCurves, s.onPoints);
    }
    if(projectCad) projectHexNodes(m, ctx, res);
  };
  Results r;
  {
    const SigintCancel cancelOnCtrlC;
    r = runEngine(d, stage, threads, onCad);
  }
  HexBoundary boundary;
  if(r.haveHexes && !co.keepTets) {
    const PointSnapStats s = snapNodesToPoints(d.regions, r);
    if(s.points)
      Msg::Info("HexBlocks: %zu of %zu points without a hex node got the nearest node of their "
                "curves (%zu refused: too far, or worse hexahedra)",
                s.snapped, s.points, s.refused);
    boundary = findHexBoundary(m, d, r);
  }
  if(!vtkFile.empty()) {
    writeVtk(vtkFile, d, r);
    Msg::Info("HexBlocks: wrote '%s'", vtkFile.c_str());
  }
  committing = true;
  commit(m, d, r, boundary, co);
  Msg::Info("HexBlocks: done (%d of %d stages)", r.stagesDone, stage);
}

}  // namespace

void GMSH_HexBlocksPlugin::run()
{
  std::string error;
  bool committing = false;
  try {
    runPlugin(committing);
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
  reportFailure(error, committing);
}
