// See PreviousRun.h.
#include "PreviousRun.h"

#include <utility>

#include "GModel.h"
#include "GRegion.h"
#include "PView.h"

namespace hbgmsh {

namespace {

struct Memory {
  GModel *model = nullptr;
  bool replacedTets = false;
  MeshData input;                                // node pointers dropped: those nodes are gone
  std::vector<std::pair<int, std::size_t> > hexesIn;  // volume tag, hexahedra made there
  int addedVolume = -1;
  GRegion *added = nullptr;
  int addedPhysical = -1;
  std::vector<int> views;
};

Memory &memory()
{
  static Memory mem;
  return mem;
}

}  // namespace

const MeshData *previousInput(GModel *m, int volumeTag)
{
  const Memory &mem = memory();
  if(mem.model != m || !mem.replacedTets || mem.hexesIn.empty()) return nullptr;
  for(std::size_t i = 0; i < mem.hexesIn.size(); i++) {
    GRegion *gr = m->getRegionByTag(mem.hexesIn[i].first);
    if(!gr || gr != mem.input.regions[i] || (volumeTag >= 0 && volumeTag != gr->tag()) ||
       !gr->tetrahedra.empty() || gr->hexahedra.size() != mem.hexesIn[i].second ||
       gr->getNumMeshElements() != mem.hexesIn[i].second)
      return nullptr;
  }
  return &mem.input;
}

void removePreviousResult(GModel *m)
{
  Memory &mem = memory();
  if(mem.model == m)
    for(int tag : mem.views)
      if(PView *v = PView::getViewByTag(tag)) delete v;
  mem.views.clear();
  if(mem.model == m && mem.added && m->getRegionByTag(mem.addedVolume) == mem.added) {
    mem.added->deleteMesh();
    m->remove(mem.added);
    delete mem.added;
    if(mem.addedPhysical > 0) m->removePhysicalGroup(3, mem.addedPhysical);
  }
  mem.added = nullptr;
  mem.addedVolume = mem.addedPhysical = -1;
}

void rememberRun(GModel *m, const MeshData &d, bool hexesMade, bool replacedTets,
                 int addedVolume, int addedPhysical, const std::vector<int> &views)
{
  Memory &mem = memory();
  if(&d == &mem.input && !hexesMade) {
    mem.views = views;
    return;
  }
  if(&d != &mem.input) {
    mem.input = d;
    mem.input.nodes.clear();
  }
  mem.model = m;
  mem.replacedTets = replacedTets;
  mem.hexesIn.clear();
  if(replacedTets)
    for(GRegion *gr : d.regions) mem.hexesIn.emplace_back(gr->tag(), gr->hexahedra.size());
  mem.addedVolume = addedVolume;
  mem.added = addedVolume >= 0 ? m->getRegionByTag(addedVolume) : nullptr;
  mem.addedPhysical = addedPhysical;
  mem.views = views;
}

}  // namespace hbgmsh
