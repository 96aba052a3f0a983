#include "write_msh.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>

namespace hbcli {

void write_msh41(const std::string &path, const MshVolumeMesh &m) {
  const std::vector<double> &xyz = *m.xyz;
  const int64_t nn = int64_t(xyz.size() / 3);
  // Elements grouped by entity, in the order of their ids.
  std::map<int32_t, std::vector<int64_t>> by_group;
  for (int64_t e = 0; e < m.num_elements; ++e)
    by_group[m.group.empty() ? 1 : std::max<int32_t>(1, m.group[size_t(e)])].push_back(e);

  FILE *f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  std::fprintf(f, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  std::fprintf(f, "$PhysicalNames\n%zu\n", by_group.size());
  for (const auto &g : by_group) std::fprintf(f, "3 %d \"%s_%d\"\n", g.first, m.group_prefix.c_str(), g.first);
  std::fprintf(f, "$EndPhysicalNames\n");

  std::fprintf(f, "$Entities\n0 0 0 %zu\n", by_group.size());
  for (const auto &g : by_group) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int64_t e : g.second)
      for (int k = 0; k < m.nodes_per_element; ++k) {
        const int64_t v = m.conn[e * m.nodes_per_element + k];
        for (int d = 0; d < 3; ++d) {
          lo[d] = std::min(lo[d], xyz[size_t(3 * v + d)]);
          hi[d] = std::max(hi[d], xyz[size_t(3 * v + d)]);
        }
      }
    std::fprintf(f, "%d %.17g %.17g %.17g %.17g %.17g %.17g 1 %d 0\n", g.first, lo[0], lo[1], lo[2], hi[0], hi[1],
                 hi[2], g.first);
  }
  std::fprintf(f, "$EndEntities\n");

  // All nodes in one block on the first volume entity; tags are 1-based indices.
  const int first = by_group.empty() ? 1 : by_group.begin()->first;
  std::fprintf(f, "$Nodes\n1 %lld 1 %lld\n3 %d 0 %lld\n", (long long)nn, (long long)nn, first, (long long)nn);
  for (int64_t i = 1; i <= nn; ++i) std::fprintf(f, "%lld\n", (long long)i);
  for (int64_t i = 0; i < nn; ++i)
    std::fprintf(f, "%.17g %.17g %.17g\n", xyz[size_t(3 * i)], xyz[size_t(3 * i + 1)], xyz[size_t(3 * i + 2)]);
  std::fprintf(f, "$EndNodes\n");

  std::fprintf(f, "$Elements\n%zu %lld 1 %lld\n", by_group.size(), (long long)m.num_elements,
               (long long)m.num_elements);
  int64_t tag = 1;
  for (const auto &g : by_group) {
    std::fprintf(f, "3 %d %d %zu\n", g.first, m.element_type, g.second.size());
    for (int64_t e : g.second) {
      std::fprintf(f, "%lld", (long long)tag++);
      for (int k = 0; k < m.nodes_per_element; ++k)
        std::fprintf(f, " %lld", (long long)(m.conn[e * m.nodes_per_element + k] + 1));
      std::fputc('\n', f);
    }
  }
  std::fprintf(f, "$EndElements\n");
  const bool ok = !std::ferror(f);
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("error while writing '" + path + "' (disk full?)");
}

}  // namespace hbcli
