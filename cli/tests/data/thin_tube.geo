// A tube whose wall (0.03) is much thinner than the size the test asks for (--size 1), its
// inner circle turned against the outer one: Gmsh 4.8.4's Delaunay and HXT 3D fail on the
// Frontal-Delaunay surface mesh ("PLC Error: A segment and a facet intersect"), the Delaunay
// surface mesh gives a valid tet mesh. The tool must retry and say which attempt succeeded.
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 1, 1};
Cylinder(2) = {0, 0, 0, 0, 0, 1, 0.97};
Rotate {{0, 0, 1}, {0, 0, 0}, 0.5} { Volume{2}; }
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
