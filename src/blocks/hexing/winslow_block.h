// The 3D counterpart of winslow_grid.h: Winslow's grid of a block's structured hex grid, the
// fallback where the transfinite (TFI) interpolation of its six faces folds a hex.
//
// With g_ab = x_a . x_b the covariant metric of x(xi_1, xi_2, xi_3) and G = adj(g) its cofactor
// matrix (det(g) times the contravariant metric), the inverse of a harmonic map solves
//     sum_ab G_ab x_{xi_a xi_b} = 0,
// with x given on the block's faces (Thompson, Warsi & Mastin, Numerical Grid Generation, 1985,
// ch. 6; in 2D, G = [[alpha, -beta], [-beta, gamma]] and this is winslow_grid.h's equation).
// Central differences on the unit-spaced (i, j, k) grid make node x the weighted mean
//     x = [sum_a G_aa (x_+a + x_-a) + sum_a<b G_ab (x_+a+b - x_+a-b - x_-a+b + x_-a-b) / 2]
//         / (2 sum_a G_aa),
// iterated (Gauss-Seidel, G frozen per node update) from the TFI grid. A uniform box or
// parallelepiped grid solves it already: Winslow leaves it unchanged.
#pragma once
#include <array>
#include <vector>

#include "mesh/tet_mesh.h"

namespace hb {

// (n[0] + 1) x (n[1] + 1) x (n[2] + 1) nodes, node (i, j, k) at x[(k (n1 + 1) + j) (n0 + 1) + i];
// hex (i, j, k) has the corners (i, j, k) + the Gmsh order's offsets.
struct Grid3 {
  std::array<int, 3> n{{0, 0, 0}};
  std::vector<Vec3> x;
  size_t index(int i, int j, int k) const { return size_t((k * (n[1] + 1) + j) * (n[0] + 1) + i); }
  Vec3 &at(int i, int j, int k) { return x[index(i, j, k)]; }
  const Vec3 &at(int i, int j, int k) const { return x[index(i, j, k)]; }
};

// Smallest scaled Jacobian of the grid's hexes (hex_quality.h: <= 0 where a hex folds).
double grid_min_quality(const Grid3 &g);

// Winslow iterations on the inner nodes, the faces fixed, until the largest move is below tol
// times the grid's size or after max_iterations sweeps. Returns the sweeps done.
int winslow_smooth(Grid3 &g, int max_iterations, double tol);

// When a hex of g folds, the Winslow grid replaces g if its minimum quality is higher;
// otherwise g is left unchanged. Returns whether g was replaced.
bool winslow_where_folded(Grid3 &g);

}  // namespace hb
