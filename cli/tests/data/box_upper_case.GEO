// examples/box.geo under an upper-case extension: Gmsh reads .GEO as a script too, so the tool
// must say it is one (cli_geo_upper_case_is_trusted_code).
SetFactory("OpenCASCADE");
Mesh.MeshSizeMin = 0.2;
Mesh.MeshSizeMax = 0.2;
Box(1) = {0, 0, 0, 1, 0.8, 0.6};
