// Test (4): the plugin in the GUI; the screenshot shows the frame field of a meshed box.
General.Terminal = 1;
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Mesh.CharacteristicLengthMax = 0.3;
Mesh 3;
Plugin(HexBlocks).Stage = 2;
Plugin(HexBlocks).Run;
Printf("HB_NUM_VIEWS %g", PostProcessing.NbViews);
Geometry.Points = 0;
Geometry.Curves = 1;
Mesh.SurfaceEdges = 0;
Mesh.SurfaceFaces = 0;
Mesh.VolumeEdges = 0;
For i In {0 : PostProcessing.NbViews - 1}
  View[i].VectorType = 1;        // segments: the three views draw the frame's crosses
  View[i].ArrowSizeMax = 14;
  View[i].ShowScale = 0;
EndFor
General.Trackball = 0;
General.RotationX = -60; General.RotationY = 0; General.RotationZ = -30;
General.GraphicsWidth = 800; General.GraphicsHeight = 600;
Draw;
Print "shot.png";
Exit;
