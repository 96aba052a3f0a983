// Guards for Gmsh 4.8 defects, so that such files get a clear message (Gmsh runs in a child
// process anyway, cli/isolated.h, so any other crash of its readers is a generic error):
// an ASCII MSH 2 file whose element refers to a node that the file does not define crashes
// gmsh::open (GModel::_associateEntityWithMeshVertices); a $MeshFormat file type other than 0
// or 1 (any MSH version) makes it read text as binary and abort on std::bad_alloc.
#pragma once
#include <string>

// Throws InputError (cli/input_mesh.h) naming the element and the node when an ASCII MSH 2
// file refers to an undefined node, or naming the file type when it is not 0 or 1; does
// nothing for other files.
namespace hbcli {
void check_msh2_node_references(const std::string &path);
}  // namespace hbcli
