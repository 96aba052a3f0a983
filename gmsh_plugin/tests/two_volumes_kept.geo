// Test (10): two_volumes.geo with KeepTets = 1, which would put the hexahedra of both volumes
// into one new volume, losing them: refused, gmsh ends non-zero before the script's Save.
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
Plugin(HexBlocks).KeepTets = 1;
Plugin(HexBlocks).Run;
Save "two_volumes_kept.msh";

