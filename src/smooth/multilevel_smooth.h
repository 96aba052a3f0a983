// Coarse-to-fine smoothing: the field is smoothed on a hierarchy of node graphs
// (smooth/coarse_level.h), coarsest first, each result prolonged as the start of the next finer
// level, and finished by L-BFGS on the mesh itself. The coarse levels carry the slow, long-range
// part of the minimisation (boundary directions reaching the interior) at a fraction of the cost
// of a mesh iteration, so the fine run starts closer to its minimum.
#pragma once
#include "smooth/smooth_field.h"

namespace hb {

// Same contract as smooth_field (constraints, determinism, errors). Makes up to options.levels
// coarse levels, stopping once a level has at most options.coarsest_nodes nodes; each level runs
// smooth_single_level with `params`. When the prolonged field has a higher energy than `initial`
// (a coarse level found a worse minimum), the fine run starts from `initial` instead, so the
// result is never worse than single-level smoothing started at the same field for the same
// number of fine iterations.
SmoothResult smooth_multilevel(const TetMesh &mesh, const FrameField &initial, const Params &params,
                               const Progress &progress, const SmoothOptions &options);

}  // namespace hb
