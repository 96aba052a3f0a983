// Moves the boundary nodes of the HexBlocks hex mesh onto the exact CAD entities of the Gmsh
// model (the engine only knows the faceted tet boundary). Reads the model, never changes it:
// commit() later creates the nodes from the result.
#pragma once

#include "GmshConfig.h"

#include <cstddef>
#include <cstdint>
#include <vector>

class GEntity;
class GModel;

struct CadNode {
  GEntity *entity = nullptr;  // the CAD entity the node was moved onto; null: not moved
  double u = 0., v = 0.;      // its parameters on a curve (u) or a surface (u, v)
};

struct CadProjectionStats {
  std::size_t candidates = 0;    // nodes on a surface, curve or corner with a CAD tag
  std::size_t notCad = 0;        // their entity is missing or discrete (no exact geometry)
  std::size_t failed = 0;        // Gmsh's projection did not succeed or gave a non-finite point
  std::size_t tooFar = 0;        // the projection is farther than the tolerance
  std::size_t reverted = 0;      // moved back: the move lowered the hexes' quality
  std::size_t projected = 0;     // moved onto the CAD entity
  double maxDistance = 0.;       // largest move kept
  double minJacobianBefore = 0., minJacobianAfter = 0.;  // scaled Jacobian over all hexes
};

// Fraction of the shortest hex edge at a node beyond which a projection is refused: the faceting
// error of a tet surface is second order in the tet size, a wrong entity first order.
constexpr double kCadProjectionTolerance = 0.25;

// xyz: 3 per hex node, moved in place where a projection is kept. hexes: 8 per hex (Gmsh order).
// nodeClass, entityTag: HB_ARRAY_HEX_NODE_CLASS and HB_ARRAY_HEX_NODE_ENTITY. A projection is
// kept only onto a non-discrete entity, within the tolerance, and when no hex around the node
// ends with a scaled Jacobian <= 0 or below the minimum over all hexes before the projection.
CadProjectionStats projectOnCad(GModel *m, std::vector<double> &xyz, const std::vector<int64_t> &hexes,
                                const std::vector<int32_t> &nodeClass,
                                const std::vector<int32_t> &entityTag, std::vector<CadNode> &out);

// False for entities without an exact geometry of their own (discrete, partition, ghost,
// boundary-layer entities): projecting onto them would only move a node onto another faceted
// approximation, and they have no parametrisation to classify a node with.
bool exactGeometry(GEntity *e);

// The 12 edges of a hex in Gmsh node order, and the distance between two points (3 doubles).
extern const int kHexEdges[12][2];
double distance(const double *a, const double *b);

// Verdict's hex scaled Jacobian (minimum over the corners of the determinant of the three
// normalised edge vectors), Gmsh node order; -1 for a hex with a zero-length edge.
double hexScaledJacobian(const double *xyz, const int64_t *hex);
