// Eq. 4 of the paper: the cubic-symmetric closeness of two frames.
#include "frame/frame.h"

namespace hb {

double edge_energy(const Mat3 &ri, const Mat3 &rj) {
  const Mat3 m = ri.transpose() * rj;
  double e = 0.0;
  for (int k = 0; k < 3; ++k) e += cubic_h(m.col(k)) + cubic_h(m.row(k).transpose());
  return e;
}

}  // namespace hb
