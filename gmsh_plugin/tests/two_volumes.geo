// Test (10): a model of two volumes sharing a surface, with volume and surface groups. The hex
// mesh must be one conforming mesh: the hexahedra in each volume with its group, quadrangles on
// every surface with its group, those of the shared surface faces of a hexahedron on each side,
// one node wherever the two volumes meet (two_volumes_kept.geo: the same with KeepTets = 1).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Cylinder(2) = {1, 0.5, 0.5, 0.8, 0, 0, 0.4};
BooleanFragments{ Volume{1, 2}; Delete; }{}
Physical Volume("box") = {1};
Physical Volume("peg") = {2};
shared() = Surface In BoundingBox{0.99, 0.05, 0.05, 1.01, 0.95, 0.95};
outer() = Abs(CombinedBoundary{ Volume{1, 2}; });
Physical Surface("outer") = {outer()};
Physical Surface("shared") = {shared()};
Mesh.MeshSizeMax = 0.2;
Mesh 3;
Plugin(HexBlocks).NumThreads = 2;
Plugin(HexBlocks).Run;
Save "two_volumes.msh";
Save "two_volumes.inp";

