// See PluginOptions.h.
#include "PluginOptions.h"

#include <cmath>

#include "PluginError.h"

namespace hbgmsh {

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
  {GMSH_FULLRC, "IntervalsPerTurn", nullptr, 48.,
   "A curved boundary block edge gets at least this many intervals per full turn (0-1000), "
   "which keeps the hexahedra's volume within 1% of the tetrahedra's at 48; fewer gives "
   "coarser hexahedra on curved parts, 0 = the hexahedron size alone decides"},
  {GMSH_FULLRC, "NumThreads", nullptr, 0.,
   "Threads used by HexBlocks; 0 = Gmsh's own thread count (General.NumThreads)"},
  {GMSH_FULLRC, "CreateViews", nullptr, 1.,
   "1: show the results as views (frame axes, singular lines, block ids); 0: no views"},
  {GMSH_FULLRC, "KeepTets", nullptr, 0.,
   "0: the hexahedra replace the tetrahedra in their volume, the boundary quadrangles the "
   "triangles of its surfaces, with the model's physical groups; 1: keep the tetrahedra and put "
   "the hexahedra into a new volume of their own"},
  {GMSH_FULLRC, "VolumeTag", nullptr, -1.,
   "Tag of the volume to convert; -1 = every volume meshed with tetrahedra, as one conforming "
   "hex mesh whose blocks stay inside each volume"},
  {GMSH_FULLRC, "ProjectOnCAD", nullptr, 1.,
   "1: move the boundary nodes of the hexahedra onto the exact CAD surfaces, curves and points "
   "(where the entity is not discrete, the move is small and no hexahedron gets worse than the "
   "worst one before); 0: keep them on the faceted boundary of the tetrahedra"},
  {GMSH_FULLRC, "ExitOnError", nullptr, 1.,
   "1: in a batch run of the gmsh program (gmsh file.geo -, -3, ...) a failure ends gmsh with "
   "exit code 1 right after the error, so that the script's later commands (Save) do not write "
   "a result that is not the hexahedral mesh; 0: the script goes on (gmsh still exits with 1). "
   "The GUI and the API never exit"},
  {GMSH_FULLRC, "BlockMethod", nullptr, 0.,
   "Block method: 0 auto (the first that fits, in the engine's order); else the one to use, "
   "which must fit or the blocks stage fails saying why: 1 sweep, 2 ring, 3 graph cells, "
   "4 stepped extrusion, 5 polycube, 6 boundary polycube, 7 tet split"},
};

StringXString HexBlocksOptions_String[OPT_STRING_COUNT] = {
  {GMSH_FULLRC, "VTKFile", nullptr, "",
   "If not empty, also write the results (frames or hexahedra) to this legacy VTK file; a "
   "relative name is resolved against the directory of the model's file (the .geo), as Save"},
};

int64_t integerOption(NumberOption opt, int64_t lo, int64_t hi)
{
  const StringXNumber &o = HexBlocksOptions_Number[opt];
  const double v = o.def;
  if(!std::isfinite(v) || std::floor(v) != v || v < double(lo) || v > double(hi))
    throw PluginError(format("option %s = %g: expected an integer from %lld to %lld", o.str, v,
                             (long long)lo, (long long)hi));
  return (int64_t)v;
}

namespace {

// Engine options: only checked to be integers here; the engine checks its own ranges.
int64_t engineIntegerOption(NumberOption opt)
{
  return integerOption(opt, -(int64_t(1) << 52), int64_t(1) << 52);
}

}  // namespace

void setEngineParameters(hb_context *ctx, int numThreads)
{
  const StringXNumber *o = HexBlocksOptions_Number;
  check(ctx, hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, numThreads), "NumThreads");
  check(ctx, hb_set_param_int(ctx, HB_PARAM_INIT_METHOD, engineIntegerOption(OPT_INIT_METHOD)),
        "InitMethod");
  check(ctx, hb_set_param_double(ctx, HB_PARAM_FEATURE_ANGLE, o[OPT_FEATURE_ANGLE].def),
        "FeatureAngle");
  check(ctx,
        hb_set_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS,
                         engineIntegerOption(OPT_SMOOTH_ITERATIONS)),
        "SmoothIterations");
  check(ctx, hb_set_param_double(ctx, HB_PARAM_HEX_SIZE, o[OPT_HEX_SIZE].def), "HexSize");
  check(ctx,
        hb_set_param_int(ctx, HB_PARAM_INTERVALS_PER_TURN,
                         engineIntegerOption(OPT_INTERVALS_PER_TURN)),
        "IntervalsPerTurn");
  check(ctx, hb_set_param_int(ctx, HB_PARAM_BLOCK_METHOD, engineIntegerOption(OPT_BLOCK_METHOD)),
        "BlockMethod");
}

}  // namespace hbgmsh
