// The coarse-to-fine driver (see the header).
#include "smooth/multilevel_smooth.h"

#include <memory>
#include <vector>

#include "core/parallel.h"
#include "smooth/coarse_level.h"

namespace hb {

namespace {

// Coarse levels only check for cancellation: their iteration fractions would make the stage's
// progress run backwards.
Progress coarse_progress(const Progress &progress) {
  return Progress(
      [&progress](int, double, const char *) {
        progress.report(0.0, "smoothing the frame field (coarse levels)");
        return true;
      },
      0);
}

}  // namespace

SmoothResult smooth_multilevel(const TetMesh &mesh, const FrameField &initial, const Params &params,
                               const Progress &progress, const SmoothOptions &options) {
  // levels[0] coarsens the mesh, levels[k] coarsens levels[k-1].graph.
  std::vector<std::unique_ptr<CoarseLevel>> levels;
  std::vector<FrameField> starts{initial};
  for (int k = 0; k < options.levels; ++k) {
    const TetMesh &finer = levels.empty() ? mesh : levels.back()->graph;
    if (finer.num_nodes() <= options.coarsest_nodes) break;
    levels.push_back(std::make_unique<CoarseLevel>(coarsen(finer)));
    starts.push_back(restrict_field(*levels.back(), starts.back()));
  }
  const Progress quiet = coarse_progress(progress);
  int coarse_iterations = 0, coarse_evaluations = 0;
  FrameField field = starts.back();
  for (std::size_t k = levels.size(); k-- > 0;) {
    const SmoothResult r = smooth_single_level(levels[k]->graph, field, params, quiet, options);
    coarse_iterations += r.iterations;
    coarse_evaluations += r.evaluations;
    const TetMesh &finer = k == 0 ? mesh : levels[k - 1]->graph;
    field = prolong_field(finer, *levels[k], r.frames, starts[k], params.smooth_surface_nodes,
                          options.prolong_sweeps);
  }
  const int threads = resolve_threads(params.num_threads);
  if (!levels.empty() && !(field_energy(mesh, field, threads) <= field_energy(mesh, initial, threads)))
    field = initial;
  SmoothResult result = smooth_single_level(mesh, field, params, progress, options);
  result.coarse_iterations = coarse_iterations;
  result.coarse_evaluations = coarse_evaluations;
  return result;
}

}  // namespace hb
