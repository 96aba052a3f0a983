// Writes the files of a run: hex mesh (.msh, _hex.vtk), frame field and graph (.vtk).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "cad_fit.h"
#include "engine.h"
#include "input_mesh.h"
#include "options.h"
#include "pipeline.h"
#include "write_vtk.h"

namespace hbcli {

// Quality measured by the tool on the hexes the library returned.
struct HexStats {
  int64_t num_hexes = 0, num_hex_nodes = 0, num_blocks = 0, num_inverted = 0;
  double min_sj = 0, mean_sj = 0;
  double tet_volume = 0, hex_volume = 0, volume_error = 0;  // |Vhex - V| / V, V: CAD's or tets'
  std::optional<CadFit> cad;  // CAD input: the boundary nodes moved onto the CAD (cad_fit.h)
};

struct Written {
  std::vector<std::string> files;       // in the order written
  std::optional<HexStats> hex;          // when hexes exist
  std::string msh_file, field_vtk, graph_vtk, hex_vtk;
  std::string blocks_vtk;    // the block faces and edges (with --vtk)
  std::string rejected_vtk;  // the hexes of a block structure the library refused (HB_ERR_BLOCKS)
  int64_t rejected_blocks = 0;
};

// The singularity graph's arrays as the library holds them (empty before the graph stage).
GraphArrays graph_arrays(const Engine &e);

// Writes what exists for the options; throws std::runtime_error on an I/O failure. A block
// structure the library refused is written (PREFIX_rejected.vtk) whatever the options: it is
// what there is to look at when the blocks stage fails.
Written write_outputs(const Engine &e, const TetInput &m, const Options &o, const std::string &prefix);

}  // namespace hbcli
