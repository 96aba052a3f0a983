// CAD files meshed to tets by the Gmsh API, and tet meshes Gmsh reads, with classification.
// Gmsh runs in a child process (isolated.h) and sends back the raw mesh (a GmshDump); the
// checks and the assembly into a TetInput are done here, in the caller.
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "msh2_check.h"
#include "msh_self_check.h"
#include "classification.h"
#include "input_mesh.h"
#include "gmsh_attempts.h"
#include "gmsh_sizes.h"
#include "isolated.h"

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
    if (primary != corners || nn <= 0 || nodes.size() < tags.size() * size_t(nn)) {
      others += int64_t(tags.size());
      continue;
    }
    for (size_t e = 0; e < tags.size(); ++e)
      for (int k = 0; k < corners; ++k) conn.push_back(nodes[e * size_t(nn) + size_t(k)]);
  }
}


// The linear elements of one model entity, as Gmsh gave them (node tags, not indices).
struct Block {
  int32_t dim = 0, tag = 0;
  int64_t others = 0;              // elements of that dimension that are not linear simplices
  std::vector<std::size_t> conn;   // dim + 1 node tags per element
};

// What the child sends back: the whole mesh and its entities, unchecked.
struct GmshDump {
  double mesh_size = 0;
  std::string sizes, warning;  // CAD: how the sizes were chosen (CadSizes)
  std::vector<std::size_t> node_tags;
  std::vector<double> coord;
  std::vector<Block> blocks;                       // volumes, then surfaces, then curves
  std::vector<int32_t> entity_dim, entity_tag;     // every entity ...
  std::vector<std::vector<std::size_t>> entity_nodes;  // ... and the nodes classified on it
  std::vector<PhysicalGroup> groups;               // the file's surface and volume groups
};

void pack(std::string &out, const GmshDump &d) {
  Packer p(out);
  p.put(d.mesh_size);
  p.put(d.sizes);
  p.put(d.warning);
  p.put(d.node_tags);
  p.put(d.coord);
  p.put(uint64_t(d.blocks.size()));
  for (const Block &b : d.blocks) {
    p.put(b.dim);
    p.put(b.tag);
    p.put(b.others);
    p.put(b.conn);
  }
  p.put(d.entity_dim);
  p.put(d.entity_tag);
  for (const auto &n : d.entity_nodes) p.put(n);
  p.put(uint64_t(d.groups.size()));
  for (const PhysicalGroup &g : d.groups) {
    p.put(g.dim);
    p.put(g.tag);
    p.put(g.name);
    p.put(g.entities);
  }
}

GmshDump unpack(std::string in) {
  GmshDump d;
  Unpacker u(std::move(in));
  u.get(d.mesh_size);
  u.get(d.sizes);
  u.get(d.warning);
  u.get(d.node_tags);
  u.get(d.coord);
  uint64_t nb = 0;
  u.get(nb);
  for (uint64_t i = 0; i < nb; ++i) {
    Block b;
    u.get(b.dim);
    u.get(b.tag);
    u.get(b.others);
    u.get(b.conn);
    d.blocks.push_back(std::move(b));
  }
  u.get(d.entity_dim);
  u.get(d.entity_tag);
  if (d.entity_tag.size() != d.entity_dim.size()) throw InputError("Gmsh's answer is inconsistent");
  d.entity_nodes.resize(d.entity_dim.size());
  for (auto &n : d.entity_nodes) u.get(n);
  uint64_t ng = 0;
  u.get(ng);
  for (uint64_t i = 0; i < ng; ++i) {
    PhysicalGroup g;
    u.get(g.dim);
    u.get(g.tag);
    u.get(g.name);
    u.get(g.entities);
    d.groups.push_back(std::move(g));
  }
  return d;
}

// The model's physical groups of surfaces and volumes, with their names and entities.
std::vector<PhysicalGroup> physical_groups() {
  std::vector<PhysicalGroup> out;
  for (int dim = 2; dim <= 3; ++dim) {
    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, dim);
    for (const auto &dt : groups) {
      PhysicalGroup g;
      g.dim = dt.first;
      g.tag = dt.second;
      gmsh::model::getPhysicalName(dt.first, dt.second, g.name);
      std::vector<int> ents;
      gmsh::model::getEntitiesForPhysicalGroup(dt.first, dt.second, ents);
      g.entities.assign(ents.begin(), ents.end());
      out.push_back(std::move(g));
    }
  }
  return out;
}

