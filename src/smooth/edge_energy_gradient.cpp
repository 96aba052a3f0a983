// Eq. 4 with its matrix gradients; the inline kernels are in the header.
#include "smooth/edge_energy_gradient.h"

namespace hb {

double edge_energy_gradient(const Mat3 &ri, const Mat3 &rj, Mat3 *de_dri, Mat3 *de_drj) {
  const Mat3 m = ri.transpose() * rj;
  if (de_dri || de_drj) {
    // E = f(Ri^T Rj): dE = <G, dRi^T Rj + Ri^T dRj> = <Rj G^T, dRi> + <Ri G, dRj>.
    const Mat3 g = edge_energy_dm(m);
    if (de_dri) *de_dri = rj * g.transpose();
    if (de_drj) *de_drj = ri * g;
  }
  return edge_energy_of(m);
}

}  // namespace hb
