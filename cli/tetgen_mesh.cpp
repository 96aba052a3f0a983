// Closed surfaces tetrahedralized by TetGen ("pq1.414a<vol>Q"); the surface is checked
// first so that TetGen never sees input it cannot handle.
//
// libgmsh carries its own, different copy of TetGen's tetgenmesh class with the same
// symbol names. Linked normally, libtet's tetrahedralize() would bind to Gmsh's methods and
// crash; so libtet is loaded here with dlopen(RTLD_DEEPBIND), which makes it use its own.
// (HB_CLI_TETGEN_NO_DEEPBIND: a program without libgmsh -- the surface fuzz targets, whose
// sanitizer runtime refuses RTLD_DEEPBIND -- loads it plainly.)
// TetGen itself runs in a child process (isolated.h): it can crash on surfaces that pass the
// checks of clean_and_validate (docs/reliability.md).
#include <dlfcn.h>
#include <tetgen.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "input_mesh.h"
#include "isolated.h"
#include "surface.h"

namespace hbcli {
namespace {

const char *tetgen_reason(int code) {
  switch (code) {
    case 1: return "out of memory";
    case 2: return "internal error";
    case 3: return "the surface intersects itself";
    case 4: return "a feature is too small for the floating-point precision";
    case 5: return "two very close input facets";
    case 10: return "invalid input";
    default: return "failure";
  }
}

using TetrahedralizeFn = void (*)(char *, tetgenio *, tetgenio *, tetgenio *, tetgenio *);

TetrahedralizeFn load_tetgen() {
  static TetrahedralizeFn fn = nullptr;
  static std::string failure;
  if (fn) return fn;
  if (!failure.empty()) throw InputError(failure);
  const char *names[] = {
#ifdef HB_CLI_TETGEN_LIBRARY
      HB_CLI_TETGEN_LIBRARY,
#endif
      "libtet.so.1.5", "libtet.so"};
  std::string why;
  for (const char *name : names) {
#ifdef HB_CLI_TETGEN_NO_DEEPBIND
    void *h = dlopen(name, RTLD_NOW | RTLD_LOCAL);
#else
    void *h = dlopen(name, RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
#endif
    if (!h) {
      const char *e = dlerror();
      why = e ? e : name;
      continue;
    }
    // void tetrahedralize(char *, tetgenio *, tetgenio *, tetgenio * = NULL, tetgenio * = NULL)
    void *sym = dlsym(h, "_Z14tetrahedralizePcP8tetgenioS1_S1_S1_");
    if (sym) {
      fn = reinterpret_cast<TetrahedralizeFn>(sym);
      return fn;
    }
    why = std::string(name) + " has no tetrahedralize()";
  }
  failure = "cannot load TetGen (" + why + "); install the Debian package libtet1.5";
  throw InputError(failure);
}

// Regular-tet volume of edge h.
double tet_volume_of_edge(double h) { return h * h * h / (6.0 * std::sqrt(2.0)); }

// In the child: TetGen on the surface; answers the points and the corner indices of the tets.
void run_tetgen(const Surface &s, double max_volume, bool verbose, TetrahedralizeFn run, std::string &answer) {
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = int(s.num_vertices());
  in.pointlist = new REAL[s.xyz.size()];
  for (size_t i = 0; i < s.xyz.size(); ++i) in.pointlist[i] = s.xyz[i];
  in.numberoffacets = int(s.num_triangles());
  in.facetlist = new tetgenio::facet[size_t(in.numberoffacets)];
  for (int f = 0; f < in.numberoffacets; ++f) {
    tetgenio::facet &fc = in.facetlist[f];
    tetgenio::init(&fc);
    fc.numberofpolygons = 1;
    fc.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&fc.polygonlist[0]);
    fc.polygonlist[0].numberofvertices = 3;
    fc.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) fc.polygonlist[0].vertexlist[k] = int(s.tris[size_t(3 * f + k)]);
  }
  in.numberofholes = int(s.holes.size() / 3);
  if (in.numberofholes > 0) {
    in.holelist = new REAL[s.holes.size()];
    std::copy(s.holes.begin(), s.holes.end(), in.holelist);
  }
  char sw[64];
  std::snprintf(sw, sizeof sw, "pq1.414a%.6g%s", max_volume, verbose ? "" : "Q");
  try {
    run(sw, &in, &out, nullptr, nullptr);
  } catch (int code) {
    throw InputError(std::string("TetGen could not tetrahedralize the surface: ") + tetgen_reason(code));
  } catch (...) {
    throw InputError("TetGen could not tetrahedralize the surface");
  }
  if (out.numberoftetrahedra <= 0 || out.numberofcorners < 4)
    throw InputError("TetGen produced no tetrahedron (is the surface closed and not self-intersecting?)");
  std::vector<double> xyz(out.pointlist, out.pointlist + 3 * size_t(out.numberofpoints));
  std::vector<int64_t> tets(4 * size_t(out.numberoftetrahedra));
  for (int t = 0; t < out.numberoftetrahedra; ++t)
    for (int k = 0; k < 4; ++k)
      tets[4 * size_t(t) + size_t(k)] =
          out.tetrahedronlist[size_t(t) * size_t(out.numberofcorners) + size_t(k)] - out.firstnumber;
  Packer p(answer);
  p.put(xyz);
  p.put(tets);
}

void tetrahedralize_once(const Surface &s, double max_volume, bool verbose, TetInput &m) {
  const TetrahedralizeFn run = load_tetgen();  // here, so that a missing TetGen is said once
  // TetGen 1.5 crashes (in tetgenmesh::freememory, unwinding its own error) on some
  // self-intersecting surfaces that clean_and_validate lets through: hence the hint.
  Unpacker u(run_isolated("TetGen could not tetrahedralize the surface (does it intersect itself?)", "TetGen", !verbose,
                          [&](std::string &answer) { run_tetgen(s, max_volume, verbose, run, answer); }));
  u.get(m.xyz);
  u.get(m.tets);
  m.tet_volume.assign(m.tets.size() / 4, 1);
  for (int64_t v : m.tets)
    if (v < 0 || v >= m.num_nodes()) throw InputError("TetGen returned an invalid node index");
}

}  // namespace

