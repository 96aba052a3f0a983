// L-shaped prism (a concave feature edge), CAD only; plugin_lshape.geo runs Plugin(HexBlocks) on it.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Box(1) = {0, 0, 0, 2, 1, 1};
Box(2) = {0, 1, 0, 1, 1, 1};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
