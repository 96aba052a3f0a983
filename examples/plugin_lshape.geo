// Plugin(HexBlocks) in Gmsh on the L-shaped prism of lshape.geo (a concave feature edge):
// tetrahedra, then the frame field up to the smoothing stage; the mesh, the views and a VTK file
// are saved next to this file.
//   hexblocks-gmsh plugin_lshape.geo      (GUI: the views show the frame axes)
//   hexblocks-gmsh plugin_lshape.geo -    (batch)
Include "lshape.geo";
Mesh 3;

Plugin(HexBlocks).Stage = 2;              // 1 field, 2 smoothing, 3 singularity graph, 4 blocks
Plugin(HexBlocks).InitMethod = 0;         // advancing front
Plugin(HexBlocks).SmoothIterations = 200;
Plugin(HexBlocks).FeatureAngle = 30;      // only where the mesh carries no CAD classification
Plugin(HexBlocks).NumThreads = 0;         // 0 = General.NumThreads
Plugin(HexBlocks).VTKFile = "lshape_hexblocks.vtk";
Plugin(HexBlocks).Run;

Save "lshape_hexblocks.msh";
For i In {0 : PostProcessing.NbViews - 1}
  Save View[i] Sprintf("lshape_hexblocks_view%g.pos", i);
EndFor
