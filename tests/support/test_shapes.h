// Test meshes: CAD shapes meshed by Gmsh (OpenCASCADE kernel) with their CAD classification,
// HexMe .geo files, and a structured box that needs no Gmsh at all.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh_input.h"

namespace hbtest {

// Tet mesh of a named shape at uniform size h (Mesh.MeshSizeMin = Max = h), meshed with one
// thread by a freshly restarted Gmsh (all options at their defaults), so that the output is the
// same on every run and whatever was meshed before in the process. With classification: node_dim/node_tag
// of every node (the Gmsh entity it lies on), the boundary triangles with their surface tag,
// the segments of every curve with its curve tag. Names (all about unit size):
//   box          unit cube [0,1]^3
//   rotated_box  unit cube rotated about two axes (HexMe s01)
//   l_prism      L-shaped polygon (1 x 1 minus the 0.5 x 0.5 corner) extruded by 1
//   t_prism      T-shaped polygon extruded by 1
//   tri_prism    equilateral triangle (side 1) extruded by 1
//   pent_prism   regular pentagon (circumradius 0.5) extruded by 1
//   cylinder     radius 0.5, height 1, axis z from the origin
//   sphere       radius 0.5 at the origin
//   pipe         annulus 0.25 < r < 0.5, height 1, axis z
//   box_hole     unit cube with a cylindrical through-hole (r = 0.25, axis z through the centre)
//   quarter_bend quarter of a torus pipe (centre-line radius 1, tube radii 0.15 < r < 0.3)
//   bend_rod     quarter of a solid torus (centre-line radius 1, tube radius 0.3)
//   plate_holes  2 x 1 x 0.4 plate with two through-holes (r = 0.2 at x = 0.5 and 1.5, y = 0.5)
//   torus        major radius 0.5, minor radius 0.2
//   notch        HexMe s07: box [-0.5,0.5]x[-0.5,0.5]x[0,1] minus a cylinder r=0.5 along x
//   blind_hole   unit cube with a hole r=0.25, 0.5 deep, from the middle of the top face
//   counterbore  cylinder r=0.5, height 1, through-hole r=0.15 widened to r=0.3 for z > 0.7
//   boss         box 1 x 1 x 0.4 with a cylinder r=0.25, 0.6 high, on top at (0.1, 0.05)
//   flange       disc r=0.5, 0.4 thick, with a square boss [-0.2,0.2]^2 on it, 0.6 high
//   blind_holes  2 x 1 x 0.6 plate with two holes r=0.2, 0.3 deep, at (0.5, 0.5) and (1.5, 0.5)
//   pocket       unit cube with a pocket [0.3,0.7]x[0.2,0.6], 0.4 deep, from the top face
//   slanted_hole unit cube with a hole r=0.15 at 45 degrees from the top face to the face x=1
// Throws std::runtime_error for an unknown name.
hb::MeshInput mesh_shape(const std::string &name, double h, bool with_classification = true);

// Gmsh 4.8.4's own all-hex mesh of a named shape: tets at size h split into 4 hexes each
// (Mesh.SubdivisionAlgorithm = 2), the baseline HexBlocks is compared with. Nodes (x, y, z
// per node) and 8-node hexes (Gmsh order, 0-based); the tet mesh volume in tet_volume.
void subdivision_hexes(const std::string &name, double h, std::vector<double> &xyz,
                       std::vector<std::array<int32_t, 8>> &hexes, double &tet_volume);

// All shape names above, in that order.
const std::vector<std::string> &shape_names();

// Meshes a .geo file (e.g. ../shared/data/hexme/*.geo) at uniform size h (overriding the
// sizes the file sets). Empty input when the file does not exist.
hb::MeshInput mesh_geo_file(const std::string &path, double h, bool with_classification = true);

// The box [0,lx]x[0,ly]x[0,lz] as nx*ny*nz cells, each split into 6 positively oriented tets
// around its main diagonal (Kuhn split: conforming across cells). Node (i,j,k) has index
// i + (nx+1)*(j + (ny+1)*k). No classification.
hb::MeshInput structured_box_mesh(int nx, int ny, int nz, double lx, double ly, double lz);

// Directory of the shared data (the HB_SHARED_DIR environment variable, else "../shared").
std::string shared_dir();

}  // namespace hbtest
