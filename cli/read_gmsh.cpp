// CAD files meshed to tets by the Gmsh API, and tet meshes Gmsh reads, with classification.
#include <fcntl.h>
#include <gmsh.h>
#include <unistd.h>

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "msh2_check.h"
#include "classification.h"
#include "input_mesh.h"

namespace hbcli {
namespace {

// gmsh::initialize / finalize around one read; Gmsh throws on errors, with the message in
// its logger.
struct GmshSession {
  explicit GmshSession(bool verbose) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", verbose ? 1 : 0);
    gmsh::option::setNumber("General.NumThreads", 1);
    gmsh::option::setNumber("Mesh.ElementOrder", 1);
  }
  ~GmshSession() {
    try {
      gmsh::finalize();
    } catch (...) {
    }
  }
  GmshSession(const GmshSession &) = delete;
  GmshSession &operator=(const GmshSession &) = delete;
};

// OpenCASCADE's STEP/IGES readers write to stdout/stderr themselves, past Gmsh's
// General.Terminal; unless --verbose, both descriptors point to /dev/null meanwhile.
class Silence {
 public:
  explicit Silence(bool active) {
    if (!active) return;
    std::fflush(stdout);
    std::fflush(stderr);
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd < 0) return;
    saved_[0] = dup(1);
    saved_[1] = dup(2);
    dup2(null_fd, 1);
    dup2(null_fd, 2);
    close(null_fd);
  }
  ~Silence() {
    std::fflush(stdout);
    std::fflush(stderr);
    for (int k = 0; k < 2; ++k)
      if (saved_[k] >= 0) {
        dup2(saved_[k], k + 1);
        close(saved_[k]);
      }
  }
  Silence(const Silence &) = delete;
  Silence &operator=(const Silence &) = delete;

 private:
  int saved_[2] = {-1, -1};
};

std::string gmsh_error(const std::string &fallback) {
  std::string err;
  try {
    gmsh::logger::getLastError(err);
  } catch (...) {
  }
  return err.empty() ? fallback : err;
}

// Runs f; any Gmsh exception becomes an InputError naming `what`.
template <class F>
void gmsh_call(const std::string &what, F &&f) {
  try {
    f();
  } catch (const InputError &) {
    throw;
  } catch (...) {
    throw InputError(what + ": " + gmsh_error("Gmsh failed"));
  }
}

int64_t count_tets() {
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

double model_volume() {
  gmsh::vectorpair vols;
  gmsh::model::getEntities(vols, 3);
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
  if (v > 0) return v;
  for (const auto &dt : vols) {  // built-in kernel: the bounding boxes
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(dt.first, dt.second, x0, y0, z0, x1, y1, z1);
    v += std::max(0.0, (x1 - x0) * (y1 - y0) * (z1 - z0));
  }
  return v;
}

void set_size(double h) {
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.MeshSizeMin", h);
}

// Element types of dimension `dim` whose first nodes are those of a linear simplex of
// `corners` nodes (tets 4, triangles 3, lines 2); also reports other types of that dim.
void linear_elements(int dim, int tag, int corners, std::vector<std::size_t> &conn, int64_t &others) {
  std::vector<int> types;
  gmsh::model::mesh::getElementTypes(types, dim, tag);
  for (int t : types) {
    std::string name;
    int d = 0, order = 0, nn = 0, primary = 0;
    std::vector<double> local;
    gmsh::model::mesh::getElementProperties(t, name, d, order, nn, local, primary);
    std::vector<std::size_t> tags, nodes;
    gmsh::model::mesh::getElementsByType(t, tags, nodes, tag);
    if (primary != corners || nn <= 0) {
      others += int64_t(tags.size());
      continue;
    }
    for (size_t e = 0; e < tags.size(); ++e)
      for (int k = 0; k < corners; ++k) conn.push_back(nodes[e * size_t(nn) + size_t(k)]);
  }
}

}  // namespace

