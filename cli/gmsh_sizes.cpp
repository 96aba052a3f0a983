#include "gmsh_sizes.h"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "work_limits.h"

namespace hbcli {
namespace {

// Edge length of a regular tet of volume v / n (Gmsh's Delaunay gives about 1.6 times as many
// tets as this count at that size).
double uniform_size(double volume, double tets) { return std::cbrt(6.0 * std::sqrt(2.0) * volume / tets); }
double uniform_count(double volume, double size) { return 6.0 * std::sqrt(2.0) * volume / (size * size * size); }
constexpr double kDelaunayExcess = 1.6;


std::string fmt(const char *f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

double model_volume() {
  double v = gmsh_occ_volume();
  if (v > 0) return v;
  gmsh::vectorpair vols;
  gmsh::model::getEntities(vols, 3);
  for (const auto &dt : vols) {  // built-in kernel: the bounding boxes
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(dt.first, dt.second, x0, y0, z0, x1, y1, z1);
    v += std::max(0.0, (x1 - x0) * (y1 - y0) * (z1 - z0));
  }
  return v;
}

double volume_or_throw() {
  const double v = model_volume();
  if (!(v > 0)) throw InputError("cannot estimate the model's volume to choose a mesh size");
  return v;
}

void generate(int dim) {
  gmsh::model::mesh::clear();
  gmsh::model::mesh::generate(dim);
}

void set_uniform(double h) {
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.MeshSizeMin", h);
}

// Tets the current surface mesh would give at the sizes of its triangles (before Delaunay's excess).
double tets_from_surface(double volume) {
  std::vector<std::size_t> tags, nodes, all;
  gmsh::model::mesh::getElementsByType(2, tags, nodes);
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(all, coord, param, -1, -1, true, false);
  std::map<std::size_t, size_t> at;
  for (size_t i = 0; i < all.size(); ++i) at[all[i]] = i;
  double area = 0;
  for (size_t t = 0; t + 2 < nodes.size(); t += 3) {
    const double *p[3];
    for (int k = 0; k < 3; ++k) p[k] = &coord[3 * at[nodes[t + size_t(k)]]];
    double u[3], w[3];
    for (int c = 0; c < 3; ++c) u[c] = p[1][c] - p[0][c], w[c] = p[2][c] - p[0][c];
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  if (tags.empty() || !(area > 0)) return 0;
  const double h = std::sqrt(4.0 * area / double(tags.size()) / std::sqrt(3.0));
  return uniform_count(volume, h);
}

double box_diagonal(int dim, int tag) {
  double x0, y0, z0, x1, y1, z1;
  gmsh::model::getBoundingBox(dim, tag, x0, y0, z0, x1, y1, z1);
  return std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (z1 - z0) * (z1 - z0));
}

// The default's sizes: curvature-based between floor and ceiling, every CAD point no coarser
// than half of its shortest curve (two elements across a short edge: a plate's thickness, a
// step, a fillet's end); every size times `scale` but the curvature's: a part coarsened for its
// many small features keeps kCurvatureElementsPerTurn around its holes and fillets, whose
// curves are only followed by hex edges (within a judge's 0.15 h) with that many.
void set_part_sizes(double ceiling, double scale, int &bounded_points) {
  const double hi = ceiling * scale, lo = hi / 5;
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", kCurvatureElementsPerTurn);
  gmsh::option::setNumber("Mesh.MeshSizeMax", hi);
  gmsh::option::setNumber("Mesh.MeshSizeMin", lo);
  gmsh::vectorpair points, curves;
  gmsh::model::getEntities(points, 0);
  gmsh::model::getEntities(curves, 1);
  std::map<int, double> size;
  for (const auto &p : points) size[p.second] = hi;
  const double model_extent = box_diagonal(-1, -1);
  for (const auto &c : curves) {
    // A degenerate curve (a sphere's or a cone's pole) is no feature: it would make its point,
    // and through the seam a whole meridian, as fine as the floor.
    const double extent = box_diagonal(1, c.second);
    if (!(extent > 1e-6 * model_extent)) continue;
    gmsh::vectorpair ends;
    gmsh::model::getBoundary({c}, ends, false, false, false);
    for (const auto &e : ends)
      if (e.first == 0 && size.count(e.second)) size[e.second] = std::min(size[e.second], std::max(lo, extent / 2));
  }
  bounded_points = 0;
  for (const auto &ps : size) {
    gmsh::model::mesh::setSize({{0, ps.first}}, ps.second);
    if (ps.second < hi) ++bounded_points;
  }
}

CadSizes mesh_part_default(const MeshAttempt &a) {
  CadSizes out;
  const double volume = volume_or_throw();
  const double ceiling = uniform_size(volume, kPartTets) * a.size_factor;
  int bounded = 0;
  double scale = 1;
  set_part_sizes(ceiling, scale, bounded);
  generate(3);
  const double first = double(gmsh_tet_count());
  // Many small features: coarsened (three times at most: the floor's sizes do not scale the
  // count exactly, and the curvature's stay), and said so.
  for (int k = 0; k < 3 && double(gmsh_tet_count()) > kMaxDefaultTets; ++k) {
    scale *= std::cbrt(double(gmsh_tet_count()) / kCorrectedTets);
    set_part_sizes(ceiling, scale, bounded);
    generate(3);
    out.warning = "the part's default sizes gave " + std::to_string(int64_t(first)) +
                  " tets; coarsened to keep the default near " + std::to_string(int64_t(kCorrectedTets)) +
                  " (choose with --size or --tets)";
  }
  out.mesh_size = ceiling * scale;
  out.how = "default sizes: at most " + fmt("%.4g", ceiling * scale) + ", at least " + fmt("%.4g", ceiling * scale / 5) +
            ", curvature " + fmt("%.3g", double(kCurvatureElementsPerTurn)) + " elements per turn, " +
            std::to_string(bounded) + " CAD points bounded by their shortest curve";
  return out;
}

// A uniform size, and for a tet target one correction towards it.
CadSizes mesh_uniform(double h, double target) {
  CadSizes out;
  set_uniform(h);
  generate(3);
  if (target > 0) {
    const double ratio = double(gmsh_tet_count()) / target;
    if (ratio > 1.3 || ratio < 1 / 1.3) {
      h *= std::cbrt(ratio);
      set_uniform(h);
      generate(3);
    }
  }
  out.mesh_size = h;
  out.how = "uniform size " + fmt("%.4g", h) + (target > 0 ? " for about " + std::to_string(int64_t(target)) + " tets" : "");
  return out;
}

// The file's own sizes, when its surface mesh says they give a moderate count; else not meshed.
bool mesh_own_sizes(const MeshAttempt &a, CadSizes &out) {
  const double volume = model_volume();
  gmsh::option::setNumber("Mesh.MeshSizeFactor", a.size_factor);
  if (gmsh_tet_count() == 0) generate(2);
  const double estimate = kDelaunayExcess * tets_from_surface(volume);
  const double own = gmsh_tet_count() > 0 ? double(gmsh_tet_count()) : estimate;
  const bool moderate = own >= kMinOwnTets && own <= 1.5 * kMaxDefaultTets;
  if (moderate && gmsh_tet_count() == 0) generate(3);
  const double got = double(gmsh_tet_count());
  gmsh::option::setNumber("Mesh.MeshSizeFactor", 1);
  if (moderate && got >= kMinOwnTets && got <= 2 * kMaxDefaultTets) {
    out.how = "the file's own sizes";
    return true;
  }
  // The count said is the one judged: the 3D mesh's when it was made, else the estimate (a
  // count too large is never meshed, so `got` is 0 then and says nothing about too few).
  const double said = moderate ? got : own;
  const std::string count = std::to_string(int64_t(said));
  out.warning = "the file's own mesh sizes give " + std::string(moderate ? "" : "about ") + count + " tets, " +
                (said < kMinOwnTets ? "too few for a good frame field" : "more than the default's range") +
                "; meshed at the part's default sizes instead (choose with --size or --tets)";
  return false;
}

}  // namespace

double gmsh_occ_volume() {
  double v = 0;
  try {
    gmsh::vectorpair occ_vols;
    gmsh::model::occ::getEntities(occ_vols, 3);
    for (const auto &dt : occ_vols) {
      double m = 0;
      gmsh::model::occ::getMass(3, dt.second, m);
      v += std::fabs(m);
    }
  } catch (...) {
    v = 0;
  }
  return v;
}

int64_t gmsh_tet_count() {
  std::vector<int> types;
  gmsh::model::mesh::getElementTypes(types, 3);
  int64_t n = 0;
  for (int t : types) {
    std::vector<std::size_t> tags, nodes;
    gmsh::model::mesh::getElementsByType(t, tags, nodes);
    n += int64_t(tags.size());
  }
  return n;
}

void check_fits_in_memory(const MeshingOptions &mo, double tets, const std::string &what) {
  if (mo.no_work_limit) return;
  const double most = most_tets(), bytes = 2 * memory_budget();
  if (tets <= most) return;
  throw InputError(what + " would give about " + fmt("%.3g", tets) + " tets, more than this machine's " +
                   fmt("%.3g", bytes / 1e9) + " GB of memory holds through the pipeline (about " +
                   fmt("%.3g", most) + " tets); choose a coarser size or fewer tets, or --no-work-limit to try anyway");
}

CadSizes mesh_cad_model(const MeshingOptions &mo, const MeshAttempt &a, bool own_sizes) {
  gmsh::option::setNumber("Mesh.Algorithm", a.algorithm_2d);
  gmsh::option::setNumber("Mesh.Algorithm3D", a.algorithm_3d);
  CadSizes out;
  if (mo.size > 0) {
    check_fits_in_memory(mo, kDelaunayExcess * uniform_count(volume_or_throw(), mo.size * a.size_factor),
                         "--size " + fmt("%g", mo.size));
    out = mesh_uniform(mo.size * a.size_factor, 0);
  } else if (mo.tets > 0) {
    check_fits_in_memory(mo, double(mo.tets), "--tets " + std::to_string(mo.tets));
    out = mesh_uniform(uniform_size(volume_or_throw(), kDelaunayExcess * double(mo.tets)) * a.size_factor,
                       double(mo.tets) / (a.size_factor * a.size_factor * a.size_factor));
  } else if (!own_sizes || !mesh_own_sizes(a, out)) {
    const std::string why = out.warning;
    out = mesh_part_default(a);
    if (!why.empty()) out.warning = why + (out.warning.empty() ? "" : "; " + out.warning);
  }
  out.how += ": " + std::to_string(gmsh_tet_count()) + " tets";
  return out;
}

}  // namespace hbcli
