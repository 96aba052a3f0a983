// The O-grid of a section that has nothing to build a layout from: one outline loop, no
// corner, no hole, no separatrix (a disc, an oval: a torus's section when its field's lines
// are not followed). A single block would need four corners where the outline runs straight
// (flat hexes there), so the section gets the layout the field itself gives a round section
// (the cylinder's four valence-3 lines): an inner quadrilateral, and four spokes from its
// corners to the outline, five blocks. Written as a MidpointSplit (centres = the inner
// corners), which the cap graph's second pass adds like any split.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "blocks/planar/sweep_cap_internal.h"

namespace hb {
namespace cap_detail {

namespace {

// Area centroid and second moments about it of a closed polygon (a fan of signed triangles
// from its first vertex: exact for any simple polygon, whatever its node spacing).
void polygon_moments(const std::vector<Vec2> &loop, double &area, Vec2 &centroid, Eigen::Matrix2d &second) {
  area = 0;
  Vec2 first = Vec2::Zero();
  Eigen::Matrix2d raw = Eigen::Matrix2d::Zero();
  const Vec2 o = loop[0];
  for (size_t i = 1; i + 1 < loop.size(); ++i) {
    const Vec2 a = loop[i] - o, b = loop[i + 1] - o;
    const double w = 0.5 * cross2(a, b);
    area += w;
    first += w * (a + b) / 3.0;
    // A triangle's second moment: area/12 (sum v v^T + (sum v)(sum v)^T) over its vertices.
    const Vec2 s = a + b;
    raw += w / 12.0 * (a * a.transpose() + b * b.transpose() + s * s.transpose());
  }
  centroid = first / area;
  second = raw / area - centroid * centroid.transpose();
  centroid += o;
}

// The first point where the ray from c along the unit d leaves the loop: the nearest of the
// points where a segment straddling the ray's line meets it ahead of c. False if none.
bool ray_exit(const std::vector<Vec2> &loop, const Vec2 &c, const Vec2 &d, Vec2 &hit) {
  double best = 1e300;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec2 a = loop[i] - c, b = loop[(i + 1) % loop.size()] - c;
    const double sa = cross2(d, a), sb = cross2(d, b);
    if ((sa < 0) == (sb < 0) || sa == sb) continue;
    const Vec2 p = a + (sa / (sa - sb)) * (b - a);
    if (p.dot(d) > 0 && p.dot(d) < best) {
      best = p.dot(d);
      hit = c + p;
    }
  }
  return best < 1e299;
}

// Whether segment ab crosses the loop properly (touching its end on the loop does not count).
bool crosses_loop(const std::vector<Vec2> &loop, const Vec2 &a, const Vec2 &b) {
  for (size_t i = 0; i < loop.size(); ++i)
    if (segments_cross(a, b, loop[i], loop[(i + 1) % loop.size()])) return true;
  return false;
}

std::vector<Vec2> straight(const Vec2 &a, const Vec2 &b) {
  std::vector<Vec2> p;
  for (int k = 0; k <= 8; ++k) p.push_back(a + (k / 8.0) * (b - a));
  return p;
}

}  // namespace

std::string plan_o_grid(const std::vector<Vec2> &loop, MidpointSplit &out) {
  out = MidpointSplit();
  if (loop.size() < 6) return "its outline has fewer than 6 nodes";
  double area = 0;
  Vec2 c;
  Eigen::Matrix2d m;
  polygon_moments(loop, area, c, m);
  if (!(area > 0) || !inside_polygon(loop, c)) return "its centroid lies outside it";
  // The spokes along the diagonals of the section's inertia box (scaled by its radii of
  // gyration along the principal axes), counter-clockwise: on an oval the inner block is
  // stretched like the section, and the outer blocks are alike by symmetry.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(m);
  const Vec2 e1 = eig.eigenvectors().col(1), e2(-e1.y(), e1.x());
  const double r1 = std::sqrt(std::max(eig.eigenvalues()(1), 0.0)), r2 = std::sqrt(std::max(eig.eigenvalues()(0), 0.0));
  if (!(r2 > 0)) return "it is flat";
  const Vec2 diag[4] = {r1 * e1 + r2 * e2, -r1 * e1 + r2 * e2, -r1 * e1 - r2 * e2, r1 * e1 - r2 * e2};
  // Inner corners halfway out: the inner block and the outer ones about as thick (on a disc,
  // an inner square of side 0.71 r and outer blocks 0.5 r deep).
  constexpr double kInner = 0.5;
  Vec2 rim[4];
  for (int k = 0; k < 4; ++k) {
    if (!ray_exit(loop, c, diag[k].normalized(), rim[k])) return "a diagonal from its centroid does not leave it";
    out.centres.push_back(c + kInner * (rim[k] - c));
  }
  for (int k = 0; k < 4; ++k) {
    const Vec2 &q = out.centres[size_t(k)], &q_next = out.centres[size_t((k + 1) % 4)];
    // The spokes lie inside (each runs to the first exit of its ray); the inner sides must too.
    if (crosses_loop(loop, q, q_next)) return "its inner block would cross its outline";
    Run spoke;
    spoke.poly = straight(q, rim[k]);
    spoke.vertex = {{k, -1}};
    out.spokes.push_back(std::move(spoke));
    Run side;
    side.poly = straight(q, q_next);
    side.vertex = {{k, (k + 1) % 4}};
    out.spokes.push_back(std::move(side));
  }
  return "";
}

}  // namespace cap_detail
}  // namespace hb
