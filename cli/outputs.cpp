#include "outputs.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "boundary_quads.h"
#include "cad_fit.h"
#include "hex_quality.h"
#include "write_msh.h"
#include "write_vtk.h"

namespace hbcli {
namespace {

// Hexes with their scaled Jacobian (computed here), block ids and node classes, as VTK.
void write_hex_vtk(const std::string &path, const Engine::Array<double> &hx, const Engine::Array<int64_t> &hexes,
                   const int32_t *block, const int32_t *node_class) {
  const int64_t nh = hexes.count / 8;
  std::vector<double> sj(static_cast<size_t>(nh));
  for (int64_t h = 0; h < nh; ++h) sj[size_t(h)] = hex_scaled_jacobian(hx.data, hexes.data + 8 * h);
  write_vtk_hex(path, hx.data, hx.count / 3, hexes.data, nh, sj, block, node_class);
}

// The refused structure, if the library kept one: its hexes (inverted ones show a scaled
// Jacobian <= 0) with their block ids.
void write_rejected(const Engine &e, const std::string &prefix, Written &w) {
  const auto hx = e.array_double(HB_ARRAY_REJECTED_HEX_NODE_XYZ);
  const auto hexes = e.array_int64(HB_ARRAY_REJECTED_HEXES);
  if (!hx || !hexes || hexes.count % 8 != 0 || hx.count % 3 != 0) return;
  const auto blk = e.array_int32(HB_ARRAY_REJECTED_HEX_BLOCK);
  w.rejected_vtk = prefix + "_rejected.vtk";
  write_hex_vtk(w.rejected_vtk, hx, hexes, blk.count == hexes.count / 8 ? blk.data : nullptr, nullptr);
  w.rejected_blocks = e.result_int(HB_RESULT_NUM_REJECTED_BLOCKS).value_or(0);
  w.files.push_back(w.rejected_vtk);
}

// The block faces and edges, when the library gives them.
void write_blocks(const Engine &e, const Engine::Array<double> &hx, const std::string &prefix, Written &w) {
  const auto fc = e.array_int64(HB_ARRAY_BLOCK_FACE_CORNERS);
  const auto fb = e.array_int32(HB_ARRAY_BLOCK_FACE_BLOCKS);
  const auto eo = e.array_int64(HB_ARRAY_BLOCK_EDGE_OFFSETS);
  const auto en = e.array_int64(HB_ARRAY_BLOCK_EDGE_NODES);
  if (!fc || fb.count * 2 != fc.count || !eo || en.count != eo.data[eo.count - 1]) return;
  BlockArrays b;
  b.face_corners = fc.data;
  b.face_blocks = fb.data;
  b.num_faces = fc.count / 4;
  b.edge_offsets = eo.data;
  b.edge_nodes = en.data;
  b.num_edges = eo.count - 1;
  w.blocks_vtk = prefix + "_blocks.vtk";
  write_vtk_blocks(w.blocks_vtk, hx.data, hx.count / 3, b);
  w.files.push_back(w.blocks_vtk);
}

}  // namespace

GraphArrays graph_arrays(const Engine &e) {
  GraphArrays g;
  const auto off = e.array_int64(HB_ARRAY_LINE_OFFSETS);
  const auto lxyz = e.array_double(HB_ARRAY_LINE_XYZ);
  const auto val = e.array_int32(HB_ARRAY_LINE_VALENCE);
  const auto lk = e.array_int32(HB_ARRAY_LINE_KIND);
  const auto pxyz = e.array_double(HB_ARRAY_POINT_XYZ);
  const auto pk = e.array_int32(HB_ARRAY_POINT_KIND);
  if (off && off.count >= 1 && lxyz.count >= 3 * off.data[off.count - 1]) {
    g.line_offsets = off.data;
    g.num_lines = off.count - 1;
    g.line_xyz = lxyz.data;
    g.line_valence = val.count == g.num_lines ? val.data : nullptr;
    g.line_kind = lk.count == g.num_lines ? lk.data : nullptr;
  }
  if (pxyz) {
    g.point_xyz = pxyz.data;
    g.num_points = pxyz.count / 3;
    g.point_kind = pk.count == g.num_points ? pk.data : nullptr;
  }
  return g;
}

namespace {

// The block nodes of the quads between two input volumes go onto the surface those quads lie on
// (the engine holds them on its tets' interface, inside its mesh), so that the CAD fit moves them
// onto the exact interface too.
void classify_interface_nodes(const double *hex_xyz, const int64_t *hexes, int64_t nh, const int32_t *hex_volume,
                              const TetInput &m, std::vector<int32_t> &cls, std::vector<int32_t> &tags) {
  const SurfaceQuads q = boundary_quads(hex_xyz, hexes, nh, cls.data(), tags.data(), hex_volume, m);
  const std::set<int32_t> inner(m.inner_tri_surface.begin(), m.inner_tri_surface.end());
  for (size_t k = 0; k < q.quads.size(); ++k) {
    if (!inner.count(q.surface[k])) continue;
    for (int64_t v : q.quads[k])
      if (cls[size_t(v)] == HB_HEX_NODE_BLOCK_INTERIOR || cls[size_t(v)] == HB_HEX_NODE_BLOCK_FACE)
        cls[size_t(v)] = HB_HEX_NODE_SURFACE, tags[size_t(v)] = q.surface[k];
  }
}

}  // namespace

Written write_outputs(const Engine &e, const TetInput &m, const Options &o, const std::string &prefix) {
  Written w;
  const hb_stage reached = e.stage();

  // The hex mesh, whenever the library produced one.
  const auto hx = e.array_double(HB_ARRAY_HEX_NODE_XYZ);
  const auto hexes = e.array_int64(HB_ARRAY_HEXES);
  if (hx && hexes && hexes.count % 8 == 0 && hx.count % 3 == 0) {
    const int64_t nh = hexes.count / 8, nn = hx.count / 3;
    const auto blk = e.array_int32(HB_ARRAY_HEX_BLOCK);
    const int32_t *block = blk.count == nh ? blk.data : nullptr;
    const auto ncl = e.array_int32(HB_ARRAY_HEX_NODE_CLASS);
    HexStats st;
    st.num_hexes = nh;
    st.num_hex_nodes = nn;
    std::vector<double> xyz(hx.data, hx.data + hx.count);
    const auto ent = e.array_int32(HB_ARRAY_HEX_NODE_ENTITY);
    if (m.kind == "cad" && m.classified() && ncl.count == nn && ent.count == nn) {  // CAD tags: the file's
      std::vector<int32_t> cls(ncl.data, ncl.data + nn), tags(ent.data, ent.data + nn);
      const auto hvol = e.array_int32(HB_ARRAY_HEX_VOLUME);
      if (m.num_input_volumes > 1 && hvol.count == nh) classify_interface_nodes(hx.data, hexes.data, nh, hvol.data, m, cls, tags);
      st.cad = fit_on_cad(o.input, xyz, hexes.data, nh, cls.data(), tags.data());
      // The nodes inside follow the boundary onto the CAD (the fit alone distorts the hexes
      // along it); where the library cannot keep every hex valid, the fit stands alone.
      if (st.cad->projected > 0 && hb_refit_hex_nodes(e.get(), xyz.data()) == HB_OK) {
        std::copy(hx.data, hx.data + hx.count, xyz.begin());
        st.cad->inner_refit = true;
      }
    }
    std::vector<double> sj(static_cast<size_t>(nh));
    double sum = 0, mn = 1;
    for (int64_t h = 0; h < nh; ++h) {
      sj[size_t(h)] = hex_scaled_jacobian(xyz.data(), hexes.data + 8 * h);
      sum += sj[size_t(h)];
      mn = std::min(mn, sj[size_t(h)]);
      st.num_inverted += sj[size_t(h)] <= 0;
      st.hex_volume += hex_volume(xyz.data(), hexes.data + 8 * h);
    }
    st.min_sj = mn;
    st.mean_sj = nh ? sum / double(nh) : 0;
    for (int64_t t = 0; t < m.num_tets(); ++t) st.tet_volume += std::fabs(tet_volume(m.xyz.data(), &m.tets[size_t(4 * t)]));
    const double reference = st.cad && st.cad->cad_volume > 0 ? st.cad->cad_volume : st.tet_volume;
    st.volume_error = reference > 0 ? std::fabs(st.hex_volume - reference) / reference : 0;
    if (block) {
      std::vector<int32_t> ids(block, block + nh);
      std::sort(ids.begin(), ids.end());
      st.num_blocks = int64_t(std::unique(ids.begin(), ids.end()) - ids.begin());
    }
    w.hex = st;

    const auto hvol = e.array_int32(HB_ARRAY_HEX_VOLUME);
    MshVolumeMesh mesh;
    mesh.xyz = &xyz;
    mesh.conn = hexes.data;
    mesh.num_elements = nh;
    mesh.element_type = 5;
    mesh.nodes_per_element = 8;
    if (o.per_block && block) {
      mesh.group.resize(size_t(nh));
      for (int64_t h = 0; h < nh; ++h) mesh.group[size_t(h)] = block[h] + 1;  // physical tags > 0
      mesh.group_prefix = "block";
    } else if (m.num_input_volumes > 1 && hvol.count == nh) {
      mesh.group.assign(hvol.data, hvol.data + nh);  // each hex in its input volume
    } else if (!m.tet_volume.empty()) {
      mesh.group.assign(size_t(nh), m.tet_volume[0]);
    }
    const auto nent = e.array_int32(HB_ARRAY_HEX_NODE_ENTITY);
    const SurfaceQuads boundary =
        boundary_quads(hx.data, hexes.data, nh, ncl.count == nn ? ncl.data : nullptr, nent.count == nn ? nent.data : nullptr,
                       m.num_input_volumes > 1 && hvol.count == nh ? hvol.data : nullptr, m);
    mesh.quads = &boundary.quads;
    mesh.input_groups = &m.groups;
    mesh.volume_groups_are_input = !(o.per_block && block);
    mesh.quad_surface = &boundary.surface;
    w.msh_file = prefix + ".msh";
    write_msh41(w.msh_file, mesh);
    w.files.push_back(w.msh_file);
    if (o.vtk) {
      w.hex_vtk = prefix + "_hex.vtk";
      write_vtk_hex(w.hex_vtk, xyz.data(), nn, hexes.data, nh, sj, block, ncl.count == nn ? ncl.data : nullptr);
      w.files.push_back(w.hex_vtk);
      write_blocks(e, hx, prefix, w);
    }
  }
  write_rejected(e, prefix, w);

  if (!o.vtk) return w;
  // The tets, with the frames and node kinds that exist.
  const auto kind = e.array_int32(HB_ARRAY_NODE_KIND);
  const auto frames = e.array_double(HB_ARRAY_FRAMES);
  const int64_t n = m.num_nodes();
  w.field_vtk = prefix + "_field.vtk";
  write_vtk_field(w.field_vtk, m.xyz, m.tets, kind.count == n ? kind.data : nullptr,
                  frames.count == 4 * n ? frames.data : nullptr);
  w.files.push_back(w.field_vtk);

  if (reached >= HB_STAGE_GRAPH) {
    const GraphArrays g = graph_arrays(e);
    w.graph_vtk = prefix + "_graph.vtk";
    write_vtk_graph(w.graph_vtk, g);
    w.files.push_back(w.graph_vtk);
  }
  return w;
}

}  // namespace hbcli
