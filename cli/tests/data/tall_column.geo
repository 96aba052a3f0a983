// A column ten times taller than wide: the --png picture must show all of it.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.1;
Box(1) = {0, 0, 0, 0.3, 0.3, 3};