// In the child: opens the file, meshes a CAD model, and dumps the mesh. Only Gmsh calls here;
// everything that checks the data runs in the caller.
// attempt, log_fd: CAD only (gmsh_attempts.h).
GmshDump read_in_gmsh(const std::string &path, bool is_cad, const MeshingOptions &mo, const MeshAttempt &attempt,
                      int log_fd) {
  const GmshLog log(log_fd, is_cad && !mo.verbose);
  GmshSession session(mo.verbose || log.captures());
  GmshDump d;
  gmsh_call("cannot read '" + path + "'", [&] { gmsh::open(path); });
  if (is_cad) {
    gmsh::vectorpair vols;
    gmsh::model::getEntities(vols, 3);
    if (vols.empty()) throw InputError("'" + path + "' holds no volume to mesh");
    const bool own_sizes = file_extension(path) == ".geo";
    CadSizes sizes;
    log.meshing_starts();
    gmsh_call("'" + path + "': " + kMeshingFailed, [&] { sizes = mesh_cad_model(mo, attempt, own_sizes); });
    d.mesh_size = sizes.mesh_size;
    d.sizes = sizes.how;
    d.warning = sizes.warning;
  }
  gmsh_call("cannot extract the mesh of '" + path + "'", [&] {
    std::vector<double> param;
    gmsh::model::mesh::getNodes(d.node_tags, d.coord, param, -1, -1, false, false);
    for (int dim = 3; dim >= 1; --dim) {
      gmsh::vectorpair ents;
      gmsh::model::getEntities(ents, dim);
      for (const auto &dt : ents) {
        Block b;
        b.dim = dt.first;
        b.tag = dt.second;
        linear_elements(dim, dt.second, dim + 1, b.conn, b.others);
        d.blocks.push_back(std::move(b));
      }
    }
    gmsh::vectorpair all;
    gmsh::model::getEntities(all);
    for (const auto &dt : all) {
      std::vector<std::size_t> tags;
      std::vector<double> c, p;
      gmsh::model::mesh::getNodes(tags, c, p, dt.first, dt.second, false, false);
      d.entity_dim.push_back(dt.first);
      d.entity_tag.push_back(dt.second);
      d.entity_nodes.push_back(std::move(tags));
    }
    d.groups = physical_groups();
  });
  return d;
}

}  // namespace

TetInput read_with_gmsh(const std::string &path, bool is_cad, const MeshingOptions &mo) {
  TetInput m;
  m.kind = is_cad ? "cad" : "tet mesh";
  m.mesher = is_cad ? "gmsh" : "none";
  if (!is_cad) check_msh2_node_references(path);
  if (!is_cad) check_msh_self_consistency(path);
  const std::string what = "cannot read '" + path + "'";
  GmshDump d;
  if (is_cad) {
    const AttemptsResult r = run_mesh_attempts(what, !mo.verbose, [&](const MeshAttempt &a, int fd, std::string &out) {
      pack(out, read_in_gmsh(path, true, mo, a, fd));
    });
    d = unpack(r.answer);
    m.meshing = d.sizes + " (" + describe(r.attempt) +
                (r.index > 1 ? ", attempt " + std::to_string(r.index) + "; the first failed: " + r.first_failure : "") + ")";
  } else {
    d = unpack(run_isolated(what, "Gmsh", !mo.verbose,
                            [&](std::string &out) { pack(out, read_in_gmsh(path, false, mo, MeshAttempt{}, -1)); }));
  }
  m.mesh_size = d.mesh_size;
  m.groups = d.groups;
  if (!d.warning.empty()) m.warnings.push_back(d.warning);

  if (d.coord.size() != 3 * d.node_tags.size())
    throw InputError("'" + path + "': Gmsh gave " + std::to_string(d.coord.size()) + " coordinates for " +
                     std::to_string(d.node_tags.size()) + " nodes");
  std::unordered_map<std::size_t, int64_t> index;
  index.reserve(d.node_tags.size());
  for (size_t i = 0; i < d.node_tags.size(); ++i) index.emplace(d.node_tags[i], int64_t(i));
  m.xyz = d.coord;
  for (double c : m.xyz)
    if (!std::isfinite(c)) throw InputError("'" + path + "' has a non-finite node coordinate");

  // The elements of every entity of dimension `dim` into conn (node indices) and tags (the
  // entity's tag once per element); returns how many elements of that dimension were skipped.
  auto gather = [&](int dim, std::vector<int64_t> &conn, std::vector<int32_t> &tags) {
    int64_t others = 0;
    for (const Block &b : d.blocks) {
      if (b.dim != dim) continue;
      others += b.others;
      for (std::size_t t : b.conn) {
        auto it = index.find(t);
        if (it == index.end()) throw InputError("'" + path + "': element refers to unknown node " + std::to_string(t));
        conn.push_back(it->second);
      }
      tags.insert(tags.end(), b.conn.size() / size_t(dim + 1), b.tag);
    }
    return others;
  };

  const int64_t non_tets = gather(3, m.tets, m.tet_volume);
  if (non_tets > 0)
    throw InputError("'" + path + "' has " + std::to_string(non_tets) +
                     " volume elements that are not tetrahedra; a pure tet mesh is needed");
  if (m.tets.empty())
    throw InputError("'" + path + "' holds no tetrahedron" +
                     std::string(is_cad ? "" : " (a surface mesh? give it as .stl, .off or .ply)"));
  int32_t first_volume = 1;
  m.num_input_volumes = 0;
  for (const Block &b : d.blocks)  // the volumes with tets (a .msh lists the others too)
    if (b.dim == 3 && !b.conn.empty() && m.num_input_volumes++ == 0) first_volume = b.tag;

  // Classification: surface triangles and curve segments per entity, node dim/tag.
  gather(2, m.tris, m.tri_surface);
  if (!m.tris.empty()) {  // no surface mesh: no classification
    gather(1, m.segs, m.seg_curve);
    const size_t n = m.xyz.size() / 3;
    m.node_dim.assign(n, 3);
    m.node_tag.assign(n, first_volume);
    for (size_t e = 0; e < d.entity_nodes.size(); ++e)
      for (std::size_t t : d.entity_nodes[e]) {
        auto it = index.find(t);
        if (it == index.end()) continue;
        m.node_dim[size_t(it->second)] = d.entity_dim[e];
        m.node_tag[size_t(it->second)] = d.entity_tag[e];
      }
  }

  compact_nodes(m);
  reconcile_classification(m);
  return m;
}

}  // namespace hbcli
