#include "core/parallel.h"

#include <omp.h>

namespace hb {

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  const int n = omp_get_num_procs();
  return n > 0 ? n : 1;
}

}  // namespace hb
