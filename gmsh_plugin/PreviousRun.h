// What the plugin remembers of its last successful run, so that running it again (after changing
// HexSize in the GUI, say) replaces that result instead of adding a second one: the tet input of
// a volume whose tetrahedra it replaced (they are gone from the model), the volume it added
// beside kept tetrahedra, and its views.
#pragma once

#include "GmshConfig.h"

#include <cstddef>
#include <vector>

#include "ModelInput.h"

class GModel;

namespace hbgmsh {

// The input of the last run when the model still holds exactly what that run made in the volume
// asked for (volumeTag, or -1); null otherwise.
const MeshData *previousInput(GModel *m, int volumeTag);

// Removes the previous run's volume beside the tetrahedra (with its physical group) and views,
// where they are still there and that run was on the same model. Called when the new result is committed.
void removePreviousResult(GModel *m);

// Records a committed run: the input (needed again when the tetrahedra were replaced), the added
// volume's tag and physical group (or -1) and the view tags. A run on the remembered input that
// made no hexahedra (an earlier Stage) leaves the volume's hex mesh, and the memory of it, alone.
void rememberRun(GModel *m, const MeshData &d, bool hexesMade, bool replacedTets,
                 int addedVolume, int addedPhysical, const std::vector<int> &views);

}  // namespace hbgmsh
