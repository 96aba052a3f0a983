// The hexes' boundary nodes onto the CAD: the engine only knows the faceted tet boundary, the CLI
// can reopen the CAD file. As the plugin's ProjectOnCAD (gmsh_plugin/CadProjection.h), a move
// beyond kCadFitTolerance of the node's shortest hex edge is refused (a wrong entity: the
// tolerance is twice the plugin's, since the hexes can be finer than the tets whose faceting
// error is to be undone) and moves that leave a hex around them with a scaled Jacobian <= 0 are
// undone; unlike the plugin, a hex may lose some quality
// (down to kCadFitQualityShare of the minimum before): the CAD is the boundary asked for, and a
// node left on the facets is off it by the faceting error.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace hbcli {

constexpr double kCadFitTolerance = 0.5;  // of the shortest hex edge: hexes can be finer than the tets
constexpr double kCadFitQualityShare = 0.5;

struct CadFit {
  int64_t candidates = 0;  // nodes on a CAD surface, curve or corner
  int64_t projected = 0;   // moved onto it
  int64_t refused = 0;     // too far, failed, or undone for the quality
  int64_t too_far = 0;     // of those: farther than the tolerance
  double max_move = 0;
  double cad_volume = 0;   // of the CAD model (OpenCASCADE), 0 when unknown
  bool inner_refit = false;  // the library moved the nodes inside to the fitted boundary
};

// xyz: 3 per hex node, moved in place. node_class / node_entity: HB_ARRAY_HEX_NODE_CLASS and
// HB_ARRAY_HEX_NODE_ENTITY. Gmsh's closest-point queries run in a child process; a failure
// there leaves xyz as it was (the CadFit says nothing moved).
CadFit fit_on_cad(const std::string &cad_path, std::vector<double> &xyz, const int64_t *hexes, int64_t num_hexes,
                  const int32_t *node_class, const int32_t *node_entity);

}  // namespace hbcli
