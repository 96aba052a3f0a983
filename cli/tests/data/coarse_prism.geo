// A triangular prism whose own mesh size (1, on a unit shape) gives about ten tets: the tool
// must remesh it finer (about 5000 tets) and say so, then mesh it into 3 blocks.
SetFactory("OpenCASCADE");
Point(1) = {-0.5, 0, 0, 1.0};
Point(2) = {0.5, 0, 0, 1.0};
Point(3) = {0, 0.8660254, 0, 1.0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 1};
Curve Loop(1) = {1, 2, 3};
Plane Surface(1) = {1};
Extrude {0, 0, 0.5} { Surface{1}; }
