// The helpers every reader shares (cli/input_mesh.h); apart from read_input.cpp so that a reader
// can be linked without the others (the fuzz targets in tests/fuzz/ link one family each).
#include <algorithm>
#include <cctype>

#include "input_mesh.h"

namespace hbcli {

std::string file_extension(const std::string &path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

void compact_nodes(TetInput &m) {
  const int64_t n = m.num_nodes();
  std::vector<int64_t> map(size_t(n), -1);
  int64_t next = 0;
  for (int64_t v : m.tets)
    if (map[size_t(v)] < 0) map[size_t(v)] = next++;
  if (next == n) return;
  std::vector<double> xyz(size_t(3 * next));
  for (int64_t i = 0; i < n; ++i)
    if (map[size_t(i)] >= 0)
      for (int k = 0; k < 3; ++k) xyz[size_t(3 * map[size_t(i)] + k)] = m.xyz[size_t(3 * i + k)];
  m.xyz.swap(xyz);
  for (int64_t &v : m.tets) v = map[size_t(v)];
  if (!m.node_dim.empty()) {
    std::vector<int32_t> dim(static_cast<size_t>(next)), tag(static_cast<size_t>(next));
    for (int64_t i = 0; i < n; ++i)
      if (map[size_t(i)] >= 0) {
        dim[size_t(map[size_t(i)])] = m.node_dim[size_t(i)];
        tag[size_t(map[size_t(i)])] = m.node_tag[size_t(i)];
      }
    m.node_dim.swap(dim);
    m.node_tag.swap(tag);
  }
  // Elements that lose a node are dropped.
  auto remap = [&](std::vector<int64_t> &conn, std::vector<int32_t> &tags, size_t k) {
    std::vector<int64_t> c;
    std::vector<int32_t> t;
    for (size_t e = 0; e < tags.size(); ++e) {
      bool ok = true;
      for (size_t j = 0; j < k; ++j) ok = ok && map[size_t(conn[e * k + j])] >= 0;
      if (!ok) continue;
      for (size_t j = 0; j < k; ++j) c.push_back(map[size_t(conn[e * k + j])]);
      t.push_back(tags[e]);
    }
    conn.swap(c);
    tags.swap(t);
  };
  remap(m.tris, m.tri_surface, 3);
  remap(m.segs, m.seg_curve, 2);
}

}  // namespace hbcli
