// A STEP import through the plugin, the way most users will come with their own parts:
//   build/bin/hexblocks-gmsh examples/plugin_step.geo        (GUI; add "-" for batch)
// bracket.step is an L-shaped bracket (2 x 1 x 1.5, 0.4 thick) written by Gmsh's OpenCASCADE
// kernel. Replace it by your own file; the plugin needs a tet mesh (Mesh 3) first.
SetFactory("OpenCASCADE");
Merge "bracket.step";
Mesh.MeshSizeMax = 0.1;
Mesh 3;
Plugin(HexBlocks).Run;
Save "bracket_hexblocks.msh";
