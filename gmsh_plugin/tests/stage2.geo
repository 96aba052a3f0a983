// Test (1): the plugin through the hexblocks-gmsh wrapper, up to the smoothing stage.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Mesh.CharacteristicLengthMax = 0.3;
Mesh 3;
Plugin(HexBlocks).Stage = 2;
Plugin(HexBlocks).NumThreads = 2;
Plugin(HexBlocks).VTKFile = "stage2.vtk";
Plugin(HexBlocks).Run;
Printf("HB_NUM_VIEWS %g", PostProcessing.NbViews);
For i In {0 : PostProcessing.NbViews - 1}
  Save View[i] Sprintf("view%g.msh", i);
EndFor
Save "out.msh";
