#include "blocks/methods/polycube/consistent_frames.h"

#include <deque>
#include <string>

#include "core/error.h"

namespace hb {

std::vector<Mat3> consistent_frames(const TetMesh &mesh, const FrameField &field) {
  const Index n = mesh.num_nodes();
  if (Index(field.size()) != n) fail(Status::InvalidArgument, "mesh_blocks: one frame per node expected");
  std::vector<char> used(n, 0);
  for (const auto &t : mesh.tets)
    for (Index v : t) used[v] = 1;
  Index root = 0;
  while (root < n && !used[root]) ++root;
  if (root == n) fail(Status::InvalidArgument, "mesh_blocks: the mesh has no tetrahedron");

  // Breadth-first: each node takes the representative closest to its parent's, so every tree
  // edge matches with the identity; the check below decides the non-tree edges.
  std::vector<Quat> q(field.begin(), field.end());
  std::vector<char> seen(n, 0);
  std::deque<Index> queue{root};
  seen[root] = 1;
  while (!queue.empty()) {
    const Index a = queue.front();
    queue.pop_front();
    for (Index k = mesh.node_edge_offsets[a]; k < mesh.node_edge_offsets[a + 1]; ++k) {
      const auto &e = mesh.edges[mesh.node_edges[k]];
      const Index b = e[0] == a ? e[1] : e[0];
      if (seen[b]) continue;
      seen[b] = 1;
      q[b] = align_to(q[a], q[b]);
      queue.push_back(b);
    }
  }
  for (Index v = 0; v < n; ++v)
    if (used[v] && !seen[v])
      fail(Status::NotImplemented, "block structures of meshes with several connected components are not implemented yet");

  Index mismatched = 0;
  for (const auto &e : mesh.edges)
    if (used[e[0]] && match_frames(q[e[0]], q[e[1]]).g != 0) ++mismatched;
  if (mismatched > 0)
    fail(Status::NotImplemented,
         "block structures need a globally consistent frame field: " + std::to_string(mismatched) +
             " edges keep a non-trivial matching (a hidden singularity, or a mesh that is not simply "
             "connected); not implemented yet");

  std::vector<Mat3> frames(n, Mat3::Identity());
  for (Index v = 0; v < n; ++v)
    if (used[v]) frames[v] = to_matrix(q[v]);
  return frames;
}

}  // namespace hb
