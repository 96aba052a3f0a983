// Test meshes from the Gmsh C++ API (OpenCASCADE kernel), keeping the CAD classification that
// Gmsh knows for every node, boundary triangle and curve segment.
#include "test_shapes.h"

#include <gmsh.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <unordered_map>

namespace hbtest {

namespace {

namespace occ = gmsh::model::occ;

// A Gmsh with every option at its default and no model, OCC or built-in kernel state: options
// outlive gmsh::clear() (one set by a .geo file, or left by a shape whose meshing threw, would
// change every later shape), so each mesh restarts Gmsh. finalize + initialize costs ~2 ms and
// makes a mesh a function of (shape, h) only, whatever this process meshed before.
void restart_gmsh() {
  static bool initialised = false;
  if (initialised) gmsh::finalize();
  gmsh::initialize(0, nullptr, false);  // no user config files: same result everywhere
  initialised = true;
}

// Options that must hold for every mesh; set after the restart and after a .geo file (which
// may set its own sizes).
void set_mesh_options(double h) {
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.Verbosity", 0);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::option::setNumber("Mesh.MaxNumThreads1D", 1);
  gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);
  gmsh::option::setNumber("Mesh.MaxNumThreads3D", 1);
  gmsh::option::setNumber("Mesh.MeshSizeMin", h);
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.RandomSeed", 1);
}

void start_model(double h) {
  restart_gmsh();
  set_mesh_options(h);
  gmsh::model::add("hbtest");
}

// Extrudes the polygon (x, y) at z = 0 by `height` along z.
// The polygon xy in the plane z = 0 extruded by height; returns the volume's tag.
int polygon_prism(const std::vector<std::array<double, 2>> &xy, double height) {
  std::vector<int> pts, lines;
  for (const auto &p : xy) pts.push_back(occ::addPoint(p[0], p[1], 0.0));
  for (size_t i = 0; i < pts.size(); ++i) lines.push_back(occ::addLine(pts[i], pts[(i + 1) % pts.size()]));
  const int loop = occ::addCurveLoop(lines);
  const int surf = occ::addPlaneSurface({loop});
  gmsh::vectorpair out;
  occ::extrude({{2, surf}}, 0, 0, height, out);
  for (const auto &dt : out)
    if (dt.first == 3) return dt.second;
  return -1;
}

void cut(int object_dim, int object, int tool) {
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  occ::cut({{object_dim, object}}, {{object_dim, tool}}, out, map);
}

void build_shape(const std::string &name) {
  const double pi = M_PI;
  if (name == "box") {
    occ::addBox(0, 0, 0, 1, 1, 1);
  } else if (name == "rotated_box") {
    const int v = occ::addBox(0, 0, 0, 1, 1, 1);
    occ::rotate({{3, v}}, 0, 0, 0, 0.2, 0.1, 0.3, pi / 3);
    occ::rotate({{3, v}}, 0, 0, 1, 0.2, 0.1, 0.3, pi / 3.2);
  } else if (name == "l_prism") {
    polygon_prism({{{0, 0}}, {{1, 0}}, {{1, 0.5}}, {{0.5, 0.5}}, {{0.5, 1}}, {{0, 1}}}, 1.0);
  } else if (name == "t_prism") {
    polygon_prism({{{0.35, 0}}, {{0.65, 0}}, {{0.65, 0.6}}, {{1, 0.6}}, {{1, 1}}, {{0, 1}},
                   {{0, 0.6}}, {{0.35, 0.6}}},
                  1.0);
  } else if (name == "tri_prism") {
    polygon_prism({{{0, 0}}, {{1, 0}}, {{0.5, std::sqrt(3.0) / 2}}}, 1.0);
  } else if (name == "pent_prism") {
    std::vector<std::array<double, 2>> xy;
    for (int i = 0; i < 5; ++i)
      xy.push_back({{0.5 * std::cos(pi / 2 + 2 * pi * i / 5), 0.5 * std::sin(pi / 2 + 2 * pi * i / 5)}});
    polygon_prism(xy, 1.0);
  } else if (name == "cylinder") {
    occ::addCylinder(0, 0, 0, 0, 0, 1, 0.5);
  } else if (name == "sphere") {
    occ::addSphere(0, 0, 0, 0.5);
  } else if (name == "box_in_box") {
    // Two volumes: the box [-0.5, 0.5]^3 and the box [-1, 1]^3 around it.
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    occ::fragment({{3, occ::addBox(-1, -1, -1, 2, 2, 2)}}, {{3, occ::addBox(-0.5, -0.5, -0.5, 1, 1, 1)}}, out, map);
  } else if (name == "ball_in_box") {
    // Two volumes: the ball of radius 0.5 at the origin and the box [-1, 1]^3 around it.
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    occ::fragment({{3, occ::addBox(-1, -1, -1, 2, 2, 2)}}, {{3, occ::addSphere(0, 0, 0, 0.5)}}, out, map);
  } else if (name == "pipe") {
    const int outer = occ::addCylinder(0, 0, 0, 0, 0, 1, 0.5);
    const int inner = occ::addCylinder(0, 0, -0.1, 0, 0, 1.2, 0.25);
    cut(3, outer, inner);
  } else if (name == "box_hole") {
    const int box = occ::addBox(0, 0, 0, 1, 1, 1);
    const int hole = occ::addCylinder(0.5, 0.5, -0.1, 0, 0, 1.2, 0.25);
    cut(3, box, hole);
  } else if (name == "quarter_bend") {
    // An annulus in the plane y = 0 around (1, 0, 0), swept a quarter turn about the z axis.
    const int outer = occ::addDisk(1, 0, 0, 0.3, 0.3);
    const int inner = occ::addDisk(1, 0, 0, 0.15, 0.15);
    gmsh::vectorpair ring;
    std::vector<gmsh::vectorpair> map;
    occ::cut({{2, outer}}, {{2, inner}}, ring, map);
    occ::rotate(ring, 1, 0, 0, 1, 0, 0, pi / 2);
    gmsh::vectorpair out;
    occ::revolve(ring, 0, 0, 0, 0, 0, 1, pi / 2, out);
  } else if (name == "bend_rod") {
    // A disc in the plane y = 0 around (1, 0, 0), swept a quarter turn about the z axis: a
    // curved cylinder, whose field has the cylinder's four valence-3 lines, bent.
    const int disk = occ::addDisk(1, 0, 0, 0.3, 0.3);
    occ::rotate({{2, disk}}, 1, 0, 0, 1, 0, 0, pi / 2);
    gmsh::vectorpair out;
    occ::revolve({{2, disk}}, 0, 0, 0, 0, 0, 1, pi / 2, out);
  } else if (name == "plate_holes") {
    // A 2 x 1 x 0.4 plate with two through-holes of radius 0.2: an extrusion whose cap's
    // separatrices cross one another and reach both holes.
    const int plate = occ::addBox(0, 0, 0, 2, 1, 0.4);
    const int h1 = occ::addCylinder(0.5, 0.5, -0.1, 0, 0, 0.6, 0.2);
    const int h2 = occ::addCylinder(1.5, 0.5, -0.1, 0, 0, 0.6, 0.2);
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    occ::cut({{3, plate}}, {{3, h1}, {3, h2}}, out, map);
  } else if (name == "rounded_box") {
    // A 1.5 x 1 x 0.5 box whose vertical edges are filleted (radius 0.25): a smooth cap
    // outline, so its field needs the cylinder's four valence-3 lines; the fillets' tangent
    // ends are CAD vertices but no corners.
    const int rect = occ::addRectangle(0, 0, 0, 1.5, 1, -1, 0.25);
    gmsh::vectorpair out;
    occ::extrude({{2, rect}}, 0, 0, 0.5, out);
  } else if (name == "off_hole") {
    // A cylinder with an off-centre through-hole: a ring section, whose smoothed field holds
    // valence-3/valence-5 line pairs that fit no sweep.
    const int outer = occ::addCylinder(0, 0, 0, 0, 0, 1, 0.5);
    const int hole = occ::addCylinder(0.15, 0, -0.1, 0, 0, 1.2, 0.15);
    cut(3, outer, hole);
  } else if (name == "three_holes") {
    // A disc 0.5 thick with three small through-holes (radius 0.1): at h = 0.08 a hole is an
    // 8-gon, whose skewed wall triangles tilt out of the axis' plane.
    const int outer = occ::addCylinder(0, 0, 0, 0, 0, 0.5, 0.6);
    std::vector<std::pair<int, int>> holes;
    for (int k = 0; k < 3; ++k)
      holes.push_back({3, occ::addCylinder(0.3 * std::cos(2 * pi * k / 3), 0.3 * std::sin(2 * pi * k / 3), -0.1, 0, 0,
                                           0.7, 0.1)});
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    occ::cut({{3, outer}}, holes, out, map);
  } else if (name == "l_hole") {
    // An L-shaped plate 0.5 thick (a 2 x 1 bar and a 1 x 1 leg) with a hole of radius 0.2 in
    // the bar: a concave corner and a hole, four valence-5 lines around the hole.
    const int bar = occ::addBox(0, 0, 0, 2, 1, 0.5);
    const int leg = occ::addBox(1, 1, 0, 1, 1, 0.5);
    gmsh::vectorpair l;
    std::vector<gmsh::vectorpair> map;
    occ::fuse({{3, bar}}, {{3, leg}}, l, map);
    const int hole = occ::addCylinder(0.5, 0.5, -0.1, 0, 0, 0.7, 0.2);
    gmsh::vectorpair out;
    occ::cut(l, {{3, hole}}, out, map);
  } else if (name == "hex_prism" || name == "hex_nut") {
    // A regular hexagon of circumradius 0.5 extruded 0.5 (120-degree edges), and the same with
    // a through-hole of radius 0.22: a hex nut.
    std::vector<std::array<double, 2>> xy;
    for (int i = 0; i < 6; ++i) xy.push_back({{0.5 * std::cos(pi * i / 3), 0.5 * std::sin(pi * i / 3)}});
    const int prism = polygon_prism(xy, 0.5);
    if (name == "hex_nut") cut(3, prism, occ::addCylinder(0, 0, -0.1, 0, 0, 0.7, 0.22));
  } else if (name == "torus") {
    occ::addTorus(0, 0, 0, 0.5, 0.2);
  } else if (name == "diamond_ring") {
    // A square of diagonal 0.4 standing on a corner in the plane y = 0 around (0.6, 0, 0),
    // revolved a full turn about the z axis: a closed ring with four sharp edges (circles), no
    // planar surface.
    const double c = 0.6, r = 0.2;
    const int p0 = occ::addPoint(c + r, 0, 0), p1 = occ::addPoint(c, 0, r), p2 = occ::addPoint(c - r, 0, 0),
              p3 = occ::addPoint(c, 0, -r);
    const int loop = occ::addCurveLoop({occ::addLine(p0, p1), occ::addLine(p1, p2), occ::addLine(p2, p3),
                                        occ::addLine(p3, p0)});
    const int square = occ::addPlaneSurface({loop});
    gmsh::vectorpair out;
    occ::revolve({{2, square}}, 0, 0, 0, 0, 0, 1, 2 * pi, out);
    occ::remove({{2, square}});  // a full turn leaves the section inside the solid
  } else if (name == "oval_torus") {
    // The torus stretched by 1.4 along x: a closed ring whose cross-sections change along the
    // loop (the streamlines around it need not close by symmetry).
    const int v = occ::addTorus(0, 0, 0, 0.5, 0.2);
    occ::dilate({{3, v}}, 0, 0, 0, 1.4, 1, 1);
  } else if (name == "hollow_torus") {
    // The torus with a torus of minor radius 0.1 taken out: a ring whose section is an annulus.
    const int outer = occ::addTorus(0, 0, 0, 0.5, 0.2);
    const int inner = occ::addTorus(0, 0, 0, 0.5, 0.1);
    cut(3, outer, inner);
  } else if (name == "notch") {
    const int box = occ::addBox(-0.5, -0.5, 0, 1, 1, 1);
    const int cyl = occ::addCylinder(0.1, 0.5, 0, 1, 0, 0, 0.5);
    cut(3, box, cyl);
  } else if (name == "slot_step") {
    // The notch with a rectangular groove: the box minus a slot 0.4 wide, 0.4 deep, for x in
    // [0.1, 0.5] (the slot's inner corners are concave in the grooved slab's section).
    const int box = occ::addBox(-0.5, -0.5, 0, 1, 1, 1);
    const int slot = occ::addBox(0.1, -0.2, 0.6, 0.5, 0.4, 0.5);
    cut(3, box, slot);
  } else if (name == "stepped_shaft") {
    // Two coaxial cylinders fused: radius 0.5 for z in [0, 0.5], radius 0.3 for z in [0.5, 1].
    const int big = occ::addCylinder(0, 0, 0, 0, 0, 0.5, 0.5);
    const int small = occ::addCylinder(0, 0, 0.5, 0, 0, 0.5, 0.3);
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    occ::fuse({{3, big}}, {{3, small}}, out, map);
  } else if (name == "blind_hole") {
    // The unit cube with a blind hole of radius 0.25 and depth 0.5 from the middle of its top
    // face: a stepped extrusion whose upper section has a hole.
    cut(3, occ::addBox(0, 0, 0, 1, 1, 1), occ::addCylinder(0.5, 0.5, 0.5, 0, 0, 0.6, 0.25));
  } else if (name == "counterbore") {
    // A cylinder (radius 0.5, height 1) with a through-hole of radius 0.15 widened to 0.3 over
    // its top 0.3: two annular sections, three coaxial circles.
    const int body = occ::addCylinder(0, 0, 0, 0, 0, 1, 0.5);
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    occ::cut({{3, body}},
             {{3, occ::addCylinder(0, 0, -0.1, 0, 0, 1.2, 0.15)}, {3, occ::addCylinder(0, 0, 0.7, 0, 0, 0.4, 0.3)}}, out,
             map);
  } else if (name == "boss") {
    // A box 1 x 1 x 0.4 with a cylinder of radius 0.25 on top, off its centre (at (0.1, 0.05)),
    // 0.6 high: a round section over a square one, the rays to the square's corners skewed.
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    occ::fuse({{3, occ::addBox(-0.5, -0.5, 0, 1, 1, 0.4)}}, {{3, occ::addCylinder(0.1, 0.05, 0.4, 0, 0, 0.6, 0.25)}},
              out, map);
  } else if (name == "flange") {
    // A disc of radius 0.5, 0.4 thick, with a square boss [-0.2, 0.2]^2 on it, 0.6 high: a
    // cornered section inside a round one.
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    occ::fuse({{3, occ::addCylinder(0, 0, 0, 0, 0, 0.4, 0.5)}}, {{3, occ::addBox(-0.2, -0.2, 0.4, 0.4, 0.4, 0.6)}}, out,
              map);
  } else if (name == "blind_holes") {
    // A 2 x 1 x 0.6 plate with two blind holes of radius 0.2, 0.3 deep, from its top.
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    occ::cut({{3, occ::addBox(0, 0, 0, 2, 1, 0.6)}},
             {{3, occ::addCylinder(0.5, 0.5, 0.3, 0, 0, 0.4, 0.2)}, {3, occ::addCylinder(1.5, 0.5, 0.3, 0, 0, 0.4, 0.2)}},
             out, map);
  } else if (name == "pocket") {
    // The unit cube with a rectangular pocket [0.3, 0.7] x [0.2, 0.6], 0.4 deep, from the top:
    // a section with a hole that has corners.
    cut(3, occ::addBox(0, 0, 0, 1, 1, 1), occ::addBox(0.3, 0.2, 0.6, 0.4, 0.4, 0.5));
  } else if (name == "slanted_hole") {
    // The unit cube with a hole of radius 0.15 at 45 degrees, from the middle of the top face
    // to the middle of the face x = 1: no two planar faces that all others join (no sweep),
    // no straight side surface (no stepped extrusion), a hole (no polycube).
    const int box = occ::addBox(0, 0, 0, 1, 1, 1);
    cut(3, box, occ::addCylinder(0.3, 0.5, 1.2, 1.2, 0, -1.2, 0.15));
  } else {
    throw std::runtime_error("hbtest::mesh_shape: unknown shape '" + name + "'");
  }
  occ::synchronize();
}

// The current Gmsh mesh as a MeshInput (nodes renumbered 0.. in Gmsh's node order).
hb::MeshInput extract_mesh(bool with_classification) {
  hb::MeshInput in;
  std::vector<std::size_t> tags;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(tags, coord, param, -1, -1, false, false);
  std::unordered_map<std::size_t, int64_t> index;
  index.reserve(tags.size());
  for (size_t i = 0; i < tags.size(); ++i) index.emplace(tags[i], int64_t(i));
  in.xyz = coord;
  auto node = [&](std::size_t tag) {
    auto it = index.find(tag);
    if (it == index.end()) throw std::runtime_error("hbtest: element refers to an unknown Gmsh node");
    return it->second;
  };

  std::vector<std::size_t> elements, element_nodes;
  gmsh::model::mesh::getElementsByType(4, elements, element_nodes);  // 4-node tetrahedra
  for (std::size_t t : element_nodes) in.tets.push_back(node(t));
  if (!with_classification) return in;

  in.node_dim.assign(tags.size(), 3);
  in.node_tag.assign(tags.size(), -1);
  gmsh::vectorpair entities;
  gmsh::model::getEntities(entities);
  for (const auto &[dim, tag] : entities) {
    std::vector<std::size_t> ntags;
    coord.clear();
    param.clear();
    gmsh::model::mesh::getNodes(ntags, coord, param, dim, tag, false, false);
    for (std::size_t t : ntags) {
      in.node_dim[size_t(node(t))] = dim;
      in.node_tag[size_t(node(t))] = tag;
    }
    if (dim == 2 || dim == 1) {
      elements.clear();  // Gmsh leaves the vectors untouched for an entity without elements
      element_nodes.clear();
      gmsh::model::mesh::getElementsByType(dim == 2 ? 2 : 1, elements, element_nodes, tag);
      for (std::size_t t : element_nodes) (dim == 2 ? in.tri : in.seg).push_back(node(t));
      (dim == 2 ? in.tri_tag : in.seg_tag).insert((dim == 2 ? in.tri_tag : in.seg_tag).end(),
                                                  elements.size(), tag);
    }
  }
  return in;
}

}  // namespace

