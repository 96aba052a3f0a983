// Plugin(HexBlocks): Gmsh 4.8.4 mesh plugin that runs the HexBlocks pipeline (frame field,
// smoothing, singularity graph, blocks) on the tetrahedra of GModel::current() and shows the
// results as views and, once the blocks stage exists, as a new hexahedral volume.
//
// The plugin is a client of the public C ABI only (hexblocks/hexblocks.h). It is compiled
// against Gmsh's private headers and therefore tied to the exact Gmsh build it was built with;
// GMSH_RegisterPlugin checks the version and returns a plugin that only reports the mismatch.
#pragma once

#include "GmshConfig.h"  // first, always: the other private headers test its HAVE_* macros

#include <string>

#include "Plugin.h"

extern "C" {
// Entry point looked up by the plugin loader (the only exported symbol). Never returns null.
__attribute__((visibility("default"))) GMSH_Plugin *GMSH_RegisterPlugin();
}

class GMSH_HexBlocksPlugin : public GMSH_Plugin {
public:
  GMSH_PLUGIN_TYPE getType() const override { return GMSH_Plugin::GMSH_MESH_PLUGIN; }
  std::string getName() const override { return "HexBlocks"; }
  std::string getShortHelp() const override;
  std::string getHelp() const override;
  std::string getAuthor() const override { return "HexBlocks project"; }
  std::string getCopyright() const override { return "HexBlocks project"; }
  int getNbOptions() const override;
  StringXNumber *getOption(int iopt) override;
  int getNbOptionsStr() const override;
  StringXString *getOptionStr(int iopt) override;
  void run() override;
};

// Registered instead of GMSH_HexBlocksPlugin when the running Gmsh (or libhexblocks) is not the
// one the plugin was compiled against: same name, no options, run() only reports the mismatch.
class GMSH_HexBlocksMismatchPlugin : public GMSH_Plugin {
public:
  explicit GMSH_HexBlocksMismatchPlugin(std::string reason) : _reason(std::move(reason)) {}
  GMSH_PLUGIN_TYPE getType() const override { return GMSH_Plugin::GMSH_MESH_PLUGIN; }
  std::string getName() const override { return "HexBlocks"; }
  std::string getShortHelp() const override { return "HexBlocks (disabled: " + _reason + ")"; }
  std::string getHelp() const override { return "Plugin(HexBlocks) is disabled: " + _reason; }
  std::string getAuthor() const override { return "HexBlocks project"; }
  std::string getCopyright() const override { return "HexBlocks project"; }
  void run() override;

private:
  std::string _reason;
};
