// The whole pipeline on an L-shaped prism in a .geo script: the saved file must hold the hexes.
// A physical volume is set on purpose: the hexes replace the tets in volume 1 and so are in it
// (Save, with Mesh.SaveAll = 0, writes only elements of physical groups).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 0.5};
Box(2) = {0.5, 0.5, -1, 1, 1, 3};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Physical Volume("solid") = {1};
Mesh.MeshSizeMax = 0.12;
Mesh 3;
Plugin(HexBlocks).NumThreads = 1;
Plugin(HexBlocks).Run;
Save "hexes.msh";
