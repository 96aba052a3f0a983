// The fallback of a 2D block's transfinite (Coons) grid where it folds: Winslow's elliptic
// grid generation (the inverse harmonic map), boundary nodes fixed.
//
// TFI blends the four sides linearly, so a strongly concave side (a C or horseshoe-shaped
// block, a tooth in one side) carries its dent straight across the block and the cells next to
// it fold. The harmonic map from the physical block onto the unit square is one-to-one for any
// simple boundary (Rado-Kneser-Choquet); Winslow solves for its inverse, x(xi, eta), which
// satisfies
//     alpha x_xixi - 2 beta x_xieta + gamma x_etaeta = 0,
//     alpha = x_eta . x_eta,  beta = x_xi . x_eta,  gamma = x_xi . x_xi,
// with x given on the block's sides. Discretised by central differences on the unit-spaced
// (i, j) grid, node (i, j) is the weighted mean of its 8 neighbours
//     x_ij = [alpha (x_i+1,j + x_i-1,j) + gamma (x_i,j+1 + x_i,j-1)
//             - beta/2 (x_i+1,j+1 - x_i+1,j-1 - x_i-1,j+1 + x_i-1,j-1)] / (2 (alpha + gamma)),
// iterated (Gauss-Seidel, alpha, beta, gamma frozen per node update) from the TFI grid. On a
// parallelogram grid with uniform spacing, TFI is already the solution (x_xixi = x_etaeta =
// x_xieta = 0): Winslow leaves it as it is.
#pragma once
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "core/small_types.h"

namespace hb {

// A structured grid of a 2D block: (n + 1) x (m + 1) nodes, node (i, j) at x[j * (n + 1) + i],
// cells (i, j)-(i+1, j)-(i+1, j+1)-(i, j+1) counter-clockwise when the grid is untangled.
struct Grid2 {
  int n = 0, m = 0;
  std::vector<Vec2> x;
  Vec2 &at(int i, int j) { return x[size_t(j * (n + 1) + i)]; }
  const Vec2 &at(int i, int j) const { return x[size_t(j * (n + 1) + i)]; }
};

// Smallest 2D scaled Jacobian of the grid's cells: per cell, the minimum over its 4 corners of
// the sine of the corner angle, signed (<= 0 where the cell folds).
double grid_min_quality(const Grid2 &g);

// Winslow iterations on the inner nodes, the boundary fixed, until the largest move is below
// tol times the grid's size or after max_iterations sweeps. Returns the sweeps done.
int winslow_smooth(Grid2 &g, int max_iterations, double tol);

// The fallback itself: when the grid has a folded cell (grid_min_quality <= 0), the Winslow
// grid replaces it if its minimum quality is higher; otherwise g is left unchanged. Returns
// whether g was replaced.
bool winslow_where_folded(Grid2 &g);

// The diagonal of the points' bounding box: the scale of a grid's convergence test.
template <class P>
double bounding_diagonal(const std::vector<P> &x) {
  P lo = x.front(), hi = x.front();
  for (const P &p : x) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return (hi - lo).norm();
}

// The rule of the fallback, in 2D and 3D (winslow_block.h): Winslow only where the grid folds,
// and its grid only if its minimum quality is higher; `sweeps` bounds the iterations.
template <class Grid>
bool winslow_if_better(Grid &g, int sweeps) {
  const double before = grid_min_quality(g);
  if (before > 0) return false;
  Grid w = g;
  winslow_smooth(w, sweeps, 1e-10);
  if (!(grid_min_quality(w) > before)) return false;
  g = std::move(w);
  return true;
}

}  // namespace hb
