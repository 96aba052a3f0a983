// A picture of the result, rendered by the gmsh program offscreen (xvfb-run).
#pragma once
#include <string>
#include <vector>

namespace hbcli {

// Opens `files` in gmsh under xvfb-run and prints `png`, zoomed out so that the whole model
// (xyz: 3 per point of it, or empty) shows in the oblique view. false with a one-line reason
// when xvfb-run or gmsh is missing or the rendering failed.
bool render_png(const std::vector<std::string> &files, const std::string &png, const std::vector<double> &xyz,
                bool verbose, std::string &why);

}  // namespace hbcli
