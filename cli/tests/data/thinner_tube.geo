// A tube whose wall (0.005) is a hundredth of the size the test asks for (--size 0.5): Gmsh
// 4.8.4 fails on it with every algorithm at every size the tool tries ("PLC Error: A segment and
// a facet intersect", "HXT 3D mesh failed"); the tool must say so with Gmsh's own words.
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 1, 1};
Cylinder(2) = {0, 0, 0, 0, 0, 1, 0.995};
Rotate {{0, 0, 1}, {0, 0, 0}, 0.5} { Volume{2}; }
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
