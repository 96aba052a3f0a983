// Scale benchmark part: a sweepable cylinder (radius 0.5, height 1) between two caps.
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 1, 0.5};
