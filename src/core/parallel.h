// Thread count for the engine's OpenMP loops. Each stage passes it explicitly (num_threads
// clause) so that a host program's global OpenMP setting (Gmsh sets one) is not changed.
#pragma once

namespace hb {

// Resolves the user parameter (0 = all cores) to a positive count, at most the cores the
// process may run on (omp_get_num_procs: the affinity mask).
int resolve_threads(int requested);

}  // namespace hb
