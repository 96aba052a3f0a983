// A quarter of a torus pipe (centre-line radius 1, tube radii 0.15 < r < 0.3), as
// tests/support/test_shapes.cpp builds it, to be meshed at --size 0.25: one or two tets across
// its wall, where the swept hexes invert and the blocks stage is refused (HB_ERR_BLOCKS).
SetFactory("OpenCASCADE");
Disk(1) = {1, 0, 0, 0.3, 0.3};
Disk(2) = {1, 0, 0, 0.15, 0.15};
BooleanDifference(3) = { Surface{1}; Delete; }{ Surface{2}; Delete; };
Rotate {{1, 0, 0}, {0, 0, 0}, Pi/2} { Surface{3}; }
Extrude {{0, 0, 1}, {0, 0, 0}, Pi/2} { Surface{3}; }
