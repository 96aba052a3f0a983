// Every tunable of the pipeline, with its default. capi/ maps the ABI keys onto these fields
// and checks ranges; the engine reads them.
#pragma once

namespace hb {

enum class InitMethod : int { AdvancingFront = 0, NearestBoundary = 1, AdvancingFrontQuadratic = 2 };
enum class SmoothVariables : int { AbsoluteEuler = 0, RelativeEuler = 1 };

struct Params {
  int num_threads = 0;              // 0: all cores
  double feature_angle_deg = 30.0;  // dihedral deviation making a feature edge (no classification)
  InitMethod init_method = InitMethod::AdvancingFront;
  int smooth_max_iterations = 200;
  double smooth_tolerance = 1e-5;
  double hex_size = 0.0;            // 0: derived from the tet sizes
  SmoothVariables smooth_variables = SmoothVariables::RelativeEuler;
  double front_radius = 3.0;        // ball radius of Eq. 3, in mean edge lengths
  double reconnect_distance = 1.0;  // in hex sizes
  bool surfaces_first = true;
  bool smooth_surface_nodes = true;
  int intervals_per_turn = 48;      // curvature bound on boundary block edges (blocks/curvature_intervals.h); 0: none
  int block_method = 0;             // 0: the first method of the table that fits; else the one hb_block_method
};

}  // namespace hb
