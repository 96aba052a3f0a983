// See VtkOutput.h.
#include "VtkOutput.h"

#include <fstream>

#include "FrameAxis.h"
#include "PluginError.h"

namespace hbgmsh {

void writeVtk(const std::string &path, const MeshData &d, const Results &r)
{
  std::ofstream out(path);
  if(!out) throw PluginError("cannot open the VTK file '" + path + "' for writing");
  out.precision(17);
  out << "# vtk DataFile Version 3.0\nHexBlocks results\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  if(r.haveHexes) {
    const std::size_t m = r.hexXyz.size() / 3, h = r.hexes.size() / 8;
    out << "POINTS " << m << " double\n";
    for(std::size_t i = 0; i < m; i++)
      out << r.hexXyz[3 * i] << ' ' << r.hexXyz[3 * i + 1] << ' ' << r.hexXyz[3 * i + 2] << '\n';
    out << "CELLS " << h << ' ' << 9 * h << '\n';
    for(std::size_t e = 0; e < h; e++) {
      out << 8;  // Gmsh and VTK share the linear hexahedron's node order
      for(int k = 0; k < 8; k++) out << ' ' << r.hexes[8 * e + k];
      out << '\n';
    }
    out << "CELL_TYPES " << h << '\n';
    for(std::size_t e = 0; e < h; e++) out << "12\n";
    out << "CELL_DATA " << h << "\nSCALARS block int 1\nLOOKUP_TABLE default\n";
    for(int32_t b : r.hexBlock) out << b << '\n';
  }
  else {
    // The tetrahedra with the frame axes, and the singular lines as extra poly-lines.
    const std::size_t n = d.xyz.size() / 3, nt = d.tets.size() / 4;
    const std::size_t L = r.haveGraph ? r.lineOffsets.size() - 1 : 0;
    const std::size_t lp = r.haveGraph ? r.lineXyz.size() / 3 : 0;
    out << "POINTS " << n + lp << " double\n";
    for(std::size_t i = 0; i < n; i++)
      out << d.xyz[3 * i] << ' ' << d.xyz[3 * i + 1] << ' ' << d.xyz[3 * i + 2] << '\n';
    for(std::size_t i = 0; i < lp; i++)
      out << r.lineXyz[3 * i] << ' ' << r.lineXyz[3 * i + 1] << ' ' << r.lineXyz[3 * i + 2] << '\n';
    std::size_t size = 5 * nt;
    for(std::size_t l = 0; l < L; l++) size += 1 + (r.lineOffsets[l + 1] - r.lineOffsets[l]);
    out << "CELLS " << nt + L << ' ' << size << '\n';
    for(std::size_t t = 0; t < nt; t++)
      out << "4 " << d.tets[4 * t] << ' ' << d.tets[4 * t + 1] << ' ' << d.tets[4 * t + 2] << ' '
          << d.tets[4 * t + 3] << '\n';
    for(std::size_t l = 0; l < L; l++) {
      out << r.lineOffsets[l + 1] - r.lineOffsets[l];
      for(int64_t k = r.lineOffsets[l]; k < r.lineOffsets[l + 1]; k++) out << ' ' << n + k;
      out << '\n';
    }
    out << "CELL_TYPES " << nt + L << '\n';
    for(std::size_t t = 0; t < nt; t++) out << "10\n";
    for(std::size_t l = 0; l < L; l++) out << "4\n";
    out << "CELL_DATA " << nt + L << "\nSCALARS valence int 1\nLOOKUP_TABLE default\n";
    for(std::size_t t = 0; t < nt; t++) out << "-1\n";
    for(std::size_t l = 0; l < L; l++) out << r.lineValence[l] << '\n';
    out << "POINT_DATA " << n + lp << '\n';
    out << "SCALARS classification_dim int 1\nLOOKUP_TABLE default\n";
    for(std::size_t i = 0; i < n; i++) out << d.dim[i] << '\n';
    for(std::size_t i = 0; i < lp; i++) out << "-1\n";
    if(!r.frames.empty()) {
      for(int c = 0; c < 3; c++) {
        out << "VECTORS frame_axis" << c + 1 << " double\n";
        for(std::size_t i = 0; i < n; i++) {
          const auto a = frameAxis(&r.frames[4 * i], c);
          out << a[0] << ' ' << a[1] << ' ' << a[2] << '\n';
        }
        for(std::size_t i = 0; i < lp; i++) out << "0 0 0\n";
      }
    }
  }
  out.flush();
  if(!out) throw PluginError("error while writing the VTK file '" + path + "'");
}

}  // namespace hbgmsh
