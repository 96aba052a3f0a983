// Checks of the tool's own writers, without the engine: the MSH 4.1 file read back by the
// Gmsh API, the scaled Jacobian and volume of known hexes, the quaternion axes, JSON escaping.
#include <gmsh.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "hex_quality.h"
#include "json_writer.h"
#include "write_msh.h"
#include "write_vtk.h"

static int failures = 0;
#define CHECK(c)                                                     \
  do {                                                               \
    if (!(c)) {                                                      \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #c); \
      ++failures;                                                    \
    }                                                                \
  } while (0)

int main(int argc, char **argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  // Two unit cubes side by side; the second one sheared.
  std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1,
                             2, 0, 0, 2, 1, 0, 2.5, 0, 1, 2.5, 1, 1};
  const std::vector<int64_t> hexes = {0, 1, 2, 3, 4, 5, 6, 7, 1, 8, 9, 2, 5, 10, 11, 6};
  CHECK(std::fabs(hbcli::hex_scaled_jacobian(xyz.data(), hexes.data()) - 1.0) < 1e-12);
  const double sj2 = hbcli::hex_scaled_jacobian(xyz.data(), hexes.data() + 8);
  CHECK(sj2 > 0.5 && sj2 < 1.0);
  CHECK(std::fabs(hbcli::hex_volume(xyz.data(), hexes.data()) - 1.0) < 1e-12);
  CHECK(std::fabs(hbcli::hex_volume(xyz.data(), hexes.data() + 8) - 1.25) < 1e-12);  // a trapezoidal prism
  const std::vector<int64_t> inverted = {0, 3, 2, 1, 4, 7, 6, 5};
  CHECK(hbcli::hex_scaled_jacobian(xyz.data(), inverted.data()) < 0);

  hbcli::MshVolumeMesh m;
  m.xyz = &xyz;
  m.conn = hexes.data();
  m.num_elements = 2;
  m.group = {3, 7};
  m.group_prefix = "block";
  const std::string msh = dir + "/writers_check.msh";
  hbcli::write_msh41(msh, m);
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::open(msh);
  std::vector<std::size_t> tags, nodes;
  gmsh::model::mesh::getElementsByType(5, tags, nodes);
  CHECK(tags.size() == 2);
  std::vector<double> coord, param;
  std::vector<std::size_t> ntags;
  gmsh::model::mesh::getNodes(ntags, coord, param);
  CHECK(ntags.size() == 12);
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 3);
  CHECK(groups.size() == 2);
  std::string name;
  gmsh::model::getPhysicalName(3, 7, name);
  CHECK(name == "block_7");
  gmsh::finalize();

  const std::vector<double> sj = {1.0, sj2};
  const std::vector<int32_t> block = {3, 7};
  hbcli::write_vtk_hex(dir + "/writers_check_hex.vtk", xyz.data(), 12, hexes.data(), 2, sj, block.data(), nullptr);

  {
    // Three block faces (the shared one, one end of each block) and one block edge of two
    // segments along y = z = 0: Gmsh reads the faces back as 3 quads (its reader stops at the
    // LINES section, checked in the text with the cell data: the faces' blocks, then -1 for
    // the segments).
    const std::vector<int64_t> corners = {1, 2, 6, 5, 0, 4, 7, 3, 8, 9, 11, 10}, offsets = {0, 3}, chain = {0, 1, 8};
    const std::vector<int32_t> face_blocks = {0, 1, 0, -1, 1, -1};
    hbcli::BlockArrays b;
    b.face_corners = corners.data();
    b.face_blocks = face_blocks.data();
    b.num_faces = 3;
    b.edge_offsets = offsets.data();
    b.edge_nodes = chain.data();
    b.num_edges = 1;
    const std::string vtk = dir + "/writers_check_blocks.vtk";
    hbcli::write_vtk_blocks(vtk, xyz.data(), 12, b);
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::open(vtk);
    std::vector<std::size_t> quads, quad_nodes;
    gmsh::model::mesh::getElementsByType(3, quads, quad_nodes);
    CHECK(quads.size() == 3);
    gmsh::finalize();
    std::ifstream in(vtk);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(text.find("LINES 2 6\n2 0 1\n2 1 8\n") != std::string::npos);
    CHECK(text.find("SCALARS other_block int 1\nLOOKUP_TABLE default\n1\n-1\n-1\n-1\n-1\n") != std::string::npos);
    CHECK(text.find("SCALARS edge int 1\nLOOKUP_TABLE default\n-1\n-1\n-1\n0\n0\n") != std::string::npos);
  }

  double r[9];
  const double q[4] = {std::cos(M_PI / 4), 0, 0, std::sin(M_PI / 4)};  // 90 degrees about z
  hbcli::quaternion_to_matrix(q, r);
  CHECK(std::fabs(r[0]) < 1e-12 && std::fabs(r[3] - 1) < 1e-12);  // axis1 = column 0 = +y
  CHECK(std::fabs(r[1] + 1) < 1e-12);                            // axis2 = column 1 = -x

  hbcli::JsonWriter j;
  j.begin_object();
  j.field("quote\"back\\slash", "tab\tnl\nctl\x01 bad\xff utf8 \xc3\xa9");
  j.field("nan", std::nan(""));
  j.key("empty").begin_array().end_array();
  j.end_object();
  std::ofstream(dir + "/writers_check.json") << j.str();
  std::printf("%s", j.str().c_str());
  return failures == 0 ? 0 : 1;
}
