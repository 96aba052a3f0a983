#include "render_png.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

extern char **environ;

namespace hbcli {
namespace {

std::string find_in_path(const std::string &exe) {
  const char *path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= p.size()) {
    const size_t end = p.find(':', start);
    const std::string dir = p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::string full = (dir.empty() ? "." : dir) + "/" + exe;
    if (access(full.c_str(), X_OK) == 0) return full;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return "";
}

std::string absolute(const std::string &p) {
  if (!p.empty() && p[0] == '/') return p;
  char buf[4096];
  if (!getcwd(buf, sizeof buf)) return p;
  return std::string(buf) + "/" + p;
}

// Gmsh fits the x and y extents of the model into the window before rotating it
// (drawContext::initProjection); rotated, a tall model leaves the window. Any rotation of the
// model stays inside the sphere of its bounding box's diagonal around the centre Gmsh rotates it
// about: the scale that fits that sphere, 1 when the model fits as it is.
double whole_model_scale(const std::vector<double> &xyz, double window_h_over_w) {
  if (xyz.size() < 3) return 1;
  double lo[3], hi[3];
  for (int d = 0; d < 3; ++d) lo[d] = hi[d] = xyz[size_t(d)];
  for (size_t i = 0; i + 2 < xyz.size(); i += 3)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], xyz[i + size_t(d)]);
      hi[d] = std::max(hi[d], xyz[i + size_t(d)]);
    }
  const double dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
  const double diag = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double width = std::max(dx, dy / window_h_over_w), height = std::max(dy, dx * window_h_over_w);
  if (!(diag > 0) || !(std::min(width, height) > 0)) return 1;
  return std::min(1.0, std::min(width, height) / diag);
}

}  // namespace

bool render_png(const std::vector<std::string> &files, const std::string &png, const std::vector<double> &xyz,
                bool verbose, std::string &why) {
  const std::string xvfb = find_in_path("xvfb-run"), gmsh = find_in_path("gmsh");
  if (xvfb.empty()) { why = "xvfb-run is not installed (apt-get install xvfb)"; return false; }
  if (gmsh.empty()) { why = "the gmsh program is not installed (apt-get install gmsh)"; return false; }
  if (files.empty()) { why = "nothing to draw"; return false; }

  char geo[] = "/tmp/hexblocks_view_XXXXXX.geo";
  const int fd = mkstemps(geo, 4);
  if (fd < 0) { why = "cannot create a temporary file"; return false; }
  const std::string out = absolute(png);
  // Hexes drawn opaque; tets (when there are no hexes yet) as a light wireframe so that the
  // singular lines (red, thick) inside show.
  bool hexes = false;
  for (const auto &f : files) hexes = hexes || (f.size() > 4 && f.compare(f.size() - 4, 4, ".msh") == 0);
  std::string script =
      "General.Terminal = 0;\nGeneral.GraphicsWidth = 1200;\nGeneral.GraphicsHeight = 900;\n"
      "General.SmallAxes = 0;\nGeneral.Trackball = 0;\nGeneral.RotationX = -60;\nGeneral.RotationY = 0;\n"
      "General.RotationZ = -30;\nMesh.ColorCarousel = 0;\nMesh.Lines = 1;\nMesh.LineWidth = 2;\n"
      "Mesh.Color.Lines = {220, 20, 20};\nMesh.Color.Tetrahedra = {225, 225, 225};\n"
      "Mesh.Color.Hexahedra = {90, 160, 230};\n";
  const double scale = whole_model_scale(xyz, 900.0 / 1200.0);
  char zoom[160];
  std::snprintf(zoom, sizeof zoom, "General.ScaleX = %.6g;\nGeneral.ScaleY = %.6g;\nGeneral.ScaleZ = %.6g;\n", scale,
                scale, scale);
  script += zoom;
  script += hexes ? "Mesh.VolumeFaces = 1;\nMesh.VolumeEdges = 1;\n" : "Mesh.VolumeFaces = 0;\nMesh.VolumeEdges = 1;\nMesh.Light = 0;\n";
  script += "Draw;\nPrint \"" + out + "\";\nExit;\n";
  const bool wrote = write(fd, script.data(), script.size()) == ssize_t(script.size());
  close(fd);
  if (!wrote) { std::remove(geo); why = "cannot write a temporary file"; return false; }
  std::remove(out.c_str());

  std::vector<std::string> args = {xvfb, "-a", gmsh};
  for (const auto &f : files) args.push_back(absolute(f));
  args.push_back(geo);
  std::vector<char *> argv;
  for (auto &a : args) argv.push_back(&a[0]);
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (!verbose) {
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  }
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, xvfb.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  int status = 0;
  if (rc == 0) waitpid(pid, &status, 0);
  std::remove(geo);
  struct stat st {};
  if (rc != 0 || stat(out.c_str(), &st) != 0 || st.st_size == 0) {
    why = "gmsh did not produce the picture (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
    return false;
  }
  return true;
}

}  // namespace hbcli
