// Test (2b): Plugin(HexBlocks) through Gmsh's C++ API. The program links the HexBlocks loader
// before libgmsh, so Gmsh's scan of $GMSHPLUGINSHOME loads the plugin.
#include <gmsh.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

static int failures = 0;
static void check(bool ok, const std::string &what)
{
  std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
  if(!ok) failures++;
}

static std::size_t countElements()
{
  std::vector<int> types;
  std::vector<std::vector<std::size_t> > tags, nodes;
  gmsh::model::mesh::getElements(types, tags, nodes);
  std::size_t n = 0;
  for(auto &t : tags) n += t.size();
  return n;
}

int main()
{
  try {
    gmsh::initialize();
    gmsh::model::add("cube");
    gmsh::model::occ::addBox(0, 0, 0, 1, 1, 1);
    gmsh::model::occ::synchronize();
    gmsh::option::setNumber("Mesh.CharacteristicLengthMax", 0.5);
    gmsh::model::mesh::generate(3);
    std::vector<std::size_t> nodeTags;
    std::vector<double> coord, param;
    gmsh::model::mesh::getNodes(nodeTags, coord, param);
    const std::size_t elements = countElements();

    gmsh::logger::start();
    gmsh::plugin::setNumber("HexBlocks", "Stage", 1);
    gmsh::plugin::setNumber("HexBlocks", "NumThreads", 2);
    gmsh::plugin::run("HexBlocks");
    std::vector<std::string> log;
    gmsh::logger::get(log);
    gmsh::logger::stop();
    bool notImplemented = false, done = false;
    for(auto &l : log) {
      if(l.find("field stage is not implemented") != std::string::npos) notImplemented = true;
      if(l.find("HexBlocks: done") != std::string::npos) done = true;
    }
    check(done, "the plugin ran to its end");
    std::vector<int> views;
    gmsh::view::getTags(views);
    if(notImplemented)
      check(views.empty(), "field stage not implemented: no view");
    else {
      check(views.size() == 3, "three frame views after Stage=1");
      for(int v : views) {
        std::string type;
        std::vector<std::size_t> tags;
        std::vector<std::vector<double> > data;
        double time;
        int ncomp;
        gmsh::view::getModelData(v, 0, type, tags, data, time, ncomp);
        check(type == "NodeData" && ncomp == 3 && tags.size() == nodeTags.size(),
              "view " + std::to_string(v) + ": one vector per node (" + std::to_string(tags.size()) +
                " of " + std::to_string(nodeTags.size()) + ")");
      }
    }
    check(countElements() == elements, "element count unchanged");

    // A failing run throws (General.AbortOnError = 2 in the API) and leaves the model alone.
    gmsh::plugin::setNumber("HexBlocks", "Stage", 9);
    bool threw = false;
    try {
      gmsh::plugin::run("HexBlocks");
    } catch(...) {
      threw = true;
    }
    check(threw, "Stage = 9 makes the run fail");
    std::vector<int> views2;
    gmsh::view::getTags(views2);
    check(views2.size() == views.size() && countElements() == elements,
          "failed run: views and elements unchanged");
    gmsh::finalize();
  } catch(const std::exception &e) {
    std::printf("FAIL: exception %s\n", e.what());
    return 1;
  } catch(...) {
    std::printf("FAIL: exception from the Gmsh API\n");
    return 1;
  }
  std::printf("%s\n", failures ? "cpp api test FAILED" : "cpp api test passed");
  return failures ? 1 : 0;
}
