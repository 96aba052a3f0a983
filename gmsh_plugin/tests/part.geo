// Test (10): the recipe of README.md for a part with boundary groups, run by the stock gmsh.
// An L-shaped prism (OpenCASCADE) with a volume group and two surface groups: after the plugin
// the saved mesh must hold hexahedra in volume 1 and boundary quadrangles on every surface, in
// those groups (solver_mesh.py checks). A second run with another HexSize must replace the first.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 0.5};
Box(2) = {0.5, 0.5, -1, 1, 1, 3};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Physical Volume("solid") = {1};
bottom() = Surface In BoundingBox{-0.1, -0.1, -0.1, 1.1, 1.1, 0.01};
walls() = Abs(Boundary{ Volume{1}; });
walls() -= bottom();
Physical Surface("bottom") = {bottom()};
Physical Surface("walls") = {walls()};
Mesh.MeshSizeMax = 0.12;
Mesh 3;

Plugin(HexBlocks).NumThreads = 2;
Plugin(HexBlocks).Run;
Save "part.msh";
Save "part.inp";

// Again, coarser: the new hex mesh replaces the first one (the plugin kept its tetrahedra).
Plugin(HexBlocks).HexSize = 0.2;
Plugin(HexBlocks).Run;
Save "part_rerun.msh";
