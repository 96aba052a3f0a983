// Surfaces from a CAD classification. The CAD surfaces are what the user's model says, so they
// win over any angle threshold: a smooth join between two CAD faces stays a feature, a sharp
// fold inside one CAD face does not. Every inconsistency is a Classification error naming the
// element, since the same arrays then drive the curves and corners.
#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

#include "core/error.h"
#include "mesh/mesh_internal.h"

namespace hb {
namespace detail {

namespace {

void check_indices(const std::vector<int64_t> &idx, int per, const char *what, int64_t nn) {
  for (size_t i = 0; i < idx.size(); ++i)
    if (idx[i] < 0 || idx[i] >= nn)
      fail(Status::Classification, std::string(what) + " " + std::to_string(i / size_t(per)) +
                                       " refers to node " + std::to_string(idx[i]) + " (valid: 0.." +
                                       std::to_string(nn - 1) + ")");
}

// Sorted distinct tags -> surface ids 0..n-1 in tag order.
void number_surfaces(TetMesh &m, const std::vector<int32_t> &tag_of_tri) {
  std::vector<int32_t> tags(tag_of_tri);
  std::sort(tags.begin(), tags.end());
  tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
  m.surface_cad_tag = tags;
  m.num_surfaces = int(tags.size());
  m.boundary_tri_surface.resize(tag_of_tri.size());
  for (size_t i = 0; i < tag_of_tri.size(); ++i)
    m.boundary_tri_surface[i] =
        Index(std::lower_bound(tags.begin(), tags.end(), tag_of_tri[i]) - tags.begin());
}

}  // namespace

void check_classification_arrays(const TetMesh &m, const MeshInput &in) {
  const size_t nn = m.points.size();
  if (in.node_dim.size() != nn || in.node_tag.size() != nn)
    fail(Status::Classification, "classification: " + std::to_string(in.node_dim.size()) +
                                     " node dimensions and " + std::to_string(in.node_tag.size()) +
                                     " node tags for " + std::to_string(nn) + " nodes");
  for (size_t v = 0; v < nn; ++v)
    if (in.node_dim[v] < 0 || in.node_dim[v] > 3)
      fail(Status::Classification, "node " + std::to_string(v) + " is classified on an entity of dimension " +
                                       std::to_string(in.node_dim[v]) + " (valid: 0..3)");
  if (in.tri.size() % 3 != 0 || in.tri_tag.size() * 3 != in.tri.size())
    fail(Status::Classification, "classification: " + std::to_string(in.tri.size()) +
                                     " triangle node indices and " + std::to_string(in.tri_tag.size()) +
                                     " triangle tags");
  if (in.seg.size() % 2 != 0 || in.seg_tag.size() * 2 != in.seg.size())
    fail(Status::Classification, "classification: " + std::to_string(in.seg.size()) +
                                     " segment node indices and " + std::to_string(in.seg_tag.size()) +
                                     " segment tags");
  check_indices(in.tri, 3, "classified triangle", int64_t(nn));
  check_indices(in.seg, 2, "classified segment", int64_t(nn));
}

bool cad_surfaces(TetMesh &m, const MeshInput &in, double feature_angle_deg) {
  const size_t nb = m.boundary_tris.size();
  std::vector<int32_t> tag(nb, 0);

  if (!in.tri.empty()) {
    // Every boundary face listed exactly once; remember which input triangle claimed it.
    std::vector<int64_t> claimed_by(nb, -1);
    std::map<Index, int32_t> sliver_tag;  // per removed sliver (boundary_slivers.cpp)
    const size_t ntri = in.tri_tag.size();
    for (size_t i = 0; i < ntri; ++i) {
      const Index a = Index(in.tri[3 * i]), b = Index(in.tri[3 * i + 1]), c = Index(in.tri[3 * i + 2]);
      const Index f = m.find_face(a, b, c);
      const Index sliver = f < 0 ? sliver_with_face(m, a, b, c, true) : -1;
      if (sliver >= 0) {  // its tag goes to the faces the removed sliver exposed
        sliver_tag.emplace(sliver, in.tri_tag[i]);
        continue;
      }
      if (f < 0)
        fail(Status::Classification, "classified triangle " + std::to_string(i) + " " +
                                         node_list({a, b, c}) + " is not a face of the mesh");
      if (m.face_tets[size_t(f)][1] >= 0)
        fail(Status::Classification, "classified triangle " + std::to_string(i) + " " +
                                         node_list({a, b, c}) +
                                         " is an inner face (only boundary faces can be classified)");
      const size_t bt = size_t(std::lower_bound(m.boundary_faces.begin(), m.boundary_faces.end(), f) -
                               m.boundary_faces.begin());
      if (claimed_by[bt] >= 0)
        fail(Status::Classification, "boundary face " + node_list({a, b, c}) +
                                         " is classified twice (triangles " +
                                         std::to_string(claimed_by[bt]) + " and " + std::to_string(i) + ")");
      claimed_by[bt] = int64_t(i);
      tag[bt] = in.tri_tag[i];
    }
    for (size_t bt = 0; bt < nb; ++bt)
      if (claimed_by[bt] < 0) {
        const auto &t = m.faces[size_t(m.boundary_faces[bt])];
        const auto from = sliver_tag.find(sliver_with_face(m, t[0], t[1], t[2], false));
        if (from != sliver_tag.end()) {
          tag[bt] = from->second;
          continue;
        }
        fail(Status::Classification, "boundary face " + node_list({t[0], t[1], t[2]}) +
                                         " is in no classified triangle (" + std::to_string(ntri) +
                                         " triangles for " + std::to_string(nb) + " boundary faces)");
      }
    number_surfaces(m, tag);
    return true;
  }

  // No triangles: a triangle with a node inside a CAD surface (dim 2) is on that surface.
  std::vector<char> decided(nb, 0);
  std::deque<Index> queue;
  for (size_t bt = 0; bt < nb; ++bt) {
    bool conflict = false;
    for (Index v : m.boundary_tris[bt]) {
      if (in.node_dim[size_t(v)] != 2) continue;
      if (decided[bt] && tag[bt] != in.node_tag[size_t(v)]) conflict = true;
      tag[bt] = in.node_tag[size_t(v)];
      decided[bt] = 1;
    }
    if (conflict) decided[bt] = 0;
    if (decided[bt]) queue.push_back(Index(bt));
  }
  // Triangles with only curve/corner nodes (in corners of faces, on thin strips) take the tag
  // of a decided neighbour across an edge that is neither a CAD segment nor sharp.
  std::vector<char> is_seg(m.edges.size(), 0);
  for (size_t i = 0; i + 1 < in.seg.size(); i += 2) {
    const Index e = m.find_edge(Index(in.seg[i]), Index(in.seg[i + 1]));
    if (e >= 0) is_seg[size_t(e)] = 1;
  }
  const std::vector<Vec3> n = unit_tri_normals(m);
  const double cos_limit = std::cos(feature_angle_deg * M_PI / 180.0);
  while (!queue.empty()) {
    const Index t = queue.front();
    queue.pop_front();
    for (Index e : m.face_edges[size_t(m.boundary_faces[size_t(t)])]) {
      if (is_seg[size_t(e)]) continue;
      const auto &two = m.edge_boundary_tris[size_t(e)];
      const Index o = two[0] == t ? two[1] : two[0];
      if (decided[size_t(o)] || n[size_t(t)].dot(n[size_t(o)]) < cos_limit) continue;
      decided[size_t(o)] = 1;
      tag[size_t(o)] = tag[size_t(t)];
      queue.push_back(o);
    }
  }
  for (char d : decided)
    if (!d) return false;
  number_surfaces(m, tag);
  return true;
}

}  // namespace detail
}  // namespace hb
