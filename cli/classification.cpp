// Boundary faces of a tet mesh, matched against the CAD triangles.
#include "classification.h"

#include <algorithm>
#include <array>
#include <map>
#include <string>

namespace hbcli {

void drop_classification(TetInput &m) {
  m.node_dim.clear();
  m.node_tag.clear();
  m.tris.clear();
  m.tri_surface.clear();
  m.segs.clear();
  m.seg_curve.clear();
  m.inner_tris.clear();
  m.inner_tri_surface.clear();
}

void reconcile_classification(TetInput &m) {
  if (!m.classified()) return;
  using Face = std::array<int64_t, 3>;
  auto key = [](int64_t a, int64_t b, int64_t c) {
    Face f{a, b, c};
    std::sort(f.begin(), f.end());
    return f;
  };
  static const int tf[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::map<Face, int> count;
  for (size_t t = 0; t < m.tets.size() / 4; ++t)
    for (const auto &f : tf)
      ++count[key(m.tets[4 * t + f[0]], m.tets[4 * t + f[1]], m.tets[4 * t + f[2]])];
  size_t boundary = 0;
  for (const auto &kv : count) boundary += kv.second == 1;

  std::vector<int64_t> tris;
  std::vector<int32_t> tags;
  std::map<Face, int> seen;
  bool twice = false;
  for (size_t i = 0; i < m.tri_surface.size(); ++i) {
    const Face f = key(m.tris[3 * i], m.tris[3 * i + 1], m.tris[3 * i + 2]);
    auto it = count.find(f);
    if (it != count.end() && it->second == 2) {  // on a surface between two volumes
      m.inner_tris.insert(m.inner_tris.end(), {m.tris[3 * i], m.tris[3 * i + 1], m.tris[3 * i + 2]});
      m.inner_tri_surface.push_back(m.tri_surface[i]);
    }
    if (it == count.end() || it->second != 1) continue;  // interface or stray triangle
    if (seen[f]++) { twice = true; continue; }
    tris.insert(tris.end(), {m.tris[3 * i], m.tris[3 * i + 1], m.tris[3 * i + 2]});
    tags.push_back(m.tri_surface[i]);
  }
  if (twice || tags.size() != boundary) {
    m.warnings.push_back("the input's surface triangles do not cover the tet boundary exactly once (" +
                         std::to_string(tags.size()) + " of " + std::to_string(boundary) +
                         " boundary faces); ignoring its classification, features from the dihedral angle");
    drop_classification(m);
    return;
  }
  m.tris.swap(tris);
  m.tri_surface.swap(tags);

  // Interfaces between input volumes are inside the tet mesh: their nodes become volume
  // nodes (tag of an incident tet's volume), and segments off the boundary are dropped.
  std::vector<char> on_boundary(m.xyz.size() / 3, 0);
  for (int64_t v : m.tris) on_boundary[size_t(v)] = 1;
  size_t moved = 0;
  for (size_t t = 0; t < m.tets.size() / 4; ++t)
    for (int k = 0; k < 4; ++k) {
      const size_t v = size_t(m.tets[4 * t + size_t(k)]);
      if (!on_boundary[v] && m.node_dim[v] < 3) {
        m.node_dim[v] = 3;
        m.node_tag[v] = m.tet_volume.empty() ? 1 : m.tet_volume[t];
        ++moved;
      }
    }
  if (moved) {
    std::vector<int64_t> segs;
    std::vector<int32_t> curves;
    for (size_t i = 0; i < m.seg_curve.size(); ++i)
      if (on_boundary[size_t(m.segs[2 * i])] && on_boundary[size_t(m.segs[2 * i + 1])]) {
        segs.insert(segs.end(), {m.segs[2 * i], m.segs[2 * i + 1]});
        curves.push_back(m.seg_curve[i]);
      }
    m.segs.swap(segs);
    m.seg_curve.swap(curves);
  }
}

}  // namespace hbcli
