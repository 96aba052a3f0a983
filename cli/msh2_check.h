// A guard for a Gmsh 4.8 defect: an ASCII MSH 2 file whose element refers to a node that the
// file does not define crashes gmsh::open (GModel::_associateEntityWithMeshVertices). MSH 4
// files are checked by Gmsh itself.
#pragma once
#include <string>

// Throws InputError (cli/input_mesh.h) naming the element and the node when an ASCII MSH 2
// file refers to an undefined node; does nothing for other files.
namespace hbcli {
void check_msh2_node_references(const std::string &path);
}  // namespace hbcli