const std::vector<std::string> &shape_names() {
  static const std::vector<std::string> names = {"box",      "rotated_box", "l_prism",  "t_prism",
                                                 "tri_prism", "pent_prism", "cylinder", "sphere",
                                                 "pipe",     "box_hole",    "quarter_bend", "bend_rod",
                                                 "plate_holes", "rounded_box", "off_hole", "three_holes", "l_hole",
                                                 "hex_prism", "hex_nut", "torus", "diamond_ring", "oval_torus",
                                                 "hollow_torus", "notch", "slot_step", "stepped_shaft",
                                                 "blind_hole", "counterbore", "boss", "flange", "blind_holes", "pocket",
                                                 "slanted_hole"};
  return names;
}

hb::MeshInput mesh_shape(const std::string &name, double h, bool with_classification) {
  start_model(h);
  try {
    build_shape(name);
    gmsh::model::mesh::generate(3);
  } catch (const std::string &e) {  // Gmsh API errors (General.AbortOnError = 2)
    throw std::runtime_error("hbtest::mesh_shape(" + name + "): gmsh: " + e);
  }
  return extract_mesh(with_classification);
}

void subdivision_hexes(const std::string &name, double h, std::vector<double> &xyz,
                       std::vector<std::array<int32_t, 8>> &hexes, double &tet_volume) {
  const hb::MeshInput tets = mesh_shape(name, h, false);  // the same tets as the HexBlocks run
  tet_volume = 0;
  auto p = [&](int64_t v, int c) { return tets.xyz[size_t(3 * v + c)]; };
  for (size_t t = 0; t + 3 < tets.tets.size(); t += 4) {
    double e[3][3];
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) e[k][c] = p(tets.tets[t + size_t(k) + 1], c) - p(tets.tets[t], c);
    tet_volume += std::abs(e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                           e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                           e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) / 6.0;
  }
  start_model(h);
  try {
    build_shape(name);
    gmsh::option::setNumber("Mesh.SubdivisionAlgorithm", 2);
    gmsh::model::mesh::generate(3);
  } catch (const std::string &e) {
    throw std::runtime_error("hbtest::subdivision_hexes(" + name + "): gmsh: " + e);
  }
  std::vector<std::size_t> tags, elements, element_nodes;
  std::vector<double> param;
  gmsh::model::mesh::getNodes(tags, xyz, param, -1, -1, false, false);
  std::unordered_map<std::size_t, int32_t> index;
  for (size_t i = 0; i < tags.size(); ++i) index.emplace(tags[i], int32_t(i));
  gmsh::model::mesh::getElementsByType(5, elements, element_nodes);  // 8-node hexahedra
  hexes.assign(elements.size(), {});
  for (size_t e = 0; e < elements.size(); ++e)
    for (int c = 0; c < 8; ++c) hexes[e][size_t(c)] = index.at(element_nodes[8 * e + size_t(c)]);
}