TetInput read_surface_and_tetrahedralize(const std::string &path, const MeshingOptions &mo) {
  const std::string ext = file_extension(path);
  Surface s = ext == ".stl" ? read_stl(path)
            : ext == ".off" ? read_off(path)
            : ext == ".ply" ? read_ply(path)
                            : read_tetgen_plc(path);
  clean_and_validate(s, path);
  const bool holes_from_file = !s.holes.empty();
  const int cavities = holes_from_file ? int(s.holes.size() / 3) : find_cavities(s);
  TetInput m;
  m.kind = "surface";
  m.mesher = "tetgen";
  m.num_surface_triangles = s.num_triangles();
  const double volume = enclosed_volume(s);
  if (!(volume > 0)) throw InputError("'" + path + "' encloses no volume");
  // Default: the surface's mean edge length, but no coarser than ~kDefaultTets tets.
  double h = mo.size > 0 ? mo.size
                         : std::min(mean_edge_length(s), std::cbrt(6.0 * std::sqrt(2.0) * volume / kDefaultTets));
  if (mo.tets > 0) h = std::cbrt(6.0 * std::sqrt(2.0) * volume / double(mo.tets));
  m.mesh_size = h;
  tetrahedralize_once(s, tet_volume_of_edge(h), mo.verbose, m);
  if (mo.tets > 0) {  // one correction at most
    const double ratio = double(m.num_tets()) / double(mo.tets);
    if (ratio > 1.3 || ratio < 1 / 1.3) {
      m.mesh_size = h * std::cbrt(ratio);
      tetrahedralize_once(s, tet_volume_of_edge(m.mesh_size), mo.verbose, m);
    }
  }
  compact_nodes(m);
  if (cavities > 0)
    m.meshing = "TetGen at size " + std::to_string(m.mesh_size) + ", " + std::to_string(cavities) +
                (cavities > 1 ? " cavities" : " cavity") + " left empty (hole points " +
                (holes_from_file ? "from the file)" : "from the nesting of its shells)");
  return m;
}

}  // namespace hbcli
