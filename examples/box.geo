// A 1 x 0.8 x 0.6 box for the tests of the hexblocks tool, tets of size 0.2.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMin = 0.2;
Mesh.MeshSizeMax = 0.2;
Box(1) = {0, 0, 0, 1, 0.8, 0.6};
