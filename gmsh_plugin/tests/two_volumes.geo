// Test (10): a model of two volumes sharing a surface, with groups. HexBlocks cannot yet keep its
// blocks inside each volume, so the plugin refuses the model: gmsh must end with a non-zero exit
// code right after the error, and the script's Save must not write a file.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Box(2) = {1, 0, 0, 1, 1, 1};
BooleanFragments{ Volume{1, 2}; Delete; }{}
Physical Volume("left") = {1};
Physical Volume("right") = {2};
Mesh.MeshSizeMax = 0.3;
Mesh 3;
Plugin(HexBlocks).Run;
Save "two_volumes.msh";
