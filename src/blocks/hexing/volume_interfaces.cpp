#include "blocks/hexing/volume_interfaces.h"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "blocks/structure/hex_topology.h"
#include "core/error.h"

namespace hb {

namespace {

struct HexFace {
  std::array<Index, 4> key;  // sorted node ids
  int32_t volume;
};

// Every hex face with its hex's volume, sorted by nodes: a face between two volumes is a
// run of two entries with different volumes.
std::vector<HexFace> faces_by_nodes(const BlockMeshResult &out) {
  std::vector<HexFace> faces;
  faces.reserve(6 * out.hexes.size());
  for (size_t h = 0; h < out.hexes.size(); ++h)
    for (const auto &f : kHexFaces) {
      HexFace face{{out.hexes[h][size_t(f[0])], out.hexes[h][size_t(f[1])], out.hexes[h][size_t(f[2])],
                    out.hexes[h][size_t(f[3])]},
                   out.hex_volume[h]};
      std::sort(face.key.begin(), face.key.end());
      faces.push_back(face);
    }
  std::sort(faces.begin(), faces.end(), [](const HexFace &a, const HexFace &b) { return a.key < b.key; });
  return faces;
}

}  // namespace

void assign_hex_volumes(const TetMesh &mesh, const BlockStructure &s, BlockMeshResult &out) {
  out.hex_volume.clear();
  out.node_pinned.clear();
  if (mesh.tet_volume.empty() || mesh.num_volumes < 2) return;
  out.hex_volume.resize(out.hexes.size());
  for (size_t h = 0; h < out.hexes.size(); ++h) {
    const int32_t b = out.hex_block[h];
    const Index t = b >= 0 && size_t(b) < s.block_tet.size() ? s.block_tet[size_t(b)] : -1;
    if (t < 0 || size_t(t) >= mesh.tet_volume.size())
      fail(Status::Internal, "block " + std::to_string(b) + " does not say which tet it covers: its volume is unknown");
    out.hex_volume[h] = mesh.tet_volume[size_t(t)];
  }
  out.node_pinned.assign(out.nodes.size(), 0);
  const std::vector<HexFace> faces = faces_by_nodes(out);
  for (size_t i = 0; i + 1 < faces.size(); ++i) {
    if (faces[i].key != faces[i + 1].key || faces[i].volume == faces[i + 1].volume) continue;
    for (Index v : faces[i].key) out.node_pinned[size_t(v)] = 1;
  }
}

}  // namespace hb
