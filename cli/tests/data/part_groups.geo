// An L-shaped part with the README's groups: Physical Volume "solid", Physical Surface "bottom" and
// "walls" (every other surface): the tool's .msh keeps them instead of naming a group per entity.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 0.5};
Box(2) = {0.5, 0.5, -1, 1, 1, 3};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Physical Volume("solid") = {1};
bottom() = Surface In BoundingBox{-0.1, -0.1, -0.1, 1.1, 1.1, 0.01};
walls() = Abs(Boundary{ Volume{1}; });
walls() -= bottom();
Physical Surface("bottom") = {bottom()};
Physical Surface("walls") = {walls()};
Mesh.MeshSizeMax = 0.12;