TetInput read_with_gmsh(const std::string &path, bool is_cad, const MeshingOptions &mo) {
  GmshSession session(mo.verbose);
  TetInput m;
  m.kind = is_cad ? "cad" : "tet mesh";
  m.mesher = is_cad ? "gmsh" : "none";
  Silence quiet(!mo.verbose);
  if (!is_cad) check_msh2_node_references(path);
  gmsh_call("cannot read '" + path + "'", [&] { gmsh::open(path); });

  gmsh::vectorpair vols;
  gmsh::model::getEntities(vols, 3);
  if (is_cad) {
    if (vols.empty()) throw InputError("'" + path + "' holds no volume to mesh");
    gmsh_call("meshing '" + path + "' failed", [&] {
      const bool already = count_tets() > 0;
      if (mo.size > 0) {
        set_size(mo.size);
        m.mesh_size = mo.size;
      } else if (mo.tets > 0) {
        const double v = model_volume();
        if (!(v > 0)) throw InputError("'" + path + "': cannot estimate its volume for --tets");
        m.mesh_size = std::cbrt(6.0 * std::sqrt(2.0) * v / double(mo.tets));
        set_size(m.mesh_size);
      }
      if (!already || mo.size > 0 || mo.tets > 0) {
        gmsh::model::mesh::clear();
        gmsh::model::mesh::generate(3);
      }
      if (mo.tets > 0) {  // one correction at most
        const double got = double(count_tets());
        const double ratio = got / double(mo.tets);
        if (got > 0 && (ratio > 1.3 || ratio < 1 / 1.3)) {
          m.mesh_size *= std::cbrt(ratio);
          set_size(m.mesh_size);
          gmsh::model::mesh::clear();
          gmsh::model::mesh::generate(3);
        }
      }
    });
  }

  gmsh_call("cannot extract the mesh of '" + path + "'", [&] {
    std::vector<std::size_t> node_tags;
    std::vector<double> coord, param;
    gmsh::model::mesh::getNodes(node_tags, coord, param, -1, -1, false, false);
    std::unordered_map<std::size_t, int64_t> index;
    index.reserve(node_tags.size());
    for (size_t i = 0; i < node_tags.size(); ++i) index.emplace(node_tags[i], int64_t(i));
    m.xyz = coord;
    for (double c : m.xyz)
      if (!std::isfinite(c)) throw InputError("'" + path + "' has a non-finite node coordinate");
    auto node = [&](std::size_t tag) {
      auto it = index.find(tag);
      if (it == index.end()) throw InputError("'" + path + "': element refers to unknown node " + std::to_string(tag));
      return it->second;
    };

    gmsh::model::getEntities(vols, 3);
    int64_t non_tets = 0;
    for (const auto &dt : vols) {
      std::vector<std::size_t> conn;
      linear_elements(3, dt.second, 4, conn, non_tets);
      for (std::size_t t : conn) m.tets.push_back(node(t));
      m.tet_volume.insert(m.tet_volume.end(), conn.size() / 4, dt.second);
    }
    if (non_tets > 0)
      throw InputError("'" + path + "' has " + std::to_string(non_tets) +
                       " volume elements that are not tetrahedra; a pure tet mesh is needed");
    if (m.tets.empty())
      throw InputError("'" + path + "' holds no tetrahedron" +
                       std::string(is_cad ? "" : " (a surface mesh? give it as .stl, .off or .ply)"));
    std::vector<int32_t> present;
    for (const auto &dt : vols) present.push_back(dt.second);
    m.num_input_volumes = int(vols.size());

    // Classification: surface triangles and curve segments per entity, node dim/tag.
    gmsh::vectorpair surfs, curves;
    gmsh::model::getEntities(surfs, 2);
    gmsh::model::getEntities(curves, 1);
    int64_t ignored = 0;
    for (const auto &dt : surfs) {
      std::vector<std::size_t> conn;
      linear_elements(2, dt.second, 3, conn, ignored);
      for (std::size_t t : conn) m.tris.push_back(node(t));
      m.tri_surface.insert(m.tri_surface.end(), conn.size() / 3, dt.second);
    }
    if (m.tris.empty()) return;  // no surface mesh: no classification
    for (const auto &dt : curves) {
      std::vector<std::size_t> conn;
      linear_elements(1, dt.second, 2, conn, ignored);
      for (std::size_t t : conn) m.segs.push_back(node(t));
      m.seg_curve.insert(m.seg_curve.end(), conn.size() / 2, dt.second);
    }
    const size_t n = m.xyz.size() / 3;
    m.node_dim.assign(n, 3);
    m.node_tag.assign(n, vols.empty() ? 1 : vols.front().second);
    gmsh::vectorpair all;
    gmsh::model::getEntities(all);
    for (const auto &dt : all) {
      std::vector<std::size_t> tags;
      std::vector<double> c, p;
      gmsh::model::mesh::getNodes(tags, c, p, dt.first, dt.second, false, false);
      for (std::size_t t : tags) {
        auto it = index.find(t);
        if (it == index.end()) continue;
        m.node_dim[size_t(it->second)] = dt.first;
        m.node_tag[size_t(it->second)] = dt.second;
      }
    }
  });

  compact_nodes(m);
  reconcile_classification(m);
  return m;
}

}  // namespace hbcli
