// A text .msh checked against itself before Gmsh reads it: Gmsh 4.8 is lenient where it should
// refuse, and the mesh then silently differs from the file (a node id defined twice keeps the
// last coordinates: a corner moves; an $Elements count smaller than the lines that follow keeps
// the first elements only). Refused with the line instead.
#pragma once
#include <string>

namespace hbcli {

// Throws InputError ("'PATH' line L: ...") when an ASCII MSH 2.x or 4.1 file defines a node id
// twice, or when the counts of $Nodes or $Elements (and of their 4.1 entity blocks) differ from
// the lines before $EndNodes / $EndElements. Other files (binary, other formats) pass.
void check_msh_self_consistency(const std::string &path);

}  // namespace hbcli
