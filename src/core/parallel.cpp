#include "core/parallel.h"

#include <omp.h>

#include <algorithm>

namespace hb {

int resolve_threads(int requested) {
  const int procs = std::max(omp_get_num_procs(), 1);
  // More threads than cores gain nothing, and the OpenMP runtime ends the whole process
  // (libgomp: "Thread creation failed", exit(1)) when it cannot create the threads it is asked
  // for, e.g. 1024 of them under an address-space limit: never more than the cores.
  if (requested > 0) return std::min(requested, procs);
  return procs;
}

}  // namespace hb
