// Stage 3 (hb_extract_graph): the singularity graph of the per-vertex frame field (Section 4).
#pragma once
#include <cstdint>
#include <vector>

#include "core/params.h"
#include "core/progress.h"
#include "field/frame_field.h"
#include "mesh/tet_mesh.h"

namespace hb {

enum class PointKind : int32_t { Inner = 0, Boundary = 1, Corner = 2, Curve = 3 };
enum class LineKind : int32_t { Inner = 0, Boundary = 1, Feature = 2 };

struct GraphPoint {
  Vec3 position;
  PointKind kind;
  Index face = -1;  // Boundary points: the singular boundary face (mesh face id) they lie on
  int valence = 0;  // Boundary points: valence of the singularity (3 or 5)
};

struct GraphLine {
  std::vector<Vec3> polyline;
  int valence = 0;             // 3 or 5; 0 for feature-curve lines
  LineKind kind = LineKind::Inner;
  int64_t end[2] = {-1, -1};   // graph point at each end, -1 when none (closed loop)
  bool closed = false;
};

struct SingularityGraph {
  std::vector<GraphPoint> points;
  std::vector<GraphLine> lines;
  // Per-face diagnosis.
  int64_t num_singular_faces = 0;
  // Improper faces (holonomy not a quarter turn) outside the singular points: no hex mesh can
  // follow them. Those inside a point (both tets in its cluster) are counted apart: there the
  // point's lines cross a face together before they separate.
  int64_t num_improper_faces = 0;
  int64_t num_improper_faces_in_points = 0;
  int64_t num_faces_in_points = 0;         // singular faces inside point clusters (no line's)
  std::vector<Vec3> improper_face_centroids;  // of the improper faces outside points
  std::vector<int64_t> singular_tets;      // tets with at least one singular face
  std::vector<Vec3> dangling_ends;         // lines ending inside the volume
  int64_t num_inner_points = 0;
  // Inner points where a chain of singular faces changes valence (3 <-> 5): the line's tangent
  // turns across the quarter turn's axis there. Each splits the chain into two lines; counted in
  // num_inner_points too. No hex mesh has such a point (a 3-line and a 5-line cannot meet
  // alone): the field is not meshable there.
  int64_t num_turning_points = 0;
  int64_t num_boundary_points = 0;
  int64_t num_boundary_lines = 0;

  void clear() { *this = SingularityGraph(); }
};

SingularityGraph extract_graph(const TetMesh &mesh, const FrameField &field, const Params &params,
                               const Progress &progress);

}  // namespace hb
