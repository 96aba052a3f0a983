// A ball inside a box (two volumes, the interface a sphere of radius 0.3): one conforming hex mesh,
// the ball's hexes filling its volume (4/3 pi 0.3^3 = 0.113097) once its nodes are on the CAD.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Sphere(2) = {0.5, 0.5, 0.5, 0.3};
BooleanFragments{ Volume{1, 2}; Delete; }{}
Mesh.MeshSizeMax = 0.2;
Mesh.MeshSizeFromCurvature = 16;
