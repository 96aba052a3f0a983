#include "write_vtk.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hbcli {
namespace {

struct File {
  FILE *f;
  std::string path;
  explicit File(const std::string &p) : f(std::fopen(p.c_str(), "w")), path(p) {
    if (!f) throw std::runtime_error("cannot write '" + p + "'");
  }
  ~File() {
    if (f) std::fclose(f);
  }
  File(const File &) = delete;
  File &operator=(const File &) = delete;
  void close() {
    const bool bad = std::ferror(f) != 0;
    const int rc = std::fclose(f);
    f = nullptr;
    if (bad || rc != 0) throw std::runtime_error("error while writing '" + path + "' (disk full?)");
  }
};

void header(FILE *f, const char *title, const char *type) {
  std::fprintf(f, "# vtk DataFile Version 3.0\n%s\nASCII\nDATASET %s\n", title, type);
}

void points(FILE *f, const double *xyz, int64_t n) {
  std::fprintf(f, "POINTS %lld double\n", (long long)n);
  for (int64_t i = 0; i < n; ++i) std::fprintf(f, "%.17g %.17g %.17g\n", xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
}

void int_scalars(FILE *f, const char *name, const int32_t *v, int64_t n) {
  std::fprintf(f, "SCALARS %s int 1\nLOOKUP_TABLE default\n", name);
  for (int64_t i = 0; i < n; ++i) std::fprintf(f, "%d\n", v[i]);
}

}  // namespace

void quaternion_to_matrix(const double *q, double r[9]) {
  double w = q[0], x = q[1], y = q[2], z = q[3];
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  if (n > 0) { w /= n; x /= n; y /= n; z /= n; } else { w = 1; }
  r[0] = 1 - 2 * (y * y + z * z); r[1] = 2 * (x * y - w * z);     r[2] = 2 * (x * z + w * y);
  r[3] = 2 * (x * y + w * z);     r[4] = 1 - 2 * (x * x + z * z); r[5] = 2 * (y * z - w * x);
  r[6] = 2 * (x * z - w * y);     r[7] = 2 * (y * z + w * x);     r[8] = 1 - 2 * (x * x + y * y);
}

void write_vtk_field(const std::string &path, const std::vector<double> &xyz, const std::vector<int64_t> &tets,
                     const int32_t *node_kind, const double *frames) {
  File out(path);
  FILE *f = out.f;
  const int64_t n = int64_t(xyz.size() / 3), nt = int64_t(tets.size() / 4);
  header(f, "hexblocks frame field", "UNSTRUCTURED_GRID");
  points(f, xyz.data(), n);
  std::fprintf(f, "CELLS %lld %lld\n", (long long)nt, (long long)(5 * nt));
  for (int64_t t = 0; t < nt; ++t)
    std::fprintf(f, "4 %lld %lld %lld %lld\n", (long long)tets[size_t(4 * t)], (long long)tets[size_t(4 * t + 1)],
                 (long long)tets[size_t(4 * t + 2)], (long long)tets[size_t(4 * t + 3)]);
  std::fprintf(f, "CELL_TYPES %lld\n", (long long)nt);
  for (int64_t t = 0; t < nt; ++t) std::fputs("10\n", f);
  if (node_kind || frames) std::fprintf(f, "POINT_DATA %lld\n", (long long)n);
  if (frames) {
    for (int axis = 0; axis < 3; ++axis) {
      std::fprintf(f, "VECTORS axis%d double\n", axis + 1);
      for (int64_t i = 0; i < n; ++i) {
        double r[9];
        quaternion_to_matrix(frames + 4 * i, r);
        std::fprintf(f, "%.9g %.9g %.9g\n", r[axis], r[3 + axis], r[6 + axis]);  // column `axis`
      }
    }
  }
  if (node_kind) int_scalars(f, "node_kind", node_kind, n);
  out.close();
}

void write_vtk_graph(const std::string &path, const GraphArrays &g) {
  File out(path);
  FILE *f = out.f;
  const int64_t nlv = g.num_lines > 0 ? g.line_offsets[g.num_lines] : 0;
  const int64_t np = g.num_points;
  header(f, "hexblocks singularity graph", "POLYDATA");
  std::fprintf(f, "POINTS %lld double\n", (long long)(nlv + np));
  for (int64_t i = 0; i < nlv; ++i)
    std::fprintf(f, "%.17g %.17g %.17g\n", g.line_xyz[3 * i], g.line_xyz[3 * i + 1], g.line_xyz[3 * i + 2]);
  for (int64_t i = 0; i < np; ++i)
    std::fprintf(f, "%.17g %.17g %.17g\n", g.point_xyz[3 * i], g.point_xyz[3 * i + 1], g.point_xyz[3 * i + 2]);
  if (np > 0) {
    std::fprintf(f, "VERTICES %lld %lld\n", (long long)np, (long long)(2 * np));
    for (int64_t i = 0; i < np; ++i) std::fprintf(f, "1 %lld\n", (long long)(nlv + i));
  }
  int64_t nl = 0, size = 0;
  for (int64_t l = 0; l < g.num_lines; ++l) {
    const int64_t k = g.line_offsets[l + 1] - g.line_offsets[l];
    if (k >= 1) { ++nl; size += k + 1; }
  }
  if (nl > 0) {
    std::fprintf(f, "LINES %lld %lld\n", (long long)nl, (long long)size);
    for (int64_t l = 0; l < g.num_lines; ++l) {
      const int64_t a = g.line_offsets[l], b = g.line_offsets[l + 1];
      if (b - a < 1) continue;
      std::fprintf(f, "%lld", (long long)(b - a));
      for (int64_t i = a; i < b; ++i) std::fprintf(f, " %lld", (long long)i);
      std::fputc('\n', f);
    }
  }
  if (np + nl > 0) {
    std::fprintf(f, "CELL_DATA %lld\n", (long long)(np + nl));
    // Cell order of legacy POLYDATA: vertices, then lines.
    const char *names[3] = {"valence", "kind", "is_point"};
    for (int a = 0; a < 3; ++a) {
      std::fprintf(f, "SCALARS %s int 1\nLOOKUP_TABLE default\n", names[a]);
      for (int64_t i = 0; i < np; ++i)
        std::fprintf(f, "%d\n", a == 0 ? -1 : a == 1 ? (g.point_kind ? g.point_kind[i] : 0) : 1);
      for (int64_t l = 0; l < g.num_lines; ++l) {
        if (g.line_offsets[l + 1] - g.line_offsets[l] < 1) continue;
        std::fprintf(f, "%d\n", a == 0 ? (g.line_valence ? g.line_valence[l] : 0)
                                : a == 1 ? (g.line_kind ? g.line_kind[l] : 0) : 0);
      }
    }
  }
  out.close();
}

void write_vtk_segments(const std::string &path, const GraphArrays &g) {
  File out(path);
  FILE *f = out.f;
  const int64_t nlv = g.num_lines > 0 ? g.line_offsets[g.num_lines] : 0;
  header(f, "hexblocks singular lines", "UNSTRUCTURED_GRID");
  points(f, g.line_xyz, nlv);
  int64_t ns = 0;
  for (int64_t l = 0; l < g.num_lines; ++l) ns += std::max<int64_t>(0, g.line_offsets[l + 1] - g.line_offsets[l] - 1);
  std::fprintf(f, "CELLS %lld %lld\n", (long long)ns, (long long)(3 * ns));
  for (int64_t l = 0; l < g.num_lines; ++l)
    for (int64_t i = g.line_offsets[l]; i + 1 < g.line_offsets[l + 1]; ++i)
      std::fprintf(f, "2 %lld %lld\n", (long long)i, (long long)(i + 1));
  std::fprintf(f, "CELL_TYPES %lld\n", (long long)ns);
  for (int64_t i = 0; i < ns; ++i) std::fputs("3\n", f);
  out.close();
}

void write_vtk_hex(const std::string &path, const double *xyz, int64_t n, const int64_t *hexes, int64_t nh,
                   const std::vector<double> &sj, const int32_t *block, const int32_t *node_class) {
  File out(path);
  FILE *f = out.f;
  header(f, "hexblocks hex mesh", "UNSTRUCTURED_GRID");
  points(f, xyz, n);
  std::fprintf(f, "CELLS %lld %lld\n", (long long)nh, (long long)(9 * nh));
  for (int64_t h = 0; h < nh; ++h) {
    std::fputc('8', f);
    for (int k = 0; k < 8; ++k) std::fprintf(f, " %lld", (long long)hexes[8 * h + k]);  // VTK order = Gmsh order
    std::fputc('\n', f);
  }
  std::fprintf(f, "CELL_TYPES %lld\n", (long long)nh);
  for (int64_t h = 0; h < nh; ++h) std::fputs("12\n", f);
  std::fprintf(f, "CELL_DATA %lld\nSCALARS scaled_jacobian double 1\nLOOKUP_TABLE default\n", (long long)nh);
  for (int64_t h = 0; h < nh; ++h) std::fprintf(f, "%.9g\n", sj[size_t(h)]);
  if (block) int_scalars(f, "block", block, nh);
  if (node_class) {
    std::fprintf(f, "POINT_DATA %lld\n", (long long)n);
    int_scalars(f, "node_class", node_class, n);
  }
  out.close();
}

void write_vtk_blocks(const std::string &path, const double *xyz, int64_t n, const BlockArrays &b) {
  File out(path);
  FILE *f = out.f;
  header(f, "hexblocks block structure", "POLYDATA");
  points(f, xyz, n);
  const int64_t ns = b.num_edges > 0 ? b.edge_offsets[b.num_edges] - b.num_edges : 0;  // segments
  if (b.num_faces > 0) {
    std::fprintf(f, "POLYGONS %lld %lld\n", (long long)b.num_faces, (long long)(5 * b.num_faces));
    for (int64_t i = 0; i < b.num_faces; ++i) {
      const int64_t *c = b.face_corners + 4 * i;
      std::fprintf(f, "4 %lld %lld %lld %lld\n", (long long)c[0], (long long)c[1], (long long)c[2], (long long)c[3]);
    }
  }
  if (ns > 0) {
    std::fprintf(f, "LINES %lld %lld\n", (long long)ns, (long long)(3 * ns));
    for (int64_t e = 0; e < b.num_edges; ++e)
      for (int64_t i = b.edge_offsets[e]; i + 1 < b.edge_offsets[e + 1]; ++i)
        std::fprintf(f, "2 %lld %lld\n", (long long)b.edge_nodes[i], (long long)b.edge_nodes[i + 1]);
  }
  if (b.num_faces + ns > 0) {
    // Cell order of legacy POLYDATA: polygons before lines (no vertices here).
    std::fprintf(f, "CELL_DATA %lld\n", (long long)(b.num_faces + ns));
    for (int a = 0; a < 3; ++a) {
      static const char *const names[3] = {"block", "other_block", "edge"};
      std::fprintf(f, "SCALARS %s int 1\nLOOKUP_TABLE default\n", names[a]);
      for (int64_t i = 0; i < b.num_faces; ++i) std::fprintf(f, "%d\n", a < 2 ? b.face_blocks[2 * i + a] : -1);
      for (int64_t e = 0; e < b.num_edges; ++e)
        for (int64_t i = b.edge_offsets[e]; i + 1 < b.edge_offsets[e + 1]; ++i)
          std::fprintf(f, "%lld\n", a < 2 ? -1LL : (long long)e);
    }
  }
  out.close();
}

}  // namespace hbcli
