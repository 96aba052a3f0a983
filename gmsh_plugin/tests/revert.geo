// Test (9): runs that fail leave the model as it was, in a .geo run by the stock gmsh (through
// hexblocks-gmsh). The model is saved before the runs and after each failed one; test_revert.py
// compares the files. Each trigger stays a failure whatever the engine learns to mesh: a VTK file
// in a missing directory (after every stage succeeded), values the engine's parameters refuse.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMin = 0.1;
Mesh.MeshSizeMax = 0.1;
Cylinder(1) = {0, 0, 0, 0, 0, 1, 0.5};
Mesh 3;
Save "before.msh";

Plugin(HexBlocks).NumThreads = 2;
Plugin(HexBlocks).Stage = 4;
Plugin(HexBlocks).ProjectOnCAD = 1;
Plugin(HexBlocks).CreateViews = 1;
Plugin(HexBlocks).KeepTets = 0;  // a run that got as far as the model would delete the tets
Plugin(HexBlocks).ExitOnError = 0;  // the script goes on after each failure (gmsh exits with 1)

// (a) the hexahedra made and projected onto the CAD, then the VTK file cannot be opened
Printf("HB_CASE vtk");
Plugin(HexBlocks).VTKFile = "no-such-dir/hexes.vtk";
Plugin(HexBlocks).Run;
Printf("HB_VIEWS %g", PostProcessing.NbViews);
Save "after_vtk.msh";
Plugin(HexBlocks).VTKFile = "";

// (b) a hex size the engine refuses (hb_set_param_double: HB_ERR_OUT_OF_RANGE)
Printf("HB_CASE hexsize");
Plugin(HexBlocks).HexSize = -1;
Plugin(HexBlocks).Run;
Printf("HB_VIEWS %g", PostProcessing.NbViews);
Save "after_hexsize.msh";
Plugin(HexBlocks).HexSize = 0;

// (c) an iteration limit the engine refuses (above its 1000000)
Printf("HB_CASE iterations");
Plugin(HexBlocks).SmoothIterations = 2000000;
Plugin(HexBlocks).Run;
Printf("HB_VIEWS %g", PostProcessing.NbViews);
Save "after_iterations.msh";
Plugin(HexBlocks).SmoothIterations = 200;

// (d) a curvature bound the engine refuses (above its 1000 intervals per turn)
Printf("HB_CASE turns");
Plugin(HexBlocks).IntervalsPerTurn = 1001;
Plugin(HexBlocks).Run;
Printf("HB_VIEWS %g", PostProcessing.NbViews);
Save "after_turns.msh";
Plugin(HexBlocks).IntervalsPerTurn = 48;

// (e) the control: the same run with valid options changes the model
Printf("HB_CASE success");
Plugin(HexBlocks).Run;
Printf("HB_VIEWS %g", PostProcessing.NbViews);
Save "after_success.msh";
Printf("HB_CASE end");
