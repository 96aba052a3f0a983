// The bundled example of the hexblocks tool: a cylinder of radius 0.5 and height 1,
// meshed with tets of size 0.1 (the sizes are set before the shape so that they apply).
SetFactory("OpenCASCADE");
Mesh.MeshSizeMin = 0.1;
Mesh.MeshSizeMax = 0.1;
Cylinder(1) = {0, 0, 0, 0, 0, 1, 0.5};
