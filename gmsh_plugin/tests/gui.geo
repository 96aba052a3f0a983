// Test (4): the plugin in the GUI; the screenshot shows what a user sees first after a run: the
// hex mesh of a meshed box, its views (frame axes, block ids) there but hidden.
General.Terminal = 1;
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Mesh.CharacteristicLengthMax = 0.3;
Mesh 3;
Plugin(HexBlocks).Run;
Printf("HB_NUM_VIEWS %g", PostProcessing.NbViews);
visible = 0;
For i In {0 : PostProcessing.NbViews - 1}
  visible += View[i].Visible;
EndFor
Printf("HB_VISIBLE_VIEWS %g", visible);
Geometry.Points = 0;
Geometry.Curves = 1;
Mesh.SurfaceEdges = 1;
Mesh.SurfaceFaces = 1;
General.Trackball = 0;
General.RotationX = -60; General.RotationY = 0; General.RotationZ = -30;
General.GraphicsWidth = 800; General.GraphicsHeight = 600;
Draw;
Print "shot.png";
Exit;
