// Eq. 5: the field's energy, the sum of Eq. 4 over the mesh edges.
#include <algorithm>
#include <vector>

#include "core/parallel.h"
#include "field/frame_field.h"

namespace hb {

double field_energy(const TetMesh &mesh, const FrameField &field, int num_threads) {
  const Index n_edges = mesh.num_edges();
  std::vector<Mat3> rot(field.size());
  const int threads = resolve_threads(num_threads);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (Index v = 0; v < Index(field.size()); ++v) rot[v] = to_matrix(field[v]);
  // Fixed blocks summed in a fixed order: the same bits for any thread count.
  const Index block = 4096;
  const Index n_blocks = (n_edges + block - 1) / block;
  std::vector<double> partial(n_blocks, 0.0);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (Index b = 0; b < n_blocks; ++b) {
    double sum = 0.0;
    const Index end = std::min(n_edges, (b + 1) * block);
    for (Index e = b * block; e < end; ++e) sum += edge_energy(rot[mesh.edges[e][0]], rot[mesh.edges[e][1]]);
    partial[b] = sum;
  }
  double total = 0.0;
  for (double p : partial) total += p;
  return total;
}

}  // namespace hb
