#include "blocks/methods/polycube/polycube_map.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SVD>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>

#include "blocks/methods/polycube/foldover_free_map.h"
#include "blocks/methods/polycube/param_untangle.h"
#include "core/error.h"
#include "core/disjoint_sets.h"

namespace hb {

namespace {

using NodeSets = DisjointSets<Index>;

// P1 element data: the gradients of the four hat functions and the volume.
struct Element {
  std::array<Vec3, 4> grad;
  double volume;
};

Element element(const TetMesh &mesh, const std::array<Index, 4> &t) {
  const Vec3 &p0 = mesh.points[t[0]];
  Mat3 j;
  j.col(0) = mesh.points[t[1]] - p0;
  j.col(1) = mesh.points[t[2]] - p0;
  j.col(2) = mesh.points[t[3]] - p0;
  const Mat3 inv = j.inverse();
  Element e;
  e.volume = j.determinant() / 6.0;
  for (int k = 0; k < 3; ++k) e.grad[k + 1] = inv.row(k).transpose();
  e.grad[0] = -(e.grad[1] + e.grad[2] + e.grad[3]);
  return e;
}

// The axis each boundary surface is aligned with: the frame column closest (in area-weighted
// mean |n . a_k|) to the triangle normals, required within 20 degrees.
std::vector<int> surface_axes(const TetMesh &mesh, const std::vector<Mat3> &frames) {
  const Index ns = mesh.num_surfaces;
  std::vector<std::array<double, 3>> score(ns, {{0, 0, 0}});
  std::vector<double> area(ns, 0.0);
  for (size_t b = 0; b < mesh.boundary_tris.size(); ++b) {
    const auto &t = mesh.boundary_tris[b];
    const Vec3 c = (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]);
    const double a = 0.5 * c.norm();
    if (!(a > 0)) continue;
    const Vec3 n = c.normalized();
    const Mat3 m = (frames[t[0]] + frames[t[1]] + frames[t[2]]) / 3.0;
    const Index s = mesh.boundary_tri_surface[b];
    for (int k = 0; k < 3; ++k) score[s][k] += a * std::abs(n.dot(m.col(k).normalized()));
    area[s] += a;
  }
  std::vector<int> axis(ns, -1);
  const double need = std::cos(20.0 * kPi / 180.0);
  for (Index s = 0; s < ns; ++s) {
    if (!(area[s] > 0)) continue;
    const auto &sc = score[s];
    const int k = int(std::max_element(sc.begin(), sc.end()) - sc.begin());
    if (sc[k] / area[s] < need)
      fail(Status::NotImplemented,
           "boundary surface " + std::to_string(s) + " is aligned with no frame axis (mean |n.a| = " +
               std::to_string(sc[k] / area[s]) + "): curved or oblique boundaries need singular lines or "
               "a general polycube deformation, not implemented yet");
    axis[s] = k;
  }
  return axis;
}

// One coordinate: least squares with the nodes of each group in `groups` (union-find roots)
// sharing an unknown. The unknown of `fixed` is removed (set to 0) against the constant null
// space. Conjugate gradients rather than a sparse Cholesky: a merged surface unknown is a dense
// row and column, whose fill-in makes the factorization slow (12 s at 37k tets), while CG
// only needs products. It starts from u = x . a_k, exact when the field is constant.
std::vector<double> solve_coordinate(const TetMesh &mesh, const std::vector<Element> &elems,
                                     const std::vector<Mat3> &tet_axes, const std::vector<Mat3> &frames, int k,
                                     NodeSets &groups, const std::vector<char> &used, Index fixed) {
  const Index n = mesh.num_nodes();
  std::vector<Index> unknown(n, -1);
  Index nu = 0;
  const Index fixed_root = groups.find(fixed);
  for (Index v = 0; v < n; ++v) {
    if (!used[v]) continue;
    const Index r = groups.find(v);
    if (r == fixed_root) continue;
    if (unknown[r] < 0) unknown[r] = nu++;
    unknown[v] = unknown[r];
  }
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(elems.size() * 16);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nu);
  for (size_t t = 0; t < elems.size(); ++t) {
    const auto &tet = mesh.tets[t];
    const Element &e = elems[t];
    const Vec3 a = tet_axes[t].col(k);
    for (int i = 0; i < 4; ++i) {
      const Index ui = unknown[tet[i]];
      if (ui < 0) continue;
      rhs[ui] += e.volume * e.grad[i].dot(a);
      for (int j = 0; j < 4; ++j) {
        const Index uj = unknown[tet[j]];
        if (uj >= 0) trip.emplace_back(ui, uj, e.volume * e.grad[i].dot(e.grad[j]));
      }
    }
  }
  Eigen::SparseMatrix<double> a(nu, nu);
  a.setFromTriplets(trip.begin(), trip.end());
  Eigen::VectorXd guess = Eigen::VectorXd::Zero(nu), count = Eigen::VectorXd::Zero(nu);
  const double offset = mesh.points[fixed].dot(frames[fixed].col(k));
  for (Index v = 0; v < n; ++v)
    if (unknown[v] >= 0) {
      guess[unknown[v]] += mesh.points[v].dot(frames[v].col(k)) - offset;
      count[unknown[v]] += 1;
    }
  guess = guess.cwiseQuotient(count);
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(1e-12);
  cg.setMaxIterations(std::max<Index>(1000, 4 * nu));
  cg.compute(a);
  const Eigen::VectorXd x = cg.solveWithGuess(rhs, guess);
  if (cg.info() != Eigen::Success)
    fail(Status::Numerical, "mesh_blocks: the parametrization solve did not converge (residual " +
                                std::to_string(cg.error()) + " after " + std::to_string(cg.iterations()) + " iterations)");
  std::vector<double> u(n, 0.0);
  for (Index v = 0; v < n; ++v)
    if (unknown[v] >= 0) u[v] = x[unknown[v]];
  return u;
}

