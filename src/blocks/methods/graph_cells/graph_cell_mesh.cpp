#include "blocks/methods/graph_cells/graph_cell_mesh.h"

#include <string>

#include "blocks/hexing/curvature_intervals.h"
#include "blocks/hexing/mesh_block_structure.h"
#include "blocks/methods/graph_cells/graph_cell_checks.h"
#include "blocks/methods/graph_cells/graph_cell_structure.h"
#include "blocks/methods/graph_cells/graph_cells.h"

namespace hb {

BlockMeshResult mesh_graph_cells(const TetMesh &mesh, const SingularityGraph &graph, const Params &params,
                                 double hex_size, const Progress &progress) {
  if (mesh.num_components != 1)
    graph_cells_not_implemented("the mesh has " + std::to_string(mesh.num_components) + " connected components");
  progress.report(0.0, "cell complex of the singularity graph");
  GraphCellComplex c;
  std::string why = build_graph_cells(mesh, graph, 0.5 * hex_size, c);
  if (!why.empty()) graph_cells_not_implemented(why);
  progress.report(0.0, "block structure of the cells");
  const double max_turn = max_turn_per_interval(params);
  BlockStructure s;
  int replaced = 0;
  why = graph_cell_structure(mesh, c, hex_size, max_turn, s, replaced);
  if (!why.empty()) graph_cells_not_implemented(why);
  // On the facets: the volume and area checks measure the hexes against the tets' boundary.
  BlockMeshResult out;
  mesh_block_structure(mesh, s, hex_size, StructureMeshing{BoundaryOnto::Facets, max_turn}, progress, out);
  out.num_ignored_lines += replaced + c.num_ignored_lines;
  check_cells_are_domain(mesh, out);
  return out;
}

}  // namespace hb
