#include "graph/face_singularity.h"

#include <cmath>
#include <complex>

#include "core/parallel.h"

namespace hb {

namespace {

// g(x -> y): the element with q_y g closest to q_x, from the stored edge matching.
int transition(const TetMesh &mesh, const FaceSingularities &fs, Index e, Index from) {
  const int g = fs.edge_match[e];
  return mesh.edges[e][0] == from ? g : cube_inverse(g);
}

// Holonomy of sorted face (a, b, c) along a -> b -> c -> a: the frame of a carried around
// comes back as q_a H, with H = g(c->a) g(b->c) g(a->b).
int face_holonomy(const TetMesh &mesh, const FaceSingularities &fs, Index f) {
  const auto &v = mesh.faces[f];
  const auto &fe = mesh.face_edges[f];  // (a,b), (b,c), (a,c)
  const int ab = transition(mesh, fs, fe[0], v[0]);
  const int bc = transition(mesh, fs, fe[1], v[1]);
  const int ca = transition(mesh, fs, fe[2], v[2]);
  return cube_product(cube_product(ca, bc), ab);
}

// The quarter turn's axis in world coordinates (positive turn) and the face's normal (right
// hand on a -> b -> c), both unit.
void axis_and_normal(const TetMesh &mesh, const FrameField &field, Index f, int h, Vec3 &world, Vec3 &normal) {
  const auto &v = mesh.faces[f];
  const Quat &g = cube_group()[h];
  Vec3 axis = g.vec();
  if (g.w() < 0) axis = -axis;
  world = (to_matrix(field[v[0]]) * axis).normalized();
  normal = (mesh.points[v[1]] - mesh.points[v[0]]).cross(mesh.points[v[2]] - mesh.points[v[0]]).normalized();
}

// Holonomy and type of face f from the edge matchings.
void classify_face(const TetMesh &mesh, const FrameField &field, FaceSingularities &fs, Index f) {
  const int h = face_holonomy(mesh, fs, f);
  fs.holonomy[f] = h;
  fs.type[f] = FaceType::Regular;
  if (h == 0) return;
  if (cube_rotation_angle(h) != 90) {
    fs.type[f] = FaceType::Improper;
    return;
  }
  // The quarter turn's axis in world coordinates, against the face normal (right hand on
  // a -> b -> c): a positive turn is index +1/4, valence 3.
  Vec3 world, normal;
  axis_and_normal(mesh, field, f, h, world, normal);
  fs.type[f] = world.dot(normal) > 0 ? FaceType::Valence3 : FaceType::Valence5;
}

}  // namespace

double face_axis_alignment(const TetMesh &mesh, const FrameField &field, const FaceSingularities &fs, Index f) {
  const FaceType t = fs.type[f];
  if (t != FaceType::Valence3 && t != FaceType::Valence5) return 0.0;
  Vec3 world, normal;
  axis_and_normal(mesh, field, f, fs.holonomy[f], world, normal);
  return std::abs(world.dot(normal));
}

FaceSingularities find_singular_faces(const TetMesh &mesh, const FrameField &field, int num_threads) {
  FaceSingularities fs;
  const int threads = resolve_threads(num_threads);
  fs.edge_match.resize(mesh.num_edges());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (Index e = 0; e < mesh.num_edges(); ++e)
    fs.edge_match[e] = match_frames(field[mesh.edges[e][0]], field[mesh.edges[e][1]]).g;
  fs.type.assign(mesh.num_faces(), FaceType::Regular);
  fs.holonomy.assign(mesh.num_faces(), 0);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (Index f = 0; f < mesh.num_faces(); ++f) classify_face(mesh, field, fs, f);
  return fs;
}

Vec3 face_crossing_point(const TetMesh &mesh, const FrameField &field, const FaceSingularities &fs, Index f) {
  const auto &v = mesh.faces[f];
  const auto &fe = mesh.face_edges[f];
  const Vec3 centroid = (mesh.points[v[0]] + mesh.points[v[1]] + mesh.points[v[2]]) / 3.0;
  const int h = fs.holonomy[f];
  if (h == 0 || cube_rotation_angle(h) != 90) return centroid;
  // Representatives continuous along a -> b -> c (the jump is on c -> a).
  Quat rep[3];
  rep[0] = field[v[0]];
  const int ab = transition(mesh, fs, fe[0], v[0]);
  const int bc = transition(mesh, fs, fe[1], v[1]);
  rep[1] = field[v[1]] * cube_group()[ab];
  rep[2] = field[v[2]] * cube_group()[cube_product(bc, ab)];
  // The line's direction: the holonomy axis in a's frame.
  const Quat &g = cube_group()[h];
  const Vec3 d = (to_matrix(rep[0]) * g.vec()).normalized();
  const Vec3 u1 = d.unitOrthogonal(), u2 = d.cross(u1);
  std::complex<double> z[3];
  for (int k = 0; k < 3; ++k) {
    const Mat3 m = to_matrix(rep[k]);
    // The axis farthest from d stands for the cross orthogonal to the line.
    int pick = 0;
    for (int c = 1; c < 3; ++c)
      if (std::abs(m.col(c).dot(d)) < std::abs(m.col(pick).dot(d))) pick = c;
    const double theta = std::atan2(m.col(pick).dot(u2), m.col(pick).dot(u1));
    z[k] = std::polar(1.0, 4.0 * theta);
  }
  // lb (z1 - z0) + lc (z2 - z0) = -z0, two real equations.
  const std::complex<double> p = z[1] - z[0], q = z[2] - z[0], r = -z[0];
  const double det = p.real() * q.imag() - p.imag() * q.real();
  if (std::abs(det) < 1e-9) return centroid;
  double lb = (r.real() * q.imag() - r.imag() * q.real()) / det;
  double lc = (p.real() * r.imag() - p.imag() * r.real()) / det;
  double la = 1.0 - lb - lc;
  if (la < -0.25 || lb < -0.25 || lc < -0.25) return centroid;  // outside: not this face's zero
  la = std::max(la, 0.0), lb = std::max(lb, 0.0), lc = std::max(lc, 0.0);
  const double s = la + lb + lc;
  return (la * mesh.points[v[0]] + lb * mesh.points[v[1]] + lc * mesh.points[v[2]]) / s;
}

}  // namespace hb