// Tets whose parametric volume is not above 1e-8 of their physical one.
Index count_folded(const TetMesh &mesh, const std::vector<Element> &elems, const std::vector<Vec3> &uvw) {
  Index folded = 0;
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto &tet = mesh.tets[t];
    Mat3 j;
    for (int c = 0; c < 3; ++c) j.col(c) = uvw[size_t(tet[size_t(c + 1)])] - uvw[size_t(tet[0])];
    folded += !(j.determinant() / 6.0 / elems[t].volume > 1e-8);
  }
  return folded;
}

}  // namespace

PolycubeMap compute_polycube_map(const TetMesh &mesh, const std::vector<Mat3> &frames, double merge_tolerance) {
  PolycubeRelaxation relax;
  relax.foldover_free = true;
  return compute_polycube_map(mesh, frames, mesh.boundary_tri_surface, surface_axes(mesh, frames), merge_tolerance,
                              relax);
}

PolycubeMap compute_polycube_map(const TetMesh &mesh, const std::vector<Mat3> &frames,
                                 const std::vector<Index> &tri_chart, const std::vector<int> &chart_axis,
                                 double merge_tolerance, const PolycubeRelaxation &relax) {
  const Index n = mesh.num_nodes();
  const Index num_charts = Index(chart_axis.size());
  PolycubeMap map;
  map.chart_axis = chart_axis;

  std::vector<char> used(n, 0);
  std::vector<Element> elems(mesh.tets.size());
  std::vector<Mat3> tet_axes(mesh.tets.size());
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto &tet = mesh.tets[t];
    elems[t] = element(mesh, tet);
    tet_axes[t] = (frames[tet[0]] + frames[tet[1]] + frames[tet[2]] + frames[tet[3]]) / 4.0;
    for (Index v : tet) used[v] = 1;
  }
  const Index fixed = mesh.tets.front()[0];

  // One representative node per chart; groups[k] merges the nodes of the axis-k charts.
  std::vector<Index> chart_node(size_t(num_charts), -1);
  std::vector<NodeSets> groups(3, NodeSets(size_t(n)));
  for (size_t b = 0; b < mesh.boundary_tris.size(); ++b) {
    const Index s = tri_chart[b];
    const int k = map.chart_axis[s];
    if (k < 0) continue;
    const auto &t = mesh.boundary_tris[b];
    if (chart_node[s] < 0) chart_node[s] = t[0];
    groups[k].unite(t[0], t[1]);
    groups[k].unite(t[0], t[2]);
  }

  map.uvw.assign(n, Vec3::Zero());
  for (int k = 0; k < 3; ++k) {
    std::vector<double> u = solve_coordinate(mesh, elems, tet_axes, frames, k, groups[k], used, fixed);
    // Charts whose planes nearly coincide go on one plane: merge their unknowns, solve again.
    std::vector<std::pair<double, Index>> values;
    for (Index s = 0; s < num_charts; ++s)
      if (map.chart_axis[s] == k && chart_node[s] >= 0) values.emplace_back(u[chart_node[s]], chart_node[s]);
    std::sort(values.begin(), values.end());
    bool merged = false;
    for (size_t i = 1; i < values.size(); ++i)
      if (values[i].first - values[i - 1].first < merge_tolerance &&
          groups[k].find(values[i].second) != groups[k].find(values[i - 1].second)) {
        groups[k].unite(values[i].second, values[i - 1].second);
        merged = true;
      }
    if (merged) u = solve_coordinate(mesh, elems, tet_axes, frames, k, groups[k], used, fixed);
    for (Index v = 0; v < n; ++v) map.uvw[v][k] = u[v];
    std::vector<double> &planes = map.planes[k];
    for (const auto &sv : values) planes.push_back(u[sv.second]);
    std::sort(planes.begin(), planes.end());
    planes.erase(std::unique(planes.begin(), planes.end()), planes.end());  // merged ones are bit-equal
  }

  for (int it = 0; it < relax.rigid_iterations; ++it) {
    // Local step: per tet, the rotation nearest its Jacobian (polar decomposition) becomes
    // its target; global step: the coordinates solved again with the merged charts.
    for (size_t t = 0; t < mesh.tets.size(); ++t) {
      Mat3 j;  // rows: grad u_k
      for (int k = 0; k < 3; ++k) {
        Vec3 g = Vec3::Zero();
        for (int i = 0; i < 4; ++i) g += map.uvw[mesh.tets[t][i]][k] * elems[t].grad[i];
        j.row(k) = g.transpose();
      }
      Eigen::JacobiSVD<Mat3> svd(j, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Mat3 q = svd.matrixU() * svd.matrixV().transpose();
      if (q.determinant() < 0) {
        Mat3 u = svd.matrixU();
        u.col(2) *= -1;
        q = u * svd.matrixV().transpose();
      }
      tet_axes[t] = q.transpose();
    }
    for (int k = 0; k < 3; ++k) {
      const std::vector<double> u = solve_coordinate(mesh, elems, tet_axes, frames, k, groups[k], used, fixed);
      for (Index v = 0; v < n; ++v) map.uvw[v][k] = u[v];
    }
  }
  if (relax.rigid_iterations > 0)
    for (int k = 0; k < 3; ++k) {
      std::vector<double> &planes = map.planes[k];
      planes.clear();
      for (Index s = 0; s < num_charts; ++s)
        if (map.chart_axis[s] == k && chart_node[s] >= 0) planes.push_back(map.uvw[chart_node[s]][k]);
      std::sort(planes.begin(), planes.end());
      planes.erase(std::unique(planes.begin(), planes.end()), planes.end());
    }

  std::vector<int> tri_axis(mesh.boundary_tris.size());
  for (size_t b = 0; b < tri_axis.size(); ++b) tri_axis[b] = chart_axis[size_t(tri_chart[b])];
  // Where some folds cannot be undone (nodes pinned by the planes), the foldover-free energy
  // spreads the inversion over more tets: its map is kept only if it folds fewer.
  const Index folded_ls = relax.foldover_free ? count_folded(mesh, elems, map.uvw) : 0;
  if (folded_ls > 0) {
    std::vector<Vec3> untangled = map.uvw;
    untangle_foldover_free(mesh, polycube_free_coordinates(mesh, tri_axis), untangled);
    if (count_folded(mesh, elems, untangled) < folded_ls) map.uvw.swap(untangled);
  }
  if (relax.untangle && count_folded(mesh, elems, map.uvw) > 0) untangle_param_map(mesh, tri_axis, map.uvw);
  // The block construction below needs an injective map; a fold means the field is beyond
  // this slice (e.g. a boundary that the frame axes follow only roughly).
  Index folded = 0, worst = -1;
  double min_ratio = 1e300;
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto &tet = mesh.tets[t];
    Mat3 j;
    for (int c = 0; c < 3; ++c) j.col(c) = map.uvw[tet[c + 1]] - map.uvw[tet[0]];
    const double ratio = j.determinant() / 6.0 / elems[t].volume;
    if (ratio < min_ratio) min_ratio = ratio, worst = Index(t);
    if (!(ratio > 1e-8)) {
      ++folded;
      if (relax.folded_tets) relax.folded_tets->push_back(Index(t));
    }
  }
  if (folded > 0) {
    Vec3 at = Vec3::Zero();
    for (Index v : mesh.tets[size_t(worst)]) at += mesh.points[size_t(v)] / 4.0;
    char where[96];
    std::snprintf(where, sizeof where, ", the worst at (%.3f, %.3f, %.3f)", at.x(), at.y(), at.z());
    fail(Status::NotImplemented, "the polycube parametrization folds (" + std::to_string(folded) +
                                     " tets inverted or flat, minimum volume ratio " + std::to_string(min_ratio) + where +
                                     "): not implemented yet for this field");
  }
  for (int k = 0; k < 3; ++k)
    if (map.planes[k].size() < 2)
      fail(Status::NotImplemented, "the boundary bounds the domain along only " + std::to_string(map.planes[k].size()) +
                                       " plane(s) of parameter axis " + std::to_string(k) +
                                       ": not a polycube-like domain, not implemented yet");
  return map;
}

}  // namespace hb
