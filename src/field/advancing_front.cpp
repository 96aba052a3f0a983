// Section 3.1: the advancing front. The steadiest candidate (Eq. 3, weighted by its distance
// to the boundary) is filled first, so that singularities form where the field must turn,
// not along the medial object.
//
// The paper's selection is O(n^2). Here: the ball of Eq. 3 is bounded (params.front_radius mean
// edge lengths) and answered by a spatial grid; candidates sit in a min-heap with lazy updates:
// filling a node only bumps the version of the candidates in its ball, and a popped entry whose
// version is old is re-scored and pushed again. quadratic = true keeps the literal rule (scan
// every candidate each step, re-score eagerly) as the benchmark's reference.
#include <cmath>
#include <queue>
#include <vector>

#include "field/field_internal.h"
#include "mesh/spatial_grid.h"

namespace hb {

namespace {

struct Entry {
  double score;
  Index node;
  int version;
  // Min-heap on the score; ties broken by node number, so the order is deterministic.
  bool operator<(const Entry &o) const { return score != o.score ? score > o.score : node > o.node; }
};

class Front {
 public:
  Front(const TetMesh &mesh, const Params &params, FrameField &field, std::vector<char> &assigned)
      : mesh_(mesh),
        field_(field),
        assigned_(assigned),
        grid_(mesh.points, mesh.mean_edge_length),
        radius_(params.front_radius * mesh.mean_edge_length),
        version_(mesh.num_nodes(), 0),
        queued_(mesh.num_nodes(), 0) {}

  // Candidates may be restricted to surface nodes (the surfaces-first phase).
  void run(bool surface_only, bool quadratic, const Progress &progress, Index &filled, Index total) {
    surface_only_ = surface_only;
    std::fill(queued_.begin(), queued_.end(), 0);
    for (Index v = 0; v < mesh_.num_nodes(); ++v)
      if (assigned_[v]) enqueue_neighbours(v);
    if (quadratic) return run_quadratic(progress, filled, total);
    while (!heap_.empty()) {
      const Entry top = heap_.top();
      heap_.pop();
      if (assigned_[top.node]) continue;
      if (top.version != version_[top.node]) {
        heap_.push({score(top.node), top.node, version_[top.node]});
        continue;
      }
      fill(top.node);
      progress.tick(++filled, total, 4096, "advancing front");
    }
  }

 private:
  bool eligible(Index w) const {
    return !assigned_[w] && (!surface_only_ || mesh_.node_kind[w] == NodeKind::Surface);
  }

  void enqueue_neighbours(Index v) {
    for (Index k = mesh_.node_edge_offsets[v]; k < mesh_.node_edge_offsets[v + 1]; ++k) {
      const Index e = mesh_.node_edges[k];
      const Index w = mesh_.edges[e][0] == v ? mesh_.edges[e][1] : mesh_.edges[e][0];
      if (!eligible(w) || queued_[w]) continue;
      queued_[w] = 1;
      candidates_.push_back(w);
      // Scored when popped: version -1 is always stale.
      heap_.push({-1.0, w, -1});
    }
  }

  // Lower is steadier. The distance weight (paper: "weighted by the distance between v and the
  // boundary") makes near-boundary nodes go first; one mean edge length is added so that the
  // integral still orders the boundary nodes themselves.
  double score(Index v) {
    const Quat fv = neighbour_frame(mesh_, field_, assigned_, v);
    const double integral = steadiness_integral(mesh_, grid_, field_, assigned_, v, fv, radius_, scratch_);
    return integral * (mesh_.boundary_distance[v] + mesh_.mean_edge_length);
  }

  void fill(Index v) {
    field_[v] = neighbour_frame(mesh_, field_, assigned_, v);
    assigned_[v] = 1;
    // Every candidate whose ball holds v has a new integrand: its score is stale.
    grid_.for_each_in_ball(mesh_.points[v], radius_, [&](Index w, double) { ++version_[w]; });
    enqueue_neighbours(v);
  }

  void run_quadratic(const Progress &progress, Index &filled, Index total) {
    std::vector<double> scores(mesh_.num_nodes(), 0.0);
    std::vector<int> scored_version(mesh_.num_nodes(), -2);
    for (;;) {
      Index best = -1;
      double best_score = 0.0;
      for (Index w : candidates_) {
        if (assigned_[w]) continue;
        if (scored_version[w] != version_[w]) {
          scores[w] = score(w);
          scored_version[w] = version_[w];
        }
        if (best < 0 || scores[w] < best_score || (scores[w] == best_score && w < best)) {
          best = w;
          best_score = scores[w];
        }
      }
      if (best < 0) break;
      fill(best);
      progress.tick(++filled, total, 1024, "advancing front (quadratic reference)");
    }
    heap_ = std::priority_queue<Entry>();
  }

  const TetMesh &mesh_;
  FrameField &field_;
  std::vector<char> &assigned_;
  SpatialGrid grid_;
  double radius_;
  std::vector<int> version_;
  std::vector<char> queued_;
  std::vector<Index> candidates_;
  std::priority_queue<Entry> heap_;
  std::vector<std::pair<double, double>> scratch_;
  bool surface_only_ = false;
};

}  // namespace

void advancing_front(const TetMesh &mesh, const Params &params, const Progress &progress, FrameField &field,
                     std::vector<char> &assigned, bool quadratic, bool fill_volume) {
  Front front(mesh, params, field, assigned);
  Index filled = 0;
  const Index total = mesh.num_nodes();
  if (params.surfaces_first || !fill_volume) front.run(true, quadratic, progress, filled, total);
  if (fill_volume) front.run(false, quadratic, progress, filled, total);
}

}  // namespace hb
