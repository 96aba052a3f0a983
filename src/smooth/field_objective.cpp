// Eq. 5 and its gradient over the mesh (see the header for the three passes).
#include "smooth/field_objective.h"

#include <algorithm>

#include "core/error.h"
#include "smooth/edge_energy_gradient.h"

namespace hb {

namespace {
// Edges per energy partial sum: fixed, so that the summation order (hence the bits) does not
// depend on the thread count.
constexpr Index kEnergyBlock = 2048;
}  // namespace

FieldObjective::FieldObjective(const TetMesh &mesh, const FrameParametrization &par, int num_threads)
    : mesh_(mesh), par_(par), num_threads_(num_threads > 0 ? num_threads : 1) {
  const Index n = par.num_nodes();
  if (Index(mesh.node_edge_offsets.size()) != n + 1 || Index(mesh.node_edges.size()) != mesh.node_edge_offsets[n])
    fail(Status::InvalidArgument, "smooth: the node-edge adjacency does not match the nodes");
  for (const auto &e : mesh.edges)
    if (e[0] < 0 || e[1] < 0 || e[0] >= n || e[1] >= n)
      fail(Status::InvalidArgument, "smooth: a mesh edge refers to a node that does not exist");
  rotation_.resize(n);
  axes_.resize(n);
  edge_torque_.resize(mesh.edges.size());
  block_energy_.resize((mesh.edges.size() + kEnergyBlock - 1) / kEnergyBlock);
}

double FieldObjective::evaluate(const Eigen::VectorXd &x, Eigen::VectorXd *grad) {
  ++evaluations_;
  const Index n = par_.num_nodes();
  const Index n_edges = Index(mesh_.edges.size());
  const Index n_blocks = Index(block_energy_.size());
  const double *xd = x.data();
  const bool want_grad = grad != nullptr;
  if (want_grad) grad->resize(par_.num_unknowns);
  double *g = want_grad ? grad->data() : nullptr;
  const Index *offsets = mesh_.node_edge_offsets.data();
  const Index *node_edges = mesh_.node_edges.data();
  const std::array<Index, 2> *edges = mesh_.edges.data();
  const Mat3 *rot = rotation_.data();
  Vec3 *torque = edge_torque_.data();

#pragma omp parallel num_threads(num_threads_)
  {
#pragma omp for schedule(static)
    for (Index v = 0; v < n; ++v) node_rotation_and_axes(par_, v, xd, &rotation_[v], axes_[v].data());

#pragma omp for schedule(static)
    for (Index b = 0; b < n_blocks; ++b) {
      double sum = 0.0;
      const Index end = std::min(n_edges, (b + 1) * kEnergyBlock);
      for (Index e = b * kEnergyBlock; e < end; ++e) {
        sum += edge_energy_and_world_torque(rot[edges[e][0]], rot[edges[e][1]], &torque[e]);
      }
      block_energy_[b] = sum;
    }

    if (want_grad) {
#pragma omp for schedule(static)
      for (Index v = 0; v < n; ++v) {
        const int nvar = int(par_.kind[v]);
        if (nvar == 0) continue;
        Vec3 t = Vec3::Zero();
        for (Index k = offsets[v]; k < offsets[v + 1]; ++k) {
          const Index e = node_edges[k];
          if (edges[e][0] == v)
            t += torque[e];
          else
            t -= torque[e];
        }
        const Vec3 body = rot[v].transpose() * t;
        double *gv = g + par_.first[v];
        for (int p = 0; p < nvar; ++p) gv[p] = body.dot(axes_[v][p]);
      }
    }
  }
  double energy = 0.0;
  for (double s : block_energy_) energy += s;
  return energy;
}

}  // namespace hb
