// examples/box.geo with sizes of its own far finer than the default's range (about 2.6e5 tets
// by the surface mesh's estimate): the tool sets them aside and says they give too many.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMin = 0.03;
Mesh.MeshSizeMax = 0.03;
Box(1) = {0, 0, 0, 1, 0.8, 0.6};
