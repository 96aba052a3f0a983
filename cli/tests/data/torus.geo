SetFactory("OpenCASCADE");
Torus(1) = {0, 0, 0, 0.5, 0.2};
