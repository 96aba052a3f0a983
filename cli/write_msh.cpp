#include "write_msh.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace hbcli {
namespace {

using Groups = std::map<int32_t, std::vector<int64_t>>;  // entity id -> elements, in id order

// One entity line of $Entities: its bounding box and its physical groups.
void write_entity(FILE *f, int32_t id, const std::vector<int64_t> &elems, const int64_t *conn, int npe,
                  const std::vector<double> &xyz, const std::vector<int32_t> &physicals) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int64_t e : elems)
    for (int k = 0; k < npe; ++k) {
      const int64_t v = conn[e * npe + k];
      for (int d = 0; d < 3; ++d) {
        lo[d] = std::min(lo[d], xyz[size_t(3 * v + d)]);
        hi[d] = std::max(hi[d], xyz[size_t(3 * v + d)]);
      }
    }
  std::fprintf(f, "%d %.17g %.17g %.17g %.17g %.17g %.17g %zu", id, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2],
               physicals.size());
  for (int32_t p : physicals) std::fprintf(f, " %d", p);
  std::fprintf(f, " 0\n");
}

// The physical groups of every entity of one dimension, and the names to write: the input's
// groups of that dimension when it has any (use_input), else one group per entity, its own id,
// named "<prefix>_<id>".
struct Physicals {
  std::map<int32_t, std::vector<int32_t>> of_entity;
  std::vector<std::pair<int32_t, std::string>> names;
};

Physicals physicals_of(const Groups &entities, int dim, const std::vector<PhysicalGroup> *input, bool use_input,
                       const std::string &prefix) {
  Physicals p;
  bool any = false;
  if (input && use_input)
    for (const PhysicalGroup &g : *input) {
      if (g.dim != dim) continue;
      any = true;
      p.names.push_back({g.tag, g.name.empty() ? prefix + "_" + std::to_string(g.tag) : g.name});
      for (int32_t e : g.entities)
        if (entities.count(e)) p.of_entity[e].push_back(g.tag);
    }
  if (any) return p;
  for (const auto &g : entities) {
    p.of_entity[g.first] = {g.first};
    p.names.push_back({g.first, prefix + "_" + std::to_string(g.first)});
  }
  return p;
}

// The element blocks of one dimension; tag: the next element tag (1-based, running on).
void write_blocks(FILE *f, int dim, int type, const Groups &groups, const int64_t *conn, int npe, int64_t &tag) {
  for (const auto &g : groups) {
    std::fprintf(f, "%d %d %d %zu\n", dim, g.first, type, g.second.size());
    for (int64_t e : g.second) {
      std::fprintf(f, "%lld", (long long)tag++);
      for (int k = 0; k < npe; ++k) std::fprintf(f, " %lld", (long long)(conn[e * npe + k] + 1));
      std::fputc('\n', f);
    }
  }
}

}  // namespace

void write_msh41(const std::string &path, const MshVolumeMesh &m) {
  const std::vector<double> &xyz = *m.xyz;
  const int64_t nn = int64_t(xyz.size() / 3);
  Groups volumes, surfaces;
  for (int64_t e = 0; e < m.num_elements; ++e)
    volumes[m.group.empty() ? 1 : std::max<int32_t>(1, m.group[size_t(e)])].push_back(e);
  std::vector<int64_t> quad_conn;
  const int64_t nq = m.quads ? int64_t(m.quads->size()) : 0;
  for (int64_t q = 0; q < nq; ++q) {
    surfaces[std::max<int32_t>(1, (*m.quad_surface)[size_t(q)])].push_back(q);
    quad_conn.insert(quad_conn.end(), (*m.quads)[size_t(q)].begin(), (*m.quads)[size_t(q)].end());
  }

  FILE *f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  std::fprintf(f, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  const Physicals sp = physicals_of(surfaces, 2, m.input_groups, true, m.surface_prefix);
  const Physicals vp = physicals_of(volumes, 3, m.input_groups, m.volume_groups_are_input, m.group_prefix);
  std::fprintf(f, "$PhysicalNames\n%zu\n", sp.names.size() + vp.names.size());
  for (const auto &n : sp.names) std::fprintf(f, "2 %d \"%s\"\n", n.first, n.second.c_str());
  for (const auto &n : vp.names) std::fprintf(f, "3 %d \"%s\"\n", n.first, n.second.c_str());
  std::fprintf(f, "$EndPhysicalNames\n");

  static const std::vector<int32_t> kNone;
  auto of = [&](const Physicals &p, int32_t e) -> const std::vector<int32_t> & {
    const auto it = p.of_entity.find(e);
    return it == p.of_entity.end() ? kNone : it->second;
  };
  std::fprintf(f, "$Entities\n0 0 %zu %zu\n", surfaces.size(), volumes.size());
  for (const auto &g : surfaces) write_entity(f, g.first, g.second, quad_conn.data(), 4, xyz, of(sp, g.first));
  for (const auto &g : volumes) write_entity(f, g.first, g.second, m.conn, m.nodes_per_element, xyz, of(vp, g.first));
  std::fprintf(f, "$EndEntities\n");

  // All nodes in one block on the first volume entity; tags are 1-based indices.
  const int first = volumes.empty() ? 1 : volumes.begin()->first;
  std::fprintf(f, "$Nodes\n1 %lld 1 %lld\n3 %d 0 %lld\n", (long long)nn, (long long)nn, first, (long long)nn);
  for (int64_t i = 1; i <= nn; ++i) std::fprintf(f, "%lld\n", (long long)i);
  for (int64_t i = 0; i < nn; ++i)
    std::fprintf(f, "%.17g %.17g %.17g\n", xyz[size_t(3 * i)], xyz[size_t(3 * i + 1)], xyz[size_t(3 * i + 2)]);
  std::fprintf(f, "$EndNodes\n");

  const long long ne = (long long)(m.num_elements + nq);
  std::fprintf(f, "$Elements\n%zu %lld 1 %lld\n", surfaces.size() + volumes.size(), ne, ne);
  int64_t tag = 1;
  write_blocks(f, 2, 3, surfaces, quad_conn.data(), 4, tag);
  write_blocks(f, 3, m.element_type, volumes, m.conn, m.nodes_per_element, tag);
  std::fprintf(f, "$EndElements\n");
  const bool ok = !std::ferror(f);
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("error while writing '" + path + "' (disk full?)");
}

}  // namespace hbcli