hb::MeshInput mesh_geo_file(const std::string &path, double h, bool with_classification) {
  if (!std::ifstream(path).good()) return {};
  start_model(h);
  try {
    gmsh::open(path);
    set_mesh_options(h);  // the file sets its own sizes; h wins
    gmsh::model::mesh::generate(3);
  } catch (const std::string &e) {
    throw std::runtime_error("hbtest::mesh_geo_file(" + path + "): gmsh: " + e);
  }
  return extract_mesh(with_classification);
}

hb::MeshInput structured_box_mesh(int nx, int ny, int nz, double lx, double ly, double lz) {
  hb::MeshInput in;
  auto id = [&](int i, int j, int k) { return int64_t(i) + int64_t(nx + 1) * (int64_t(j) + int64_t(ny + 1) * k); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        in.xyz.push_back(lx * i / nx);
        in.xyz.push_back(ly * j / ny);
        in.xyz.push_back(lz * k / nz);
      }
  // Kuhn split: one tet per permutation (a, b, c) of the axes, on the path
  // (0,0,0) -> +e_a -> +e_b -> +e_c = (1,1,1). Orientation sign = parity of the permutation.
  static const int perm[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (int p = 0; p < 6; ++p) {
          int c[3] = {i, j, k};
          int64_t v[4];
          v[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[perm[p][s]];
            v[s + 1] = id(c[0], c[1], c[2]);
          }
          if (p >= 3) std::swap(v[1], v[2]);  // odd permutations: flip to positive volume
          in.tets.insert(in.tets.end(), v, v + 4);
        }
  return in;
}

std::string shared_dir() {
  const char *env = std::getenv("HB_SHARED_DIR");
  return env && *env ? std::string(env) : std::string("../shared");
}

}  // namespace hbtest
