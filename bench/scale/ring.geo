// Scale benchmark part: a closed ring (torus, major radius 0.5, tube radius 0.2), the ring method.
SetFactory("OpenCASCADE");
Torus(1) = {0, 0, 0, 0.5, 0.2};
