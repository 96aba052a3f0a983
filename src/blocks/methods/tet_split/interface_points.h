// Where the tet split puts its new corners on the interfaces of a multi-volume mesh (the faces
// between tets of different volumes, TetMesh::tet_volume): as on the boundary
// (smooth_boundary_points.h), an edge's midpoint on the cubic Hermite curve through its ends
// with the normals of the interface there, a triangle's centre lifted by 4/3 of its edges' mean
// lift, rather than on the chords and facets, which cut through a curved interface (a ball in a
// box) by their sagitta. The normal at a vertex is the area-weighted mean over the triangles of
// the same interface (the same pair of volumes) around it; an edge where interfaces of different
// pairs meet (an inner curve), or where the interface has a crease (faces at more than 30
// degrees, or an end whose normal is that far from the edge's faces), keeps its plain midpoint.
#pragma once
#include <functional>
#include <vector>

#include "mesh/tet_mesh.h"

namespace hb {

struct InterfacePoints {
  std::vector<Index> edges, faces;  // interface edges and faces that get a lifted point
  std::vector<Vec3> edge_point, face_point;
};

// lifted(v): whether the points of an edge or face may leave its chord or facet at mesh node v
// (all its nodes must allow it). Empty on a mesh of one volume.
InterfacePoints interface_points(const TetMesh &mesh, const std::function<bool(Index)> &lifted);

}  // namespace hb
